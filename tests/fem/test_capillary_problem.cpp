// Capillary-gravity modes (fem/capillary_problem): the assembled matrices' properties, the
// identities of rigid motions, the 1-g solver at sigma = 0, and the flat cylinder's exact modes
// (free contact line) and Bessel-series modes (pinned contact line).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "../support.hpp"
#include "fem/capillary_problem.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/mesher.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/capillary_annulus.hpp"
#include "verify/legacy/capillary_cylinder.hpp"

using namespace slosh;

namespace {

constexpr double rho = 1000, R = 1, depth = 1;

fem::SloshProblem cylinder_problem(const std::string& preset, double scale = 1.0, double r = R,
                                   double h = depth) {
    fem::ProblemSettings s = fem::preset(preset);
    s.mesh.scale = scale;
    s.orders = {0, 1, 2};
    fem::SloshProblem p(test::cylinder_loop(r, 2 * h), h, s);
    p.setup();
    return p;
}

// a_x for Bond number Bo = rho a_x R^2 / sigma at sigma = 1 N/m.
fem::CapillaryLiquid liquid_at(double bond, fem::ContactLine line = fem::ContactLine::free) {
    return {rho, bond / (rho * R * R), 1.0, line};
}

Eigen::MatrixXd dense(const fem::SparseMatrix& A) {
    return Eigen::MatrixXd(A);
}

// S on the rows and columns `dofs`.
Eigen::MatrixXd block(const fem::SparseMatrix& A, const std::vector<int>& dofs) {
    const Eigen::MatrixXd D = dense(A);
    Eigen::MatrixXd B(dofs.size(), dofs.size());
    for (std::size_t i = 0; i < dofs.size(); ++i)
        for (std::size_t j = 0; j < dofs.size(); ++j)
            B(i, j) = D(dofs[i], dofs[j]);
    return B;
}

// A curved-looking geometry given to a flat mesh: only the matrix's algebra is tested with it.
fem::SurfaceGeometry synthetic_geometry() {
    fem::SurfaceGeometry g;
    g.at = [](double r, double) {
        return fem::SurfacePoint{0.3 * r, 0.3, 0.3 * std::sin(0.3 * r) / std::max(r, 1e-3)};
    };
    g.contact_angle = 1.1;
    g.wall_curvature = 0.4;
    return g;
}

} // namespace

TEST(CapillarySurfaceOperator, IsSymmetricAndLivesOnTheFreeSurface) {
    auto p = cylinder_problem("coarse");
    for (int m : {0, 1, 3}) {
        const fem::SparseMatrix S =
            fem::surface_operator(p.space(), m, liquid_at(2.0), synthetic_geometry());
        const Eigen::MatrixXd D = dense(S);
        EXPECT_LT((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-14 * D.cwiseAbs().maxCoeff());
        std::vector<char> surface(static_cast<std::size_t>(p.space().size()), 0);
        for (int s : p.space().surface_dofs())
            surface[static_cast<std::size_t>(s)] = 1;
        for (Eigen::Index j = 0; j < S.outerSize(); ++j)
            for (fem::SparseMatrix::InnerIterator it(S, j); it; ++it)
                ASSERT_TRUE(surface[it.row()] && surface[it.col()]);
    }
}

// On the flat cylinder S is positive definite on every admissible eta: m = 0 with the volume
// kept, m >= 1 with eta = 0 on the axis, pinned with eta = 0 at the wall too; at zero gravity
// capillarity alone holds it (its least eigenvalue compared with sigma k_1^2 M, k_1 = j'_11 / R,
// the free edge's lowest surface energy; the FEM's is above it).
TEST(CapillarySurfaceOperator, IsPositiveDefiniteOnAdmissibleDisplacements) {
    auto p = cylinder_problem("coarse");
    const auto& V = p.space();
    const fem::SparseMatrix M = fem::surface_mass(V);
    for (auto line : {fem::ContactLine::free, fem::ContactLine::pinned})
        for (int m : {0, 1, 2}) {
            const fem::SparseMatrix S =
                fem::surface_operator(V, m, liquid_at(0.0, line), fem::SurfaceGeometry{});
            std::vector<int> dofs;
            const auto contact = fem::contact_dofs(V);
            for (int s : V.surface_dofs()) {
                const bool axis =
                    std::find(V.axis_dofs().begin(), V.axis_dofs().end(), s) != V.axis_dofs().end();
                const bool wall = std::find(contact.begin(), contact.end(), s) != contact.end();
                if ((m >= 1 && axis) || (line == fem::ContactLine::pinned && wall))
                    continue;
                dofs.push_back(s);
            }
            Eigen::MatrixXd Sd = block(S, dofs), Md = block(M, dofs);
            if (m == 0) { // the volume-keeping complement of int_F eta r ds
                const Eigen::VectorXd v =
                    Md * Eigen::VectorXd::Ones(static_cast<Eigen::Index>(dofs.size()));
                Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
                const Eigen::MatrixXd Q =
                    Eigen::MatrixXd(qr.householderQ())
                        .rightCols(static_cast<Eigen::Index>(dofs.size()) - 1);
                Sd = Q.transpose() * Sd * Q;
                Md = Q.transpose() * Md * Q;
            }
            Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Sd, Md);
            const double least = ges.eigenvalues()[0];
            const double k0 = 1.841183781 / R; // the least free-edge surface energy of m = 1
            EXPECT_GT(least, (m == 1 ? 0.999 : 1.0) * k0 * k0)
                << "m=" << m << " " << fem::to_string(line);
        }
}

