// Capillary-gravity modes of a tank case (verify/analysis/capillary_analysis): where the flat
// surface meets the wall, and which contact angles a flat meniscus takes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../support.hpp"
#include "mesh/meniscus_region.hpp"
#include "mesh/mesher.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/analysis/meniscus_geometry.hpp"
#include "verify/legacy/capillary_annulus.hpp"
#include "verify/legacy/capillary_cylinder.hpp"

#include <cstdio>

using namespace slosh;

namespace {
constexpr double deg = std::numbers::pi / 180;
}

// The wall's angle to a flat surface through the liquid: 90 deg on a cylinder, 45 deg in the
// 45-degree cone (vertex down), 90 deg + latitude on a sphere (the wall leans over the liquid
// above the equator); the wall curvature 0 on straight walls and 1 / R on the sphere.
TEST(CapillaryAnalysis, ContactPointsOfTheFlatSurface) {
    auto one = [](const mesh::BoundaryLoop& loop, double h) {
        const auto c = verify::contact_points(mesh::clip(loop, h));
        EXPECT_EQ(c.size(), 1u);
        return c.at(0);
    };
    auto c = one(test::cylinder_loop(1.0, 2.0), 1.0);
    EXPECT_NEAR(c.angle, 90 * deg, 1e-14);
    EXPECT_NEAR(c.wall_curvature, 0, 1e-12);
    EXPECT_NEAR(c.r, 1.0, 1e-15);
    c = one(test::cone45_loop(2.0), 1.0);
    EXPECT_NEAR(c.angle, 45 * deg, 1e-14);
    const double R = 0.7;
    for (double latitude : {-40.0, 0.0, 30.0}) {
        c = one(test::sphere_loop(R), R * std::sin(latitude * deg));
        EXPECT_NEAR(c.angle, (90 + latitude) * deg, 1e-12) << latitude;
        EXPECT_NEAR(c.wall_curvature * R, 1.0, 1e-8) << latitude;
    }
}

// A contact angle the flat meniscus cannot have curves the meniscus: the modes are solved under
// it, on a mesh of its own (the apex below the wall's contact for a wetting angle); the flat
// angle gives the flat cylinder's exact modes on the problem's mesh.
TEST(CapillaryAnalysis, TakesTheFlatMeniscusAtItsAngleAndCurvesItOtherwise) {
    verify::TankCase tank;
    tank.path = "probe.toml";
    tank.density = 1000;
    tank.surface_tension = 0.07;
    tank.contact_angle = 60 * deg;
    fem::ProblemSettings s = fem::preset("medium");
    s.modes = 2;
    fem::SloshProblem p(test::cylinder_loop(1.0, 2.0), 1.0, s);
    p.setup();
    p.solve();
    const auto curved = verify::capillary_analysis(tank, p, 1e-3);
    EXPECT_EQ(curved.meniscus, "curved");
    EXPECT_NEAR(curved.contact_angle, 60 * deg, 1e-9);
    EXPECT_LT(curved.shape.apex_height, curved.shape.contact.p.z);
    EXPECT_NEAR(curved.shape.contact.p.r, 1.0, 1e-12);
    EXPECT_NEAR(curved.shape.flat_height, 1.0, 1e-9);
    EXPECT_NE(curved.unknowns, p.space().size());
    ASSERT_EQ(curved.modes.size(), 2u);
    tank.contact_angle = 90 * deg;
    const auto c = verify::capillary_analysis(tank, p, 1e-3);
    EXPECT_EQ(c.meniscus, "flat");
    EXPECT_EQ(c.unknowns, p.space().size());
    ASSERT_EQ(c.modes.size(), 2u);
    const verify::CapillaryCylinder exact{1.0, 1.0, 1000, 1e-3, 0.07};
    for (const auto& r : c.modes) {
        EXPECT_NEAR(r.omega * r.omega / verify::free_edge_omega2(exact, 1, r.n), 1.0, 1e-6);
        EXPECT_NEAR(r.omega_flat,
                    std::sqrt(1e-3 * p.modes()[static_cast<std::size_t>(r.n - 1)].kappa), 1e-15);
        EXPECT_TRUE(r.has_pendulum);
        EXPECT_NEAR(r.pendulum_length, 1e-3 / (r.omega * r.omega), 1e-15);
        EXPECT_NEAR(r.spring, r.slosh_mass * r.omega * r.omega, 1e-12 * r.spring);
    }
    EXPECT_NEAR(c.bond_number, 1000 * 1e-3 / 0.07, 1e-12);
    const auto zero_g = verify::capillary_analysis(tank, p, 0.0);
    EXPECT_FALSE(zero_g.modes[0].has_pendulum);
    EXPECT_GT(zero_g.modes[0].spring, 0);
}

