// The static meniscus as the capillary problem reads it (verify/analysis/meniscus_geometry): the
// arc length of a point near the curve, the wall's centre on the axis, and the exact symmetry
// that fixes the signs of the curvature and wall-curvature terms between mesh/ and fem/: at zero
// gravity liquid in a sphere may turn about the centre, so the normal component of that rotation
// is a null vector of the m = 1 surface operator at any contact angle; and a rigid lateral
// translation, neutral in the meniscus's interior at any Bond number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "../../support.hpp"
#include "fem/capillary_problem.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/meniscus_region.hpp"
#include "mesh/mesher.hpp"
#include "verify/analysis/meniscus_geometry.hpp"

using namespace slosh;

namespace {

constexpr double deg = std::numbers::pi / 180;

mesh::Meniscus solve(const mesh::BoundaryLoop& loop, double volume, double bond, double angle,
                     double tolerance = mesh::MeniscusInput{}.tolerance) {
    mesh::MeniscusInput in;
    in.tolerance = tolerance;
    in.volume = volume;
    in.bond_number = bond;
    in.contact_angle = angle;
    return mesh::solve_meniscus(loop, in);
}

} // namespace

// At zero gravity in a cylinder the meniscus is a sphere of radius R / cos(theta) about a point
// of the axis: a point at polar angle beta from the apex has arc length rho beta, and a point off
// the curve along its normal projects to the same arc length.
TEST(MeniscusGeometry, ArcLengthOfPointsOnAndOffTheCurve) {
    const double R = 1.0, theta = 50 * deg;
    const mesh::Meniscus m = solve(test::cylinder_loop(R, 2.0), 1.1 * std::numbers::pi, 0, theta);
    ASSERT_TRUE(m.converged()) << m.message;
    const double rho = R / std::cos(theta), zc = m.apex_height + rho;
    // The meniscus meets the wall at psi = 90 deg - theta = 0.698 rad.
    for (double beta : {0.0, 0.1, 0.4, 0.69}) {
        for (double off : {0.0, 1e-3, -1e-3}) {
            const double d = rho + off; // along the normal, away from the sphere's centre
            const double r = d * std::sin(beta), z = zc - d * std::cos(beta);
            EXPECT_NEAR(verify::meniscus_arc_length(m, r, z), rho * beta, 1e-11)
                << beta << " " << off;
        }
    }
    // The geometry at a point: psi = beta, k1 = k2 = 1 / rho (concave toward the gas).
    const fem::SurfaceGeometry g = verify::surface_geometry(m);
    const fem::SurfacePoint p = g(rho * std::sin(0.5), zc - rho * std::cos(0.5));
    EXPECT_NEAR(p.psi, 0.5, 1e-9);
    EXPECT_NEAR(p.k1 * rho, 1.0, 1e-8);
    EXPECT_NEAR(p.k2 * rho, 1.0, 1e-8);
    EXPECT_NEAR(g.contact_angle, theta, 1e-9);
    EXPECT_EQ(g.wall_curvature, 0.0);
    EXPECT_FALSE(verify::rotation_centre(m.contact)); // a straight wall
}

// The sphere's wall has its centre on the axis: found from the contact point alone, at both
// sides of the equator.
TEST(MeniscusGeometry, SphereWallCentreIsOnTheAxis) {
    const double Rs = 0.8, V = 4.0 / 3.0 * std::numbers::pi * Rs * Rs * Rs;
    for (double fraction : {0.3, 0.7}) {
        const mesh::Meniscus m = solve(test::sphere_loop(Rs), fraction * V, 0, 60 * deg);
        ASSERT_TRUE(m.converged()) << m.message;
        const auto zc = verify::rotation_centre(m.contact);
        ASSERT_TRUE(zc) << fraction;
        EXPECT_NEAR(*zc, 0.0, 1e-9) << fraction;
        EXPECT_NEAR(m.contact.wall_curvature * Rs, 1.0, 1e-9);
    }
}