// A vertical translation of the flat meniscus in a vertical-walled tank (eta = 1, m = 0) keeps
// every contact condition: its only restoring force is the weight, S 1 = rho a_x M 1.
TEST(CapillarySurfaceOperator, VerticalTranslationIsWeightOnly) {
    auto p = cylinder_problem("coarse");
    const auto& V = p.space();
    const fem::CapillaryLiquid liquid = liquid_at(3.0);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(V.size());
    const Eigen::VectorXd lhs = fem::surface_operator(V, 0, liquid, {}) * one;
    const Eigen::VectorXd rhs =
        liquid.density * liquid.axial_acceleration * (fem::surface_mass(V) * one);
    EXPECT_LT((lhs - rhs).norm(), 1e-13 * rhs.norm());
}

// Half a sphere of liquid with its flat meniscus at the equator (contact angle 90 degrees: an
// equilibrium at any gravity) may rotate rigidly about the centre: a lateral (m = 1) normal
// displacement eta = r that keeps the line on the wall and its angle. At zero gravity it costs
// no energy, S eta = 0, only through the wall-curvature term (k_w = 1 / R_s): for a test function
// chi, sigma int (chi_r + chi / r) r dr = sigma R_s chi(R_s) against -sigma R_s k_w R_s chi(R_s)
// at the line. The vertical translation is not
// admissible there: S 1 - rho a_x M 1 = -sigma R_s k_w at the contact dof.
TEST(CapillarySurfaceOperator, RigidRotationInASphereCostsNothingAtZeroGravity) {
    const double Rs = 0.8;
    fem::ProblemSettings s = fem::preset("coarse");
    fem::SloshProblem p(test::sphere_loop(Rs), 0.0, s);
    p.setup();
    const auto& V = p.space();
    fem::SurfaceGeometry g;
    g.wall_curvature = 1.0 / Rs;
    const fem::CapillaryLiquid zero_g{rho, 0.0, 0.02, fem::ContactLine::free};
    Eigen::VectorXd r(V.size());
    for (int i = 0; i < V.size(); ++i)
        r[i] = V.nodes()[static_cast<std::size_t>(i)][0];
    const fem::SparseMatrix S1 = fem::surface_operator(V, 1, zero_g, g);
    const Eigen::VectorXd Sr = S1 * r;
    const double scale = dense(S1).cwiseAbs().maxCoeff() * r.cwiseAbs().maxCoeff();
    EXPECT_LT(Sr.cwiseAbs().maxCoeff(), 1e-12 * scale);
    // Without the wall's curvature the identity fails by sigma R_s at the contact dof.
    fem::SurfaceGeometry straight = g;
    straight.wall_curvature = 0;
    const Eigen::VectorXd wrong = fem::surface_operator(V, 1, zero_g, straight) * r;
    EXPECT_NEAR(wrong.cwiseAbs().maxCoeff(), zero_g.surface_tension * Rs, 1e-12);

    const fem::CapillaryLiquid with_g{rho, 0.5, 0.02, fem::ContactLine::free};
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(V.size());
    const Eigen::VectorXd rest = fem::surface_operator(V, 0, with_g, g) * one -
                                 rho * with_g.axial_acceleration * (fem::surface_mass(V) * one);
    const auto contact = fem::contact_dofs(V);
    ASSERT_EQ(contact.size(), 1u);
    const double weight =
        (rho * with_g.axial_acceleration * (fem::surface_mass(V) * one)).cwiseAbs().maxCoeff();
    for (int i = 0; i < V.size(); ++i)
        EXPECT_NEAR(rest[i], i == contact[0] ? -with_g.surface_tension : 0.0, 1e-12 * weight) << i;
}