namespace {

// A case on a cylinder of radius 1 m, water-like, the acceleration for Bond number `bond` on the
// free-surface radius.
struct CurvedCase {
    verify::TankCase tank;
    double ax = 0;
};
CurvedCase curved_case(double theta_deg, double bond, const std::string& line = "free") {
    CurvedCase c;
    c.tank.path = "curved.toml";
    c.tank.density = 1000;
    c.tank.surface_tension = 0.07;
    c.tank.contact_angle = theta_deg * deg;
    c.tank.contact_line = line;
    c.ax = bond * c.tank.surface_tension / c.tank.density; // R = 1 m
    return c;
}

fem::SloshProblem solved(const mesh::BoundaryLoop& loop, double h, double scale,
                         std::vector<int> orders, int modes) {
    fem::ProblemSettings s = fem::preset("coarse");
    s.mesh.scale = scale;
    s.orders = std::move(orders);
    s.modes = modes;
    fem::SloshProblem p(loop, h, s);
    p.setup();
    p.solve();
    return p;
}

double omega_of(const verify::CapillaryAnalysis& c, int m, int n) {
    for (const auto& r : c.modes)
        if (r.m == m && r.n == n)
            return r.omega;
    ADD_FAILURE() << "no mode m=" << m << " n=" << n;
    return 0;
}

} // namespace

// Under a curved meniscus (a cylinder at 45 deg, Bo = 10) the lowest modes of m = 0 and 1, and
// the first slosh mass and its depth, converge at the Ritz order 2p = 4 of P2: the observed order
// from the differences of four meshes halving, log2(|w_1 - w_2| / |w_2 - w_3|) and the next,
// asserted in [3.3, 5] (the geometry enters through psi, k1, k2 at the quadrature points, exact to
// the meniscus's tolerance, and the P2 boundary through the mid nodes is third order; the coarsest
// mesh may lie before the asymptotic range).
TEST(CapillaryAnalysis, CurvedMeniscusModesConvergeAtOrderFour) {
    const auto c = curved_case(45, 10);
    const auto loop = test::cylinder_loop(1.0, 2.0);
    std::vector<std::vector<double>> w(2); // m = 0, 1
    std::vector<double> mass, depth;       // m = 1, n = 1
    for (double scale : {1.0, 0.5, 0.25, 0.125}) {
        auto p = solved(loop, 1.0, scale, {0, 1}, 1);
        const auto a = verify::capillary_analysis(c.tank, p, c.ax);
        ASSERT_EQ(a.meniscus, "curved");
        for (int m : {0, 1})
            w[static_cast<std::size_t>(m)].push_back(omega_of(a, m, 1));
        for (const auto& r : a.modes)
            if (r.m == 1 && r.n == 1)
                mass.push_back(r.slosh_mass), depth.push_back(r.slosh_depth);
    }
    for (const auto* v : {&mass, &depth}) {
        const double o1 = std::log2(std::abs((*v)[0] - (*v)[1]) / std::abs((*v)[1] - (*v)[2]));
        const double o2 = std::log2(std::abs((*v)[1] - (*v)[2]) / std::abs((*v)[2] - (*v)[3]));
        std::printf("curved meniscus, theta 45 deg, Bo 10, m = 1, n = 1: %s %.12g %.12g %.12g "
                    "%.12g, observed orders %.2f %.2f\n",
                    v == &mass ? "slosh mass [kg]" : "slosh depth [m]", (*v)[0], (*v)[1], (*v)[2],
                    (*v)[3], o1, o2);
        // Measured 3.9 (mass X^2 / mu) and 3.7 (height J / X) on the finest three: the
        // eigenvalues' 2p. A linear functional of the mode such as X need converge only at
        // p + 1 = 3 in general; the floor 3.3 sits above it, so a lost superconvergence (a
        // boundary integral on the wrong edges, a geometry off the curve) fails here.
        EXPECT_GT(o2, 3.3);
        EXPECT_LT(o2, 5.0);
    }
    for (int m : {0, 1}) {
        const auto& v = w[static_cast<std::size_t>(m)];
        const double o1 = std::log2(std::abs(v[0] - v[1]) / std::abs(v[1] - v[2]));
        const double o2 = std::log2(std::abs(v[1] - v[2]) / std::abs(v[2] - v[3]));
        std::printf("curved meniscus, theta 45 deg, Bo 10, m = %d, n = 1: omega %.12g %.12g %.12g "
                    "%.12g rad/s, observed orders %.2f %.2f\n",
                    m, v[0], v[1], v[2], v[3], o1, o2);
        EXPECT_GT(o2, 3.3) << m;
        EXPECT_LT(o2, 5.0) << m;
    }
}