// The exact property. With eta_h the rotation's normal component at the surface nodes,
// q_h = eta_h^T S eta_h / (sigma / R^2 eta_h^T M eta_h) is 0 in the continuous problem (S eta = 0
// weakly, the free contact line's condition included) and falls with the mesh size h like the
// energy error of the interpolant, h^(2p) = h^4 for P2: the order fitted on three meshes
// halving (coarse preset at scales 4, 2, 1) asserted in [3.5, 6.5] (measured 4.4 at 60 deg and
// 5.1 at 120 deg: the coarsest lie before the asymptotic range). A sign error in k1 cot(theta)
// or k_w / sin(theta), or a missing k1^2 + k2^2, leaves q_h of order 1: checked with the wall
// curvature's sign flipped.
TEST(MeniscusGeometry, SphereRotationIsANullVectorOfTheSurfaceOperator) {
    const double Rs = 1.0, sigma = 0.05;
    const double V = 0.4 * 4.0 / 3.0 * std::numbers::pi * Rs * Rs * Rs;
    const auto loop = test::sphere_loop(Rs);
    const fem::CapillaryLiquid zero_g{1000, 0.0, sigma, fem::ContactLine::free};
    for (double theta : {60.0, 120.0}) {
        // The finest tolerance the solver takes: the meniscus's own error stays below the
        // discretisation's on these meshes.
        const mesh::Meniscus m = solve(loop, V, 0, theta * deg, 1e-13);
        ASSERT_TRUE(m.converged()) << m.message;
        const auto zc = verify::rotation_centre(m.contact);
        ASSERT_TRUE(zc);
        const mesh::LiquidRegion region = mesh::meniscus_region(loop, m);
        const fem::SurfaceGeometry g = verify::surface_geometry(m);
        fem::SurfaceGeometry flipped = g;
        flipped.wall_curvature = -g.wall_curvature;
        std::vector<double> h, q;
        double q_flipped = 0;
        for (double scale : {4.0, 2.0, 1.0}) {
            fem::ProblemSettings s = fem::preset("coarse");
            s.mesh.scale = scale;
            const mesh::TriMesh mesh = mesh::triangulate(region, s.mesh);
            const fem::FunctionSpace space(mesh, s.element_order);
            const Eigen::VectorXd eta = verify::rotation_displacement(space, g, *zc);
            const fem::SparseMatrix M = fem::surface_mass(space);
            const double norm = sigma / (Rs * Rs) * eta.dot(M * eta);
            h.push_back(scale);
            q.push_back(std::abs(eta.dot(fem::surface_operator(space, 1, zero_g, g) * eta)) / norm);
            q_flipped =
                std::abs(eta.dot(fem::surface_operator(space, 1, zero_g, flipped) * eta)) / norm;
        }
        const double order = test::fitted_rate(h, q);
        std::printf("sphere at zero gravity, theta = %g deg: rotation's S-energy relative "
                    "%.2e %.2e %.2e, observed order %.2f; wall curvature's sign flipped: %.2e; "
                    "the contact angle's residual %.1e rad\n",
                    theta, q[0], q[1], q[2], order, q_flipped, m.angle_residual);
        EXPECT_GT(order, 3.5) << theta;
        EXPECT_LT(order, 6.5) << theta;
        // Below the finest mesh (scale 1) q stops falling at about 1e-9 (measured 1.0e-9 and
        // 7.2e-10 at scale 0.5): the floor of the static meniscus's and the assembly's accuracy.
        EXPECT_LT(q.back(), 1e-8) << theta;
        // The sign flipped makes the wall term 2 sigma r_c k_w / sin(theta) eta(c)^2 wrong: of
        // the order of the energy itself.
        EXPECT_GT(q_flipped, 1.0) << theta;
    }
}