// At sigma = 0 the surface problem is the 1-g one: omega^2 = a_x kappa of fem/slosh_problem, on a
// tank that is not a cylinder (a sphere at 60 % height) and every order.
TEST(CapillaryModes, WithoutSurfaceTensionReproduceTheGravitySolver) {
    const double Rs = 1.0;
    fem::ProblemSettings s = fem::preset("medium");
    s.orders = {0, 1, 2};
    s.modes = 4;
    fem::SloshProblem p(test::sphere_loop(Rs), 0.2 * Rs, s);
    p.setup();
    p.solve();
    const fem::CapillaryLiquid gravity{rho, 9.80665, 0.0, fem::ContactLine::free};
    for (int m : {0, 1, 2}) {
        const auto r = fem::capillary_modes(p.space(), p.stiffness_of(m), m, gravity, {}, 4);
        ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
        int k = 0;
        for (const auto& md : p.modes()) {
            if (md.m != m)
                continue;
            const double expected = gravity.axial_acceleration * md.kappa;
            // Both solve the same discrete problem; the Lanczos tolerance is 1e-12.
            EXPECT_NEAR(r.modes[static_cast<std::size_t>(k)].omega2 / expected, 1.0, 1e-10)
                << "m=" << m << " n=" << md.n;
            ++k;
        }
    }
    // The slosh-mass height from the modal moment is fem/analog's h - d_n, whose closed form
    // used omega^2 = a_x kappa and Green's identity with x z: the same discrete modes, so to the
    // eigen-solution's accuracy, relative to the radius.
    const fem::MechanicalAnalog analog = p.analog(rho, gravity.axial_acceleration);
    const auto r = fem::capillary_modes(p.space(), p.stiffness_of(1), 1, gravity, {}, 4);
    ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
    for (std::size_t k = 0; k < analog.modes.size() && k < r.modes.size(); ++k)
        EXPECT_NEAR(fem::capillary_slosh_mass_height(p.space(), r.modes[k]), analog.modes[k].height,
                    1e-8 * Rs)
            << "n=" << k + 1;
}