// At Bo = 1e4 the meniscus differs from the flat surface only in a wall layer of the capillary
// length l_c = R / sqrt(Bo) = 0.01 R: the modes' omega^2 tend to the flat meniscus's (the exact
// capillary-gravity values of the flat cylinder, which are the flat-surface model's to
// (j'_{m,n})^2 / Bo), within l_c / R relative, the layer's share of the surface.
TEST(CapillaryAnalysis, CurvedMeniscusModesTendToTheFlatOnesAtLargeBond) {
    const double bond = 1e4;
    const auto c = curved_case(45, bond);
    auto p = solved(test::cylinder_loop(1.0, 2.0), 1.0, 0.5, {0, 1}, 2);
    const auto a = verify::capillary_analysis(c.tank, p, c.ax);
    ASSERT_EQ(a.meniscus, "curved");
    const verify::CapillaryCylinder exact{1.0, 1.0, 1000, c.ax, 0.07};
    const double layer = 1.0 / std::sqrt(bond);
    for (const auto& r : a.modes) {
        const double rel = r.omega * r.omega / verify::free_edge_omega2(exact, r.m, r.n) - 1.0;
        std::printf(
            "Bo 1e4, theta 45 deg: m = %d, n = %d: omega^2 / flat - 1 = %.3e (bound l_c / R "
            "= %.0e)\n",
            r.m, r.n, rel, layer);
        EXPECT_LT(std::abs(rel), layer) << r.m << " " << r.n;
    }
}

// A pinned contact line on the curved meniscus stiffens every mode: omega above the free line's,
// mode by mode (the pinned problem is the free one restricted to eta(c) = 0, so by the min-max
// principle each of its eigenvalues lies at or above the free one of the same rank).
TEST(CapillaryAnalysis, PinnedLineOnACurvedMeniscusIsAboveTheFreeOne) {
    auto p = solved(test::cylinder_loop(1.0, 2.0), 1.0, 1.0, {0, 1}, 3);
    const auto free_ =
        verify::capillary_analysis(curved_case(45, 10).tank, p, curved_case(45, 10).ax);
    const auto pinned_c = curved_case(45, 10, "pinned");
    const auto pinned = verify::capillary_analysis(pinned_c.tank, p, pinned_c.ax);
    ASSERT_EQ(free_.modes.size(), pinned.modes.size());
    for (std::size_t k = 0; k < free_.modes.size(); ++k) {
        EXPECT_EQ(free_.modes[k].m, pinned.modes[k].m);
        EXPECT_EQ(free_.modes[k].n, pinned.modes[k].n);
        EXPECT_GT(pinned.modes[k].omega, free_.modes[k].omega * (1 + 1e-6)) << k;
    }
}