namespace {

// The interior residual of a rigid lateral translation on one mesh, as the dual norm
// ||S eta||_(A^-1) / ||eta||_A over the interior surface dofs (off the axis and the contact
// point), A(eta, chi) = sigma int_F (eta_s chi_s + eta chi / r^2 + eta chi / L^2) r ds the
// surface's H1 form at m = 1: for S itself and for S with one of its terms changed.
struct TranslationResidual {
    double exact = 0;
    double curvature_dropped = 0, curvature_flipped = 0; // the sigma (k1^2 + k2^2) term
    double gravity_dropped = 0;                          // the rho a_x cos(psi) term
    double azimuthal_dropped = 0;                        // the m^2 / r^2 term (S of m = 0)
};

TranslationResidual translation_residual(const mesh::LiquidRegion& region, const mesh::Meniscus& m,
                                         const fem::CapillaryLiquid& liquid, double length,
                                         double scale) {
    fem::ProblemSettings s = fem::preset("coarse");
    s.mesh.scale = scale;
    const mesh::TriMesh mesh = mesh::triangulate(region, s.mesh);
    const fem::FunctionSpace V(mesh, s.element_order);
    const fem::SurfaceGeometry g = verify::surface_geometry(m);
    fem::SurfaceGeometry no_curvature = g;
    no_curvature.at = [g](double r, double z) {
        fem::SurfacePoint p = g(r, z);
        p.k1 = p.k2 = 0;
        return p;
    };
    // eta = n . e_x = -sin(psi) per unit cos(theta): the translation's normal component.
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(V.size());
    for (int i : V.surface_dofs()) {
        const auto& x = V.nodes()[static_cast<std::size_t>(i)];
        eta[i] = -std::sin(g(x[0], x[1]).psi);
    }
    const std::vector<int> contact = fem::contact_dofs(V);
    std::vector<int> interior;
    for (int i : V.surface_dofs())
        if (V.nodes()[static_cast<std::size_t>(i)][0] > 0 &&
            std::find(contact.begin(), contact.end(), i) == contact.end())
            interior.push_back(i);
    const double sigma = liquid.surface_tension;
    // A: S of a flat surface at zero gravity (no contact-line term when pinned) plus sigma / L^2 M.
    const fem::CapillaryLiquid plain{liquid.density, 0.0, sigma, fem::ContactLine::pinned};
    const fem::SparseMatrix A = fem::surface_operator(V, 1, plain, fem::SurfaceGeometry{}) +
                                sigma / (length * length) * fem::surface_mass(V);
    const auto n = static_cast<Eigen::Index>(interior.size());
    Eigen::MatrixXd Aii(n, n);
    for (Eigen::Index a = 0; a < n; ++a)
        for (Eigen::Index b = 0; b < n; ++b)
            Aii(a, b) = A.coeff(interior[static_cast<std::size_t>(a)],
                                interior[static_cast<std::size_t>(b)]);
    const Eigen::LLT<Eigen::MatrixXd> llt(Aii);
    const double energy = std::sqrt(eta.dot(A * eta));
    auto dual = [&](const Eigen::VectorXd& r) {
        Eigen::VectorXd ri(n);
        for (Eigen::Index a = 0; a < n; ++a)
            ri[a] = r[interior[static_cast<std::size_t>(a)]];
        return std::sqrt(ri.dot(llt.solve(ri))) / energy;
    };
    fem::CapillaryLiquid zero_g = liquid;
    zero_g.axial_acceleration = 0;
    const Eigen::VectorXd r = fem::surface_operator(V, 1, liquid, g) * eta;
    const Eigen::VectorXd r0 = fem::surface_operator(V, 1, liquid, no_curvature) * eta;
    TranslationResidual out;
    out.exact = dual(r);
    out.curvature_dropped = dual(r0);
    out.curvature_flipped = dual(2.0 * r0 - r);
    out.gravity_dropped = dual(fem::surface_operator(V, 1, zero_g, g) * eta);
    out.azimuthal_dropped = dual(fem::surface_operator(V, 0, liquid, g) * eta);
    return out;
}

} // namespace