// Free contact line, contact angle 90 degrees, flat cylinder: omega^2 = (a_x k + sigma k^3/rho)
// tanh(k h), k = j'_{m,n} / R, to 1e-8 from Bo = 0.1 to 1e4 and at zero gravity (fine preset,
// P4); the FEM values are upper bounds (a Ritz method on both quotients).
TEST(CapillaryModes, FreeContactLineMatchesTheFlatCylinderTo1e8) {
    auto p = cylinder_problem("fine");
    for (double bond : {0.0, 0.1, 1.0, 10.0, 100.0, 1e4}) {
        const fem::CapillaryLiquid liquid = liquid_at(bond);
        const verify::CapillaryCylinder exact{R, depth, rho, liquid.axial_acceleration, 1.0};
        double worst = 0;
        for (int m : {0, 1, 2}) {
            const auto r = fem::capillary_modes(p.space(), p.stiffness_of(m), m, liquid, {}, 4);
            ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
            for (const auto& md : r.modes) {
                const double rel = md.omega2 / verify::free_edge_omega2(exact, m, md.n) - 1.0;
                worst = std::max(worst, std::abs(rel));
                EXPECT_LT(std::abs(rel), 1e-8) << "Bo=" << bond << " m=" << m << " n=" << md.n;
                EXPECT_GT(rel, -1e-11) << "upper bound, Bo=" << bond << " m=" << m;
            }
        }
        std::printf("free contact line, Bo = %g: worst relative error in omega^2 %.2e (%d "
                    "unknowns)\n",
                    bond, worst, p.space().size());
    }
}

// The observed order of convergence of omega^2 on three meshes halving in size, P2: the error of
// an eigenvalue of a conforming Ritz method is O(h^{2p}) = O(h^4) for smooth modes.
TEST(CapillaryModes, FreeContactLineConvergesAtOrder2p) {
    for (double bond : {0.0, 0.1, 100.0}) {
        const fem::CapillaryLiquid liquid = liquid_at(bond);
        const verify::CapillaryCylinder exact{R, depth, rho, liquid.axial_acceleration, 1.0};
        std::vector<double> h, err;
        for (double scale : {1.0, 0.5, 0.25}) {
            auto p = cylinder_problem("coarse", scale);
            const auto r = fem::capillary_modes(p.space(), p.stiffness_of(1), 1, liquid, {}, 2);
            ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
            h.push_back(scale);
            err.push_back(r.modes[1].omega2 / verify::free_edge_omega2(exact, 1, 2) - 1.0);
        }
        const double order = test::fitted_rate(h, err);
        std::printf("free contact line, Bo = %g, m = 1, n = 2, P2: errors %.2e %.2e %.2e, observed "
                    "order %.2f\n",
                    bond, err[0], err[1], err[2], order);
        EXPECT_GT(order, 3.5) << "Bo=" << bond;
        EXPECT_LT(order, 4.6) << "Bo=" << bond;
    }
}

// Pinned contact line: against the Bessel series with the contact-line constraint
// (verify/legacy/capillary_cylinder) to 1e-6, and between consecutive free-edge values.
TEST(CapillaryModes, PinnedContactLineMatchesTheBesselSeriesAndLiesBetweenFreeValues) {
    auto p = cylinder_problem("fine");
    for (double bond : {0.0, 1.0, 100.0}) {
        const double worst_allowed = 1e-6;
        double worst = 0;
        for (int m : {0, 1}) {
            const auto pinned = fem::capillary_modes(
                p.space(), p.stiffness_of(m), m, liquid_at(bond, fem::ContactLine::pinned), {}, 3);
            ASSERT_EQ(pinned.status, fem::EigenStatus::converged) << pinned.message;
            const verify::CapillaryCylinder c{R, depth, rho, bond / (rho * R * R), 1.0};
            for (const auto& md : pinned.modes) {
                const double series = verify::pinned_edge_omega2(c, m, md.n);
                const double rel = md.omega2 / series - 1.0;
                worst = std::max(worst, std::abs(rel));
                EXPECT_LT(std::abs(rel), worst_allowed)
                    << "Bo=" << bond << " m=" << m << " n=" << md.n;
                EXPECT_GT(md.omega2, verify::free_edge_omega2(c, m, md.n));
                EXPECT_LT(md.omega2, verify::free_edge_omega2(c, m, md.n + 1));
            }
        }
        std::printf("pinned contact line, Bo = %g: worst relative difference from the Bessel "
                    "series %.2e\n",
                    bond, worst);
    }
}