// Zero gravity in a sphere: the rigid rotation about the centre is an exact zero-frequency
// m = 1 mode. The discrete S has it only to the discretisation (its Rayleigh quotient is tiny, of
// either sign), so solved as it is the lowest m = 1 "mode" is that rotation or S fails to be
// positive definite; capillary_analysis reports it apart, with its omega^2 on the mesh, and the
// other modes solved on its complement.
TEST(CapillaryAnalysis, ZeroGravitySphereReportsTheRotationApart) {
    const double Rs = 1.0;
    const auto loop = test::sphere_loop(Rs);
    auto c = curved_case(60, 0);
    auto p = solved(loop, -0.2, 1.0, {1}, 2);
    const auto a = verify::capillary_analysis(c.tank, p, 0.0);
    EXPECT_EQ(a.meniscus, "curved");
    ASSERT_EQ(a.neutral.size(), 1u);
    EXPECT_EQ(a.neutral[0].m, 1);
    ASSERT_EQ(a.modes.size(), 2u);
    const double lowest = a.modes[0].omega * a.modes[0].omega;
    std::printf("zero-g sphere, 60 deg: the rotation's omega^2 on the mesh %.2e rad^2/s^2; the "
                "lowest other m = 1 mode %.4e rad^2/s^2\n",
                a.neutral[0].omega2_on_mesh, lowest);
    // The rotation's q of MeniscusGeometry.SphereRotationIsANullVectorOfTheSurfaceOperator is
    // below 1e-8 at this mesh: its omega^2 is below 1e-6 of the next mode's.
    EXPECT_LT(std::abs(a.neutral[0].omega2_on_mesh), 1e-6 * lowest);
    // Solved without it, the rotation is the lowest m = 1 value, or the solve fails on it (S found
    // indefinite, or mu = 1 / (rho omega^2) so large that its residual fails: measured 1.8e-5).
    {
        const auto shape = verify::static_meniscus(c.tank, p, 0.0);
        const mesh::TriMesh mesh =
            mesh::triangulate(mesh::meniscus_region(loop, shape), p.settings().mesh);
        const fem::FunctionSpace V(mesh, p.settings().element_order);
        const fem::CapillaryLiquid liquid{c.tank.density, 0.0, c.tank.surface_tension,
                                          fem::ContactLine::free};
        const auto r = fem::capillary_modes(V, fem::stiffness(V, 1), 1, liquid,
                                            verify::surface_geometry(shape), 2);
        if (r.status == fem::EigenStatus::converged)
            EXPECT_LT(r.modes[0].omega2, 1e-6 * lowest);
        else
            EXPECT_TRUE(r.message.find("not positive definite") != std::string::npos ||
                        r.message.find("mode 1 of m=1") != std::string::npos)
                << r.message;
    }
    // Perfect wetting in a sphere at zero gravity closes the gas into a bubble.
    c.tank.contact_angle = 1e-3 * deg;
    auto wet = solved(loop, 0.2, 1.0, {1}, 1);
    try {
        verify::capillary_analysis(c.tank, wet, 0.0);
        FAIL();
    } catch (const verify::InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("curved.toml: liquid.contact_angle"), std::string::npos) << w;
        EXPECT_NE(w.find("no axisymmetric meniscus"), std::string::npos) << w;
    }
}