// The design note's check that costs nothing, on curved menisci with and without gravity. A
// rigid horizontal translation e of the static liquid changes neither its surface energy nor its
// potential energy (z is unchanged), so the translated meniscus solves the same Young-Laplace
// equation sigma (k1 + k2) = rho a_x (z - z0) + 2 sigma k0, and its normal component
// eta = n . e_x = -sin(psi) (m = 1) solves J eta = 0 in the interior, at any Bond number; at the
// contact line it does not, because the wall does not move (docs/theory.md, "Modes under a curved
// meniscus", where J(sin psi) = 0 is verified term by term). So S(eta, chi) = 0 for every chi
// vanishing at the contact point, and the discrete residual of the interpolated eta over the
// interior dofs falls with the mesh: its dual norm like h^(p + 1) = h^3 for P2 (measured; one
// order above the interpolant's H1 error, as the 1D P2 nodes are the Gauss-Lobatto points, whose
// interpolant is superclose to the Ritz projection; the isoparametric edge's position error is
// third order too). Four meshes halving (coarse preset
// at scales 2 to 1/4): the fitted order asserted above 2.2 and below 4 (measured 2.46 to 3.09:
// the meshes are made anew at each size, and pairwise orders scatter from 1.7 to 3.6), the
// finest below 1e-5 (the worst, the cylinder at Bo = 10, 1.4e-6). With the sigma (k1^2 + k2^2)
// term dropped or its sign turned, the rho a_x cos(psi) term dropped (Bo > 0), or the m^2 / r^2
// term dropped, the residual on the finest mesh is 1.2e-2 to 0.54, 7.8e4 to 2.5e8 times the exact
// operator's: asserted above 1e4 times it. A pointwise ratio |(S eta)_i| / (sigma / L^2
// (M |eta|)_i) is not used: next to the axis eta = a r + b r^3 + ..., P2 cannot hold the r^3 part
// on the first elements, and both the residual there and (M |eta|)_i scale like h^3, so the ratio
// stays at about b / a (0.06 at Bo = 1 in the sphere, 0.6 at Bo = 10 in the cylinder) on every
// mesh; at zero gravity eta = k0 r is exact in the isoparametric space and the ratio converges.
TEST(MeniscusGeometry, LateralTranslationIsNeutralInTheInterior) {
    const double sigma = 0.05, rho = 1000, L = 1.0; // Bo on L
    const double sphere_40 = 0.4 * 4.0 / 3.0 * std::numbers::pi;
    const struct {
        const char* name;
        mesh::BoundaryLoop loop;
        double volume, theta_deg, bond;
    } cases[] = {
        {"sphere R 1 m, 40 %, 60 deg, zero g", test::sphere_loop(1.0), sphere_40, 60, 0},
        {"sphere R 1 m, 40 %, 60 deg, Bo 1", test::sphere_loop(1.0), sphere_40, 60, 1},
        {"sphere R 1 m, 40 %, 120 deg, Bo 1", test::sphere_loop(1.0), sphere_40, 120, 1},
        {"cylinder R = h = 1 m, 45 deg, Bo 10", test::cylinder_loop(1.0, 2.0), std::numbers::pi, 45,
         10},
        {"45-deg cone, h 1 m, 60 deg, Bo 1", test::cone45_loop(2.0), std::numbers::pi / 3, 60, 1},
    };
    for (const auto& c : cases) {
        const mesh::Meniscus m = solve(c.loop, c.volume, c.bond, c.theta_deg * deg, 1e-13);
        ASSERT_TRUE(m.converged()) << c.name << ": " << m.message;
        const mesh::LiquidRegion region = mesh::meniscus_region(c.loop, m);
        const fem::CapillaryLiquid liquid{rho, c.bond * sigma / (rho * L * L), sigma,
                                          fem::ContactLine::free};
        std::vector<double> h, q;
        TranslationResidual t;
        for (double scale : {2.0, 1.0, 0.5, 0.25}) { // coarse preset
            t = translation_residual(region, m, liquid, L, scale);
            h.push_back(scale);
            q.push_back(t.exact);
        }
        const double order = test::fitted_rate(h, q);
        std::printf(
            "%s: translation's interior residual %.2e %.2e %.2e %.2e, observed order %.2f; on "
            "the finest mesh with k1^2 + k2^2 dropped %.2e, flipped %.2e, rho a_x cos psi "
            "dropped %.2e, m^2 / r^2 dropped %.2e\n",
            c.name, q[0], q[1], q[2], q[3], order, t.curvature_dropped, t.curvature_flipped,
            t.gravity_dropped, t.azimuthal_dropped);
        EXPECT_GT(order, 2.2) << c.name;
        EXPECT_LT(order, 4.0) << c.name;
        EXPECT_LT(q.back(), 1e-5) << c.name;
        constexpr double wrong = 1e4;
        EXPECT_GT(t.curvature_dropped, wrong * q.back()) << c.name;
        EXPECT_GT(t.curvature_flipped, wrong * q.back()) << c.name;
        EXPECT_GT(t.azimuthal_dropped, wrong * q.back()) << c.name;
        if (c.bond > 0)
            EXPECT_GT(t.gravity_dropped, wrong * q.back()) << c.name;
    }
}