// The free-edge modes of the flat cylinder have the gravity modes' shapes at every Bo, so their
// slosh masses are the 1-g ones: m_n / M = 2 tanh(e h / R) / (e (e^2 - 1) h / R), e = j'_{1,n}
// (physics.md section 3), at zero gravity too. The pinned first mode's mass is printed beside it.
TEST(CapillaryModes, SloshMassesOfTheFreeEdgeCylinderAreTheGravityOnes) {
    auto p = cylinder_problem("fine");
    const double M = rho * M_PI * R * R * depth;
    for (double bond : {0.0, 1.0, 1e4}) {
        const auto r =
            fem::capillary_modes(p.space(), p.stiffness_of(1), 1, liquid_at(bond), {}, 3);
        ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
        for (const auto& md : r.modes) {
            const double e = verify::bessel_derivative_root(1, md.n);
            const double exact = M * 2 * std::tanh(e * depth / R) / (e * (e * e - 1) * depth / R);
            EXPECT_NEAR(fem::capillary_slosh_mass(p.space(), md, rho) / exact, 1.0, 1e-7)
                << "Bo=" << bond << " n=" << md.n;
        }
        const auto pinned = fem::capillary_modes(p.space(), p.stiffness_of(1), 1,
                                                 liquid_at(bond, fem::ContactLine::pinned), {}, 1);
        ASSERT_EQ(pinned.status, fem::EigenStatus::converged) << pinned.message;
        std::printf("Bo = %g: first slosh mass %.6f of the liquid mass free, %.6f pinned\n", bond,
                    fem::capillary_slosh_mass(p.space(), r.modes[0], rho) / M,
                    fem::capillary_slosh_mass(p.space(), pinned.modes[0], rho) / M);
    }
}

// The free-edge cylinder's shapes do not depend on Bo, so neither does the height at which its
// modal moment puts the slosh mass: it is the 1-g one at every Bo, zero gravity included, whose
// closed form is NSTS 08209's d_n = (2 R / e) tanh(e h / 2 R) below the surface, e = j'_{1,n}
// (physics.md section 3). The contact line's pull enters the moment at low Bo; the height
// stays. Fine preset, P4: to 1e-7 of the radius, as the masses above.
TEST(CapillaryModes, SloshMassHeightsOfTheFreeEdgeCylinderAreTheGravityOnes) {
    auto p = cylinder_problem("fine");
    for (double bond : {0.0, 1.0, 1e4}) {
        const auto r =
            fem::capillary_modes(p.space(), p.stiffness_of(1), 1, liquid_at(bond), {}, 3);
        ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
        for (const auto& md : r.modes) {
            const double e = verify::bessel_derivative_root(1, md.n);
            const double exact = depth - (2 * R / e) * std::tanh(e * depth / (2 * R));
            EXPECT_NEAR(fem::capillary_slosh_mass_height(p.space(), md), exact, 1e-7 * R)
                << "Bo=" << bond << " n=" << md.n;
        }
        const auto pinned = fem::capillary_modes(p.space(), p.stiffness_of(1), 1,
                                                 liquid_at(bond, fem::ContactLine::pinned), {}, 1);
        ASSERT_EQ(pinned.status, fem::EigenStatus::converged) << pinned.message;
        std::printf("Bo = %g: first slosh mass %.6f m below the surface free, %.6f m pinned\n",
                    bond, depth - fem::capillary_slosh_mass_height(p.space(), r.modes[0]),
                    depth - fem::capillary_slosh_mass_height(p.space(), pinned.modes[0]));
    }
}