// A meniscus held at a corner of the wall (a cylinder of radius 1 m widening at 45 deg above
// z = 2 m, zero gravity, 30 deg, the volume of the cap through the corner at 50 deg to the
// cylinder, mesh::Meniscus::at_corner): the edge holds the line, so the modes take it pinned
// although the case says free, and are those of the same case with a pinned line; the analysis
// says so.
TEST(CapillaryAnalysis, AMeniscusHeldAtACornerIsPinned) {
    mesh::Contour c;
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{0, 0}, mesh::Point{1, 0}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{1, 0}, mesh::Point{1, 2}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{1, 2}, mesh::Point{1.8, 2.8}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{1.8, 2.8}, mesh::Point{0, 2.8}));
    const mesh::BoundaryLoop loop = c.close();
    const double psi = 40 * deg, rho = 1 / std::sin(psi), H = rho * (1 - std::cos(psi));
    const double V = std::numbers::pi * 2 - std::numbers::pi * H * H * (3 * rho - H) / 3;
    // The flat surface of that volume, in the cylinder.
    const double h = V / std::numbers::pi;
    auto p = solved(loop, h, 1.0, {0, 1}, 2);
    const auto free_ = verify::capillary_analysis(curved_case(30, 0).tank, p, 0.0);
    const auto pinned = verify::capillary_analysis(curved_case(30, 0, "pinned").tank, p, 0.0);
    ASSERT_EQ(free_.meniscus, "curved");
    EXPECT_TRUE(free_.held_at_corner);
    EXPECT_EQ(free_.contact_line, "pinned");
    EXPECT_NEAR(free_.shape.contact.p.z, 2.0, 1e-8);
    EXPECT_NEAR(free_.contact_angle, 50 * deg, 1e-8);
    ASSERT_EQ(free_.modes.size(), pinned.modes.size());
    for (std::size_t k = 0; k < free_.modes.size(); ++k)
        EXPECT_EQ(free_.modes[k].omega, pinned.modes[k].omega) << k;
    EXPECT_TRUE(free_.neutral.empty()); // no free rotation of a pinned line
}

// An annular free surface meets the wall twice. Its contact points carry the wall's curvature in
// the counter-clockwise convention fem takes unchanged: inside a torus tube (radius bt) +1/bt at
// both lines, the liquid inside the tube at each; between concentric spheres +1/R at the outer and
// -1/b at the inner (the contour turns clockwise round the inner sphere, away from the liquid);
// 0 on a central column. The angles are 90 deg at each: the flat surface is the equilibrium.
TEST(CapillaryAnalysis, ContactPointsOfAnAnnularSurface) {
    const double bt = 0.5, ct = 2.0;
    auto torus = verify::contact_points(mesh::clip(test::torus_loop(ct, bt), 0.0));
    ASSERT_EQ(torus.size(), 2u);
    for (const auto& c : torus) {
        EXPECT_NEAR(c.angle, 90 * deg, 1e-12);
        EXPECT_NEAR(c.wall_curvature * bt, 1.0, 1e-8);
        EXPECT_NEAR(std::abs(c.r - ct), bt, 1e-12);
    }
    const double b = 0.4, R = 1.0;
    const auto shell = verify::contact_points(test::concentric_shell_region(b, R));
    ASSERT_EQ(shell.size(), 2u);
    for (const auto& c : shell) {
        EXPECT_NEAR(c.angle, 90 * deg, 1e-12);
        EXPECT_NEAR(c.wall_curvature, c.r > 0.5 * (b + R) ? 1 / R : -1 / b, 1e-7) << c.r;
    }
    const auto column = verify::contact_points(mesh::clip(test::annulus_loop(0.5, 1.0, 2.0), 1.0));
    ASSERT_EQ(column.size(), 2u);
    for (const auto& c : column) {
        EXPECT_NEAR(c.angle, 90 * deg, 1e-14);
        EXPECT_NEAR(c.wall_curvature, 0.0, 1e-12);
    }
}