// Half a sphere of liquid, flat meniscus at the equator, contact angle 90 degrees (an equilibrium
// at any Bo): the wall's pressure acts through the centre and so does the contact line's pull
// (along the meniscus, normal to the wall), so the liquid exerts no moment about the centre. The
// analog's moment about it, m omega^2 z x + m a_x x, then vanishes: the slosh mass sits a_x /
// omega^2 below the centre (the pendulum's hinge at the centre, physics.md section 2), at the
// centre itself at zero gravity. It tests the moment integral on a curved wall with the contact
// line's pull. On the mesh the wall is the isoparametric P2 circle, not the sphere, so the
// identity holds to the wall's geometric error: the largest difference over the first three
// modes, relative to the radius, on three meshes halving, falls at the order of the isoparametric
// eigen-solution, h^(2p) = h^4 (measured 4.7-4.8: the coarsest mesh lies before the asymptotic
// range), asserted in [3.5, 6], and is below 1e-7 on the finest (measured 1.1e-8).
TEST(CapillaryModes, SloshMassInAHalfSphereHangsFromTheCentre) {
    const double Rs = 0.8, sigma = 0.02;
    fem::SurfaceGeometry g;
    g.wall_curvature = 1.0 / Rs;
    for (double bond : {0.0, 1.0, 10.0}) {
        const fem::CapillaryLiquid liquid{rho, bond * sigma / (rho * Rs * Rs), sigma,
                                          fem::ContactLine::free};
        std::vector<double> h, worst;
        for (double scale : {1.0, 0.5, 0.25}) {
            fem::ProblemSettings s = fem::preset("coarse");
            s.mesh.scale = scale;
            fem::SloshProblem p(test::sphere_loop(Rs), 0.0, s);
            p.setup();
            std::vector<Eigen::VectorXd> neutral;
            if (bond == 0) { // the rigid rotation about the centre, a zero mode (theory.md)
                Eigen::VectorXd r = Eigen::VectorXd::Zero(p.space().size());
                for (int i : p.space().surface_dofs())
                    r[i] = p.space().nodes()[static_cast<std::size_t>(i)][0];
                neutral.push_back(r);
            }
            const auto res =
                fem::capillary_modes(p.space(), p.stiffness_of(1), 1, liquid, g, 3, neutral);
            ASSERT_EQ(res.status, fem::EigenStatus::converged) << res.message;
            double w = 0;
            for (const auto& md : res.modes) {
                const double z = fem::capillary_slosh_mass_height(p.space(), md);
                w = std::max(w, std::abs(z + liquid.axial_acceleration / md.omega2) / Rs);
            }
            h.push_back(scale);
            worst.push_back(w);
        }
        const double order = test::fitted_rate(h, worst);
        std::printf("half sphere, Bo = %g: slosh mass's distance from a_x / omega^2 below the "
                    "centre, over the radius: %.2e %.2e %.2e, observed order %.2f\n",
                    bond, worst[0], worst[1], worst[2], order);
        EXPECT_GT(order, 3.5) << "Bo=" << bond;
        EXPECT_LT(order, 6.0) << "Bo=" << bond;
        EXPECT_LT(worst.back(), 1e-7) << "Bo=" << bond;
    }
}

// Annular free surfaces (docs/theory.md, "Annular free surfaces"): the flat-bottom annular
// cylinder (a central column of radius b_in inside the wall R), both lines free or both pinned.
namespace {

constexpr double b_in = 0.5;

fem::SloshProblem annulus_problem(const std::string& preset, double scale = 1.0) {
    fem::ProblemSettings s = fem::preset(preset);
    s.mesh.scale = scale;
    s.orders = {0, 1, 2};
    fem::SloshProblem p(test::annulus_loop(b_in, R, 2 * depth), depth, s);
    p.setup();
    return p;
}

verify::CapillaryAnnulus annulus_at(double bond) {
    return {b_in, R, depth, rho, bond / (rho * R * R), 1.0};
}

} // namespace

// Free lines on the annulus, 90 degrees at both walls: omega^2 = (a_x k + sigma k^3 / rho)
// tanh(k h), k the roots of J_m'(k b) Y_m'(k R) - J_m'(k R) Y_m'(k b) (verify/legacy/
// capillary_annulus), to 1e-8 from zero gravity to Bo = 1e4 at the fine preset; upper bounds.
TEST(CapillaryModes, AnnulusFreeLinesMatchTheCrossProductRootsTo1e8) {
    auto p = annulus_problem("fine", 0.5);
    for (double bond : {0.0, 0.1, 1.0, 10.0, 100.0, 1e4}) {
        const fem::CapillaryLiquid liquid = liquid_at(bond);
        double worst = 0;
        for (int m : {0, 1, 2}) {
            const auto r = fem::capillary_modes(p.space(), p.stiffness_of(m), m, liquid, {}, 4);
            ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
            for (const auto& md : r.modes) {
                const double rel =
                    md.omega2 / verify::annulus_free_omega2(annulus_at(bond), m, md.n) - 1.0;
                worst = std::max(worst, std::abs(rel));
                EXPECT_LT(std::abs(rel), 1e-8) << "Bo=" << bond << " m=" << m << " n=" << md.n;
                EXPECT_GT(rel, -1e-11) << "upper bound, Bo=" << bond << " m=" << m;
            }
        }
        std::printf("annulus b/R = %g, free lines, Bo = %g: worst relative error in omega^2 %.2e "
                    "(%d unknowns)\n",
                    b_in / R, bond, worst, p.space().size());
    }
}

// The observed order on the annulus, P2, three meshes halving: 2p = 4 (m = 0, 1, 2; n = 2).
TEST(CapillaryModes, AnnulusFreeLinesConvergeAtOrder2p) {
    for (double bond : {0.0, 100.0})
        for (int m : {0, 1, 2}) {
            std::vector<double> h, err;
            for (double scale : {1.0, 0.5, 0.25}) {
                auto p = annulus_problem("coarse", scale);
                const auto r =
                    fem::capillary_modes(p.space(), p.stiffness_of(m), m, liquid_at(bond), {}, 2);
                ASSERT_EQ(r.status, fem::EigenStatus::converged) << r.message;
                h.push_back(scale);
                err.push_back(
                    r.modes[1].omega2 / verify::annulus_free_omega2(annulus_at(bond), m, 2) - 1.0);
            }
            const double order = test::fitted_rate(h, err);
            std::printf("annulus, free lines, Bo = %g, m = %d, n = 2, P2: errors %.2e %.2e %.2e, "
                        "observed order %.2f\n",
                        bond, m, err[0], err[1], err[2], order);
            EXPECT_GT(order, 3.5) << "Bo=" << bond << " m=" << m;
            EXPECT_LT(order, 4.6) << "Bo=" << bond << " m=" << m;
        }
}

// Both lines pinned: the pinned problem is the free one restricted to eta(b) = eta(R) = 0, two
// constraints, so by the min-max principle its n-th value lies between the free n-th and
// (n+2)-th (one constraint would give the (n+1)-th): asserted against the exact free values. And
// against the two-multiplier series in the free annular modes to 1e-6.
TEST(CapillaryModes, AnnulusPinnedLinesMatchTheSeriesAndInterlaceByTwoRanks) {
    auto p = annulus_problem("fine", 0.5);
    for (double bond : {0.0, 1.0, 100.0}) {
        double worst = 0;
        for (int m : {0, 1, 2}) {
            const auto pinned = fem::capillary_modes(
                p.space(), p.stiffness_of(m), m, liquid_at(bond, fem::ContactLine::pinned), {}, 3);
            ASSERT_EQ(pinned.status, fem::EigenStatus::converged) << pinned.message;
            const auto c = annulus_at(bond);
            for (const auto& md : pinned.modes) {
                EXPECT_GT(md.omega2, verify::annulus_free_omega2(c, m, md.n));
                EXPECT_LT(md.omega2, verify::annulus_free_omega2(c, m, md.n + 2));
                const double rel = md.omega2 / verify::annulus_pinned_omega2(c, m, md.n) - 1.0;
                worst = std::max(worst, std::abs(rel));
                EXPECT_LT(std::abs(rel), 1e-6) << "Bo=" << bond << " m=" << m << " n=" << md.n;
            }
        }
        std::printf("annulus, pinned lines, Bo = %g: worst relative difference from the "
                    "two-multiplier series %.2e\n",
                    bond, worst);
    }
}