// The annular tank (central column b = 0.5 m, wall 1 m, depth 1 m) at 90 deg: the flat meniscus
// on the problem's own mesh, both lines listed (outer first), the modes the cross-product roots'
// (verify/legacy/capillary_annulus) to 2e-4 at the coarse preset at half size (P2; its error
// there is 7e-5 for m = 0, n = 2 and 8e-6 for m = 1, 2, test
// CapillaryModes.AnnulusFreeLinesConvergeAtOrder2p); pinned, the two-multiplier series' to 1e-3
// (a pinned line converges more slowly, the potential singular where eta = 0 meets the
// free-surface condition: measured 2.0e-4 here, 7.5e-8 at the fine preset in
// CapillaryModes.AnnulusPinnedLines*). Far below the change a wrong line condition makes (the
// free and pinned values differ by more than 10 %). The shape spans the annulus.
TEST(CapillaryAnalysis, AnnularTankTakesTheFlatMeniscusAtBothLines) {
    const double b = 0.5, R = 1.0, h = 1.0;
    for (const std::string line : {"free", "pinned"}) {
        auto c = curved_case(90, 10, line);
        auto p = solved(test::annulus_loop(b, R, 2 * h), h, 0.5, {0, 1, 2}, 2);
        const auto a = verify::capillary_analysis(c.tank, p, c.ax);
        EXPECT_EQ(a.meniscus, "flat");
        EXPECT_EQ(a.unknowns, p.space().size());
        ASSERT_EQ(a.contacts.size(), 2u);
        EXPECT_NEAR(a.contacts[0].r, R, 1e-14);
        EXPECT_NEAR(a.contacts[1].r, b, 1e-14);
        EXPECT_NEAR(a.shape.points.front().r, b, 1e-14);
        EXPECT_NEAR(a.shape.points.back().r, R, 1e-14);
        ASSERT_EQ(a.modes.size(), 6u);
        const verify::CapillaryAnnulus exact{b, R, h, c.tank.density, c.ax, c.tank.surface_tension};
        for (const auto& r : a.modes) {
            const double w2 = line == "free" ? verify::annulus_free_omega2(exact, r.m, r.n)
                                             : verify::annulus_pinned_omega2(exact, r.m, r.n);
            EXPECT_NEAR(r.omega * r.omega / w2, 1.0, line == "free" ? 2e-4 : 1e-3)
                << line << " m=" << r.m << " n=" << r.n;
        }
    }
}

// A torus filled to its tube's centre height has a flat equilibrium at 90 deg at both lines, each
// with the tube's curvature +1/bt: its modes are solved (no closed form), and as Bo grows they tend
// to the flat-surface model's like 1/Bo (the capillary terms, the contact lines' among them, are
// sigma / (rho a_x) times the mode's curvatures): from Bo = 1e4 to 1e6 the relative difference
// falls by a factor within [50, 200] of 100 (measured 105; the capillary omega lies below the
// flat one, the contact terms being negative on this wall).
TEST(CapillaryAnalysis, TorusAtItsCentreHeightTendsToTheFlatModelLikeOneOverBond) {
    const double bt = 0.5, ct = 2.0;
    auto p = solved(test::torus_loop(ct, bt), 0.0, 1.0, {0, 1}, 2);
    std::vector<double> gap;
    for (double bond : {1e4, 1e6}) {
        auto c = curved_case(90, bond);
        c.ax = bond * c.tank.surface_tension / (c.tank.density * (ct + bt) * (ct + bt));
        const auto a = verify::capillary_analysis(c.tank, p, c.ax);
        EXPECT_EQ(a.meniscus, "flat");
        ASSERT_EQ(a.contacts.size(), 2u);
        for (const auto& k : a.contacts)
            EXPECT_NEAR(k.wall_curvature * bt, 1.0, 1e-8);
        EXPECT_NEAR(a.bond_number, bond, 1e-9 * bond);
        const auto& r = a.modes.at(2); // m = 1, n = 1
        ASSERT_EQ(r.m, 1);
        gap.push_back(std::abs(r.omega / r.omega_flat - 1));
        std::printf("torus at its centre height, Bo = %g: m = 1, n = 1 omega %.8g rad/s, flat "
                    "model %.8g rad/s (relative %.3e)\n",
                    bond, r.omega, r.omega_flat, gap.back());
    }
    EXPECT_GT(gap[0] / gap[1], 50.0);
    EXPECT_LT(gap[0] / gap[1], 200.0);

    // At low Bo that flat surface is unstable: both walls bend round the liquid, and the contact
    // terms -sigma r k_w eta^2 outweigh the rest for eta = 1 (m = 1, in the discrete space
    // exactly): S(1, 1) = sigma ln((ct + bt) / (ct - bt)) - 2 sigma ct / bt + 2 rho a_x ct bt < 0
    // for Bo = rho a_x (ct + bt)^2 / sigma below (2 ct / bt - ln 5/3) (ct + bt)^2 / (2 ct bt)
    // = 23.4. At Bo = 20 the solve must refuse S as indefinite (measured with slosh modes at its
    // default preset: refused at Bo = 25.3, solved at 33.7).
    auto c = curved_case(90, 20);
    c.ax = 20 * c.tank.surface_tension / (c.tank.density * (ct + bt) * (ct + bt));
    try {
        verify::capillary_analysis(c.tank, p, c.ax);
        ADD_FAILURE() << "an unstable flat surface was solved";
    } catch (const fem::NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos)
            << e.what();
    }
}