// The inner line's sign on a curved wall: liquid between concentric spheres (b < Rs) to the
// equator at zero gravity may turn rigidly about the centre, so eta = r (m = 1) is an exact null
// vector of S with both contact terms (k_w = +1/Rs outside, -1/b inside): sigma int (chi_r +
// chi / r) r dr = sigma (Rs chi(Rs) - b chi(b)) is cancelled by -sigma Rs chi(Rs) + sigma b chi(b).
// With the inner curvature's sign turned it fails by 2 sigma b at the inner contact dof.
TEST(CapillarySurfaceOperator, RigidRotationBetweenConcentricSpheresCostsNothing) {
    const double b = 0.4, Rs = 1.0, sigma = 0.03;
    mesh::MeshOptions o;
    o.surface_size = o.global_size = 0.1;
    const mesh::TriMesh tri = mesh::triangulate(test::concentric_shell_region(b, Rs), o);
    const fem::FunctionSpace V(tri, 2);
    const auto contact = fem::contact_dofs(V);
    ASSERT_EQ(contact.size(), 2u);
    fem::SurfaceGeometry g;
    g.contacts = {{Rs, 0, M_PI / 2, 1 / Rs}, {b, 0, M_PI / 2, -1 / b}};
    const fem::CapillaryLiquid zero_g{rho, 0.0, sigma, fem::ContactLine::free};
    Eigen::VectorXd r(V.size());
    for (int i = 0; i < V.size(); ++i)
        r[i] = V.nodes()[static_cast<std::size_t>(i)][0];
    const fem::SparseMatrix S = fem::surface_operator(V, 1, zero_g, g);
    const double scale = dense(S).cwiseAbs().maxCoeff() * Rs;
    EXPECT_LT((S * r).cwiseAbs().maxCoeff(), 1e-12 * scale);

    fem::SurfaceGeometry turned = g;
    turned.contacts[1].wall_curvature = 1 / b;
    const Eigen::VectorXd wrong = fem::surface_operator(V, 1, zero_g, turned) * r;
    for (int i = 0; i < V.size(); ++i) {
        const bool inner = std::abs(V.nodes()[static_cast<std::size_t>(i)][0] - b) < 1e-12 &&
                           std::abs(V.nodes()[static_cast<std::size_t>(i)][1]) < 1e-12;
        EXPECT_NEAR(wrong[i], inner ? -2 * sigma * b : 0.0, 1e-12 * scale) << i;
    }
    // Solved with the rotation as a known neutral mode, the others are positive and the
    // rotation's omega^2 on the mesh is at rounding level of the lowest other one.
    const auto res = fem::capillary_modes(V, fem::stiffness(V, 1, 1), 1, zero_g, g, 2, {r});
    ASSERT_EQ(res.status, fem::EigenStatus::converged) << res.message;
    ASSERT_EQ(res.neutral_omega2.size(), 1u);
    EXPECT_LT(std::abs(res.neutral_omega2[0]), 1e-10 * res.modes[0].omega2);
}

// Per-contact data must name each contact point once.
TEST(CapillarySurfaceOperator, RefusesContactDataThatDoesNotMatchTheContactPoints) {
    auto p = annulus_problem("coarse");
    fem::SurfaceGeometry g;
    g.contacts = {{R, depth, M_PI / 2, 0}};
    EXPECT_THROW(fem::surface_operator(p.space(), 1, liquid_at(1.0), g), std::invalid_argument);
    g.contacts = {{R, depth, M_PI / 2, 0}, {R, depth, M_PI / 2, 0}};
    EXPECT_THROW(fem::surface_operator(p.space(), 1, liquid_at(1.0), g), std::invalid_argument);
    g.contacts = {{R, depth, M_PI / 2, 0}, {b_in, depth, M_PI / 2, 0}};
    EXPECT_NO_THROW(fem::surface_operator(p.space(), 1, liquid_at(1.0), g));
}