// Where the case's angle would curve an annular meniscus (60 deg on the column tank; 90 deg in a
// torus above its centre height, where the flat surface meets the tube at another angle), one
// line names the case file and liquid.contact_angle: the curved annular meniscus is not built.
TEST(CapillaryAnalysis, CurvedAnnularMeniscusIsRefusedInOneLine) {
    auto refusal = [](const mesh::BoundaryLoop& loop, double h, double theta_deg) {
        auto c = curved_case(theta_deg, 10);
        auto p = solved(loop, h, 1.0, {1}, 1);
        try {
            verify::capillary_analysis(c.tank, p, c.ax);
        } catch (const verify::InputError& e) {
            return std::string(e.what());
        }
        return std::string("not refused");
    };
    for (const std::string& w : {refusal(test::annulus_loop(0.5, 1.0, 2.0), 1.0, 60),
                                 refusal(test::torus_loop(2.0, 0.5), 0.2, 90)}) {
        EXPECT_EQ(w.rfind("curved.toml: liquid.contact_angle", 0), 0u) << w;
        EXPECT_NE(w.find("meets the wall at 2 points"), std::string::npos) << w;
        EXPECT_NE(w.find("the curved annular meniscus (a Young-Laplace boundary-value problem "
                         "between two walls) is not built"),
                  std::string::npos)
            << w;
        EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    }
}

// The capillary analog's fixed mass and its height on the flat cylinder with a free line: the
// slosh masses and heights are the 1-g ones at every Bo in the continuous problem (the shapes do
// not depend on it), so the fixed mass M - sum m_n and the height that keeps the centre of mass
// are fem/analog's, at zero gravity too. On a mesh the capillary shapes (with sigma's
// eta_s chi_s term) differ from the 1-g ones by the discretisation: the differences fall with
// the mesh at about the Ritz order (three meshes halving, P2; measured 3.18 to 4.38, the
// coarsest mesh before the asymptotic range), asserted above 2.8, and are below 1e-7 on the
// finest (measured 1.1e-8 and 8.9e-10 m).
TEST(CapillaryAnalysis, FixedMassOfTheFreeEdgeCylinderIsTheGravityOne) {
    for (double bond : {0.0, 1.0, 1e4}) {
        std::vector<double> h, dm, dz;
        for (double scale : {1.0, 0.5, 0.25}) {
            auto p = solved(test::cylinder_loop(1.0, 2.0), 1.0, scale, {0, 1}, 3);
            const fem::MechanicalAnalog g = p.analog(1000, 9.80665);
            const auto c = curved_case(90, bond);
            const auto a = verify::capillary_analysis(c.tank, p, c.ax);
            ASSERT_EQ(a.meniscus, "flat");
            ASSERT_TRUE(a.has_fixed_mass);
            h.push_back(scale);
            dm.push_back(std::abs(a.fixed_mass / g.fixed_mass - 1.0));
            dz.push_back(std::abs(a.fixed_height - g.fixed_height));
        }
        std::printf("Bo %g: fixed mass against 1 g, relative %.2e %.2e %.2e (order %.2f); "
                    "height %.2e %.2e %.2e m (order %.2f)\n",
                    bond, dm[0], dm[1], dm[2], test::fitted_rate(h, dm), dz[0], dz[1], dz[2],
                    test::fitted_rate(h, dz));
        EXPECT_GT(test::fitted_rate(h, dm), 2.8) << bond;
        EXPECT_GT(test::fitted_rate(h, dz), 2.8) << bond;
        EXPECT_LT(dm.back(), 1e-7) << bond;
        EXPECT_LT(dz.back(), 1e-7) << bond;
    }
}
