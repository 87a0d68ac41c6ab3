#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "../support.hpp"
#include "mesh/meniscus.hpp"

using namespace slosh::mesh;

namespace {

constexpr double deg = pi / 180.0;

Meniscus solve(const BoundaryLoop& loop, double volume, double bond, double angle,
               double tolerance = 1e-10, int points = 201) {
    MeniscusInput in;
    in.volume = volume;
    in.bond_number = bond;
    in.reference_length = 1.0;
    in.contact_angle = angle;
    in.tolerance = tolerance;
    in.points = points;
    return solve_meniscus(loop, in);
}

// Volume of the intersection of balls of radii a and b whose centres are d apart.
double lens(double a, double b, double d) {
    return pi * std::pow(a + b - d, 2) *
           (d * d + 2 * d * b - 3 * b * b + 2 * d * a + 6 * b * a - 3 * a * a) / (12 * d);
}

// The spherical cap of radius rho and height h: pi h^2 (3 rho - h) / 3.
double cap_volume(double rho, double h) {
    return pi * h * h * (3 * rho - h) / 3;
}

bool finite(const Meniscus& m) {
    for (const auto& p : m.points)
        if (!std::isfinite(p.s + p.r + p.z + p.psi + p.k1 + p.k2))
            return false;
    return std::isfinite(m.apex_height + m.apex_curvature + m.volume + m.angle_residual);
}

} // namespace

// Zero gravity in a cylinder of radius R: a spherical cap of radius R / |cos theta| (psi at the
// wall 90 deg - theta, and sin(psi) = k0 r on a sphere), its apex where the volume puts it.
TEST(Meniscus, ZeroGravityCylinderIsASphericalCapOfTheAngle) {
    const double R = 1.0, H = 3.0, V = 0.5 * pi * R * R * H;
    const auto loop = slosh::test::cylinder_loop(R, H);
    for (double theta_deg : {0.0, 30.0, 60.0, 120.0, 150.0}) {
        const double theta = theta_deg * deg;
        const Meniscus m = solve(loop, V, 0.0, theta);
        ASSERT_TRUE(m.converged()) << theta_deg << ": " << m.message;
        const double k0 = std::cos(theta) / R, rho = 1.0 / std::abs(k0);
        const double h = rho * (1.0 - std::sin(theta)), sign = k0 > 0 ? 1.0 : -1.0;
        // V = pi R^2 z_wall - sign V_cap, z_wall = z0 + sign h.
        const double z_wall = (V + sign * cap_volume(rho, h)) / (pi * R * R);
        const double z0 = z_wall - sign * h;
        // theta = 0 meets the wall tangentially: the curve's parameters are found to the
        // tolerance, the contact point on the wall only to the square root of the bracket
        // (measured 5e-7; MeniscusInput's note).
        const double point_tol = theta_deg == 0.0 ? 1e-6 : 1e-9;
        EXPECT_NEAR(m.apex_curvature, k0, 1e-9) << theta_deg;
        EXPECT_NEAR(m.apex_height, z0, 1e-9) << theta_deg;
        EXPECT_NEAR(m.contact.p.r, R, 1e-12) << theta_deg;
        EXPECT_NEAR(m.contact.p.z, z_wall, point_tol) << theta_deg;
        EXPECT_NEAR(m.contact.contact_angle, theta, theta_deg == 0.0 ? 1e-6 : 1e-9) << theta_deg;
        EXPECT_NEAR(m.contact.wall_angle, pi / 2, 1e-12);
        EXPECT_NEAR(m.contact.wall_curvature, 0.0, 1e-9);
        // Every point on the sphere through the apex, both curvatures k0.
        const double zc = z0 + sign * rho;
        for (const auto& p : m.points) {
            EXPECT_NEAR(std::hypot(p.r, p.z - zc), rho, 1e-9) << theta_deg << " s " << p.s;
            EXPECT_NEAR(p.k1, k0, 1e-8) << theta_deg << " s " << p.s;
            EXPECT_NEAR(p.k2, k0, 1e-8) << theta_deg << " s " << p.s;
        }
        EXPECT_NEAR(m.volume, V, 1e-9 * V);
    }
}

// Zero gravity in a sphere of radius R: the meniscus is a sphere of radius rho meeting the wall
// at the contact angle, c^2 = R^2 + rho^2 -/+ 2 R rho cos(theta) between the centres (law of
// cosines at the contact point), and the liquid is the ball less the lens of the two (a bubble,
// theta < 90 deg) or the lens itself (a drop, theta > 90 deg). The contact point moves along
// the curved wall; the wall's curvature there is 1 / R.
TEST(Meniscus, ZeroGravitySphereMeetsTheSphericalWallAtTheAngle) {
    const double R = 1.0;
    const auto loop = slosh::test::sphere_loop(R);
    struct Case {
        double theta, rho;
    };
    for (const Case c : {Case{60 * deg, 0.5}, Case{30 * deg, 0.8}, Case{120 * deg, 1.5}}) {
        const bool bubble = c.theta < pi / 2;
        const double d =
            std::sqrt(R * R + c.rho * c.rho - (bubble ? 2 : -2) * R * c.rho * std::cos(c.theta));
        const double V = bubble ? 4 * pi * R * R * R / 3 - lens(R, c.rho, d) : lens(R, c.rho, d);
        const double zc = bubble ? d : -d; // the meniscus sphere's centre
        const Meniscus m = solve(loop, V, 0.0, c.theta);
        ASSERT_TRUE(m.converged()) << c.theta / deg << ": " << m.message;
        EXPECT_NEAR(m.apex_curvature, (bubble ? 1 : -1) / c.rho, 1e-9);
        EXPECT_NEAR(m.apex_height, bubble ? zc - c.rho : zc + c.rho, 1e-9);
        EXPECT_NEAR(norm(m.contact.p), R, 1e-12);
        EXPECT_NEAR(std::hypot(m.contact.p.r, m.contact.p.z - zc), c.rho, 1e-9);
        EXPECT_NEAR(m.contact.contact_angle, c.theta, 1e-9);
        EXPECT_NEAR(m.contact.wall_curvature, 1.0 / R, 1e-8);
        for (const auto& p : m.points)
            EXPECT_NEAR(std::hypot(p.r, p.z - zc), c.rho, 1e-9) << p.s;
    }
}

// A cone (vertex down, wall at 45 deg) at zero gravity: a cap meeting the sloped wall at the
// contact radius r_c with psi = 45 deg - theta there; the volume is the cone's up to r_c less
// the cap. The contact point is found on the sloped wall, not at a given radius.
TEST(Meniscus, ZeroGravityConeMovesTheContactAlongTheSlopedWall) {
    const auto loop = slosh::test::cone45_loop(1.0);
    for (double theta_deg : {15.0, 30.0, 70.0}) {
        const double theta = theta_deg * deg, rc = 0.5, psi = pi / 4 - theta;
        const double rho = rc / std::abs(std::sin(psi)), h = rho * (1 - std::cos(psi));
        const double sign = psi > 0 ? 1.0 : -1.0;
        const double V = pi * rc * rc * rc / 3 - sign * cap_volume(rho, h);
        const Meniscus m = solve(loop, V, 0.0, theta);
        ASSERT_TRUE(m.converged()) << theta_deg << ": " << m.message;
        EXPECT_NEAR(m.contact.p.r, rc, 1e-9) << theta_deg;
        EXPECT_NEAR(m.contact.p.z, rc, 1e-9) << theta_deg;
        EXPECT_NEAR(m.apex_curvature, std::sin(psi) / rc, 1e-9) << theta_deg;
        EXPECT_NEAR(m.apex_height, rc - sign * h, 1e-9) << theta_deg;
        EXPECT_NEAR(m.contact.wall_angle, pi / 4, 1e-12);
    }
}

// A cylinder of radius R to z = 2 R whose wall then turns by 45 deg at a corner: outward (a
// widening cone, the angle through the liquid falls by 45 deg past the corner) or inward (a
// narrowing one, it rises by 45 deg), then a lid.
BoundaryLoop cornered_cylinder(double R, bool widening) {
    Contour c;
    const Point corner{R, 2 * R}, beyond{widening ? 1.8 * R : 0.2 * R, 2.8 * R};
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{R, 0}));
    c.add(std::make_shared<LineSegment>(Point{R, 0}, corner));
    c.add(std::make_shared<LineSegment>(corner, beyond));
    c.add(std::make_shared<LineSegment>(beyond, Point{0, beyond.z}));
    return c.close();
}

// Zero gravity, contact angle 30 deg, the widening corner: a spherical cap through the corner
// whose angle to the cylinder phi lies in [30, 75] deg has the angle asked between its angles to
// the two walls (phi and phi - 45 deg), so the edge holds the line there (Gibbs's condition): the
// solver reports the cap through the corner, its two angles and at_corner. Outside that range
// the line leaves the corner: below it on the cylinder, or above it on the cone, at 30 deg.
TEST(Meniscus, ZeroGravityMeniscusIsHeldAtACornerWithinGibbssRange) {
    const double R = 1.0, theta = 30 * deg, turn = 45 * deg;
    const auto loop = cornered_cylinder(R, true);
    for (double phi_deg : {35.0, 50.0, 70.0, 25.0, 80.0}) {
        const double psi = pi / 2 - phi_deg * deg; // on the vertical wall
        const double rho = R / std::sin(psi), H = rho * (1 - std::cos(psi));
        const double V = pi * R * R * 2 * R - cap_volume(rho, H);
        const Meniscus m = solve(loop, V, 0.0, theta);
        ASSERT_TRUE(m.converged()) << phi_deg << ": " << m.message;
        const bool held = phi_deg * deg >= theta && phi_deg * deg <= theta + turn;
        EXPECT_EQ(m.at_corner, held) << phi_deg;
        if (!held) {
            // The line left the corner: on the wall below (25 deg) or above (80 deg), at 30 deg.
            EXPECT_NEAR(m.contact.contact_angle, theta, 1e-9) << phi_deg;
            EXPECT_EQ(m.contact.p.z < 2 * R, phi_deg < 30) << phi_deg;
            continue;
        }
        // The corner is approached along the branch to its least step, where the trials past it
        // miss the volume by more than the apex's tolerance allows: the contact point ends
        // within 1e-8 of the vertex and the shape and angles within 5e-8 (measured 3.4e-9 in
        // position and 1.1e-8 rad in angle at 35 deg, below 1e-9 at the others).
        constexpr double at_vertex = 5e-8;
        EXPECT_NEAR(m.contact.p.r, R, at_vertex) << phi_deg;
        EXPECT_NEAR(m.contact.p.z, 2 * R, at_vertex) << phi_deg;
        EXPECT_NEAR(m.contact.contact_angle, phi_deg * deg, at_vertex) << phi_deg;
        EXPECT_NEAR(m.corner_angle_beyond, phi_deg * deg - turn, at_vertex) << phi_deg;
        EXPECT_NEAR(m.apex_height, 2 * R - H, at_vertex) << phi_deg;
        EXPECT_NEAR(m.apex_curvature, 1 / rho, at_vertex) << phi_deg;
        for (const auto& p : m.points)
            EXPECT_NEAR(std::hypot(p.r, p.z - (2 * R - H + rho)), rho, at_vertex) << phi_deg;
        EXPECT_NEAR(m.volume, V, 1e-9 * V);
    }
}

// Zero gravity, 30 deg, the narrowing corner: the cap that climbs the cylinder reaches the corner
// at an angle above 30 deg and jumps by +45 deg past it, so the angle asked is not within the
// jump: the line crosses the corner and meets the cone at 30 deg. The cone's wall runs at
// 135 deg, so psi = 105 deg there: a sphere of radius rho = r_c / sin(105 deg) through the
// contact (r_c, 3 R - r_c), the liquid the tank below z_c less the ball's cap below it.
TEST(Meniscus, ZeroGravityMeniscusCrossesACornerOutsideGibbssRange) {
    const double R = 1.0, theta = 30 * deg;
    const auto loop = cornered_cylinder(R, false);
    // (r_c = 0.85 would hold less liquid than the 30 deg cap of the cylinder whose contact is at
    // the corner: that cap, below the corner, is then the meniscus.)
    for (double rc : {0.7, 0.5}) {
        const double zc = 3 * R - rc, psi = 135 * deg - theta, rho = rc / std::sin(psi);
        const double H = rho * (1 - std::cos(psi));
        const double tank = pi * R * R * 2 * R + pi / 3 * (zc - 2 * R) * (R * R + R * rc + rc * rc);
        const double V = tank - cap_volume(rho, H);
        const Meniscus m = solve(loop, V, 0.0, theta);
        ASSERT_TRUE(m.converged()) << rc << ": " << m.message;
        EXPECT_FALSE(m.at_corner);
        EXPECT_NEAR(m.contact.p.r, rc, 1e-9) << rc;
        EXPECT_NEAR(m.contact.p.z, zc, 1e-9) << rc;
        EXPECT_NEAR(m.contact.contact_angle, theta, 1e-9) << rc;
        EXPECT_NEAR(m.apex_height, zc - H, 1e-9) << rc;
        for (const auto& p : m.points)
            EXPECT_NEAR(std::hypot(p.r, p.z - (zc - H + rho)), rho, 1e-9) << rc;
    }
}

// A convex meniscus in the 45-deg cone (vertex down) at Bo from 5 to 120, and in a prolate
// spheroid's bottom: the angle asked (60
// and 120 deg) is above the flat surface's 45 deg, so the surface bends down at the wall. With
// the apex placed high the convex profile closes on the axis as a drop short of the widening
// wall and holds less than the target, so the volume is not monotone in the apex height between
// the axis's ends; the solver found "no equilibrium" there (the apex above the top) until the
// apex heights between were searched. The angle and the volume are met to the tolerance.
TEST(Meniscus, ConvexMeniscusInAConeAtModerateBond) {
    const auto loop = slosh::test::cone45_loop(2.0);
    for (const auto& [theta_deg, bond, h] :
         {std::tuple{60.0, 55.4, 1.06}, std::tuple{60.0, 123.5, 1.59},
          std::tuple{120.0, 5.0, 1.06}}) {
        const double V = pi * h * h * h / 3;
        MeniscusInput in;
        in.volume = V;
        in.bond_number = bond;
        in.reference_length = h;
        in.contact_angle = theta_deg * deg;
        const Meniscus m = solve_meniscus(loop, in);
        ASSERT_TRUE(m.converged()) << theta_deg << " Bo " << bond << ": " << m.message;
        EXPECT_NEAR(m.contact.contact_angle, theta_deg * deg, 1e-8) << theta_deg;
        EXPECT_NEAR(m.volume, V, 1e-9 * V) << theta_deg;
        EXPECT_NEAR(m.contact.p.r, m.contact.p.z, 1e-9) << "on the cone's wall";
        EXPECT_LT(m.contact.p.z, h) << "bent down at the wall";
        EXPECT_TRUE(finite(m));
    }
    // A non-wetting puddle in the narrowing bottom of a prolate spheroid (semi-axes 1 m and 2 m,
    // 15 % of its volume, 120 deg, Bo = 36 on the flat surface's 0.86 m): the volume's root among
    // the drops above was taken, and the branch ended 0.15 deg short of the angle.
    Contour c;
    c.add(EllipticalArc::through({0, 0}, 1.0, 2.0, {0, -2.0}, {0, 2.0}, true));
    const BoundaryLoop spheroid = c.close();
    const double V = 0.15 * 4 * pi * 2.0 / 3;
    MeniscusInput in;
    in.volume = V;
    in.bond_number = 36.2199;
    in.reference_length = 0.859465;
    in.contact_angle = 120 * deg;
    const Meniscus m = solve_meniscus(spheroid, in);
    ASSERT_TRUE(m.converged()) << m.message;
    EXPECT_NEAR(m.contact.contact_angle, 120 * deg, 1e-8);
    EXPECT_NEAR(m.volume, V, 1e-9 * V);
    EXPECT_NEAR(m.contact.p.r * m.contact.p.r + m.contact.p.z * m.contact.p.z / 4, 1.0, 1e-9);
}

// A large tank: the rise at a vertical wall tends to the plane wall's l_c sqrt(2 (1 - sin
// theta)) (the classical first integral of the planar Young-Laplace equation). The azimuthal
// curvature sin(psi) / R adds, to first order in l_c / R, h^2 = h0^2 + 2 I l_c / R (in l_c),
// I = int_0^h0 sin(psi) dz on the planar solution = 4/3 (1 - ((1 + sin theta) / 2)^(3/2)): the
// planar formula is met to order l_c / R and the corrected one to (l_c / R)^2.
TEST(Meniscus, WallRiseOfALargeTankIsTheCapillaryLengthFormula) {
    const double R = 1.0;
    const auto loop = slosh::test::cylinder_loop(R, 3.0);
    for (double theta_deg : {30.0, 0.0}) {
        const double theta = theta_deg * deg;
        const double h0 = std::sqrt(2 * (1 - std::sin(theta)));
        const double I = 4.0 / 3.0 * (1 - std::pow((1 + std::sin(theta)) / 2, 1.5));
        std::vector<double> ratio, error;
        for (double bond : {400.0, 1600.0, 6400.0}) {
            const Meniscus m = solve(loop, 1.5 * pi, bond, theta);
            ASSERT_TRUE(m.converged()) << bond << ": " << m.message;
            const double lc = R / std::sqrt(bond), h = (m.contact.p.z - m.apex_height) / lc;
            // The first-order correction's coefficient I / h0 is below 1.
            EXPECT_LT(std::abs(h - h0), lc / R) << theta_deg << " Bo " << bond;
            const double first_order = std::sqrt(h0 * h0 + 2 * I * lc / R);
            EXPECT_LT(std::abs(h - first_order), (lc / R) * (lc / R))
                << theta_deg << " Bo " << bond;
            ratio.push_back(lc / R);
            error.push_back(std::abs(h - first_order));
        }
        EXPECT_NEAR(slosh::test::fitted_rate(ratio, error), 2.0, 0.2) << theta_deg;
    }
}

// The liquid's volume from the output points alone (Simpson in arc length): in the cylinder the
// wall holds pi R^2 z_wall, less pi int r^2 sin(psi) ds under the meniscus.
TEST(Meniscus, VolumeIsConservedToTheTolerance) {
    const double R = 0.7, H = 2.0;
    const auto loop = slosh::test::cylinder_loop(R, H);
    for (double bond : {0.0, 3.0, 40.0})
        for (double theta_deg : {10.0, 45.0, 135.0}) {
            const double V = 0.4 * pi * R * R * H;
            const Meniscus m = solve(loop, V, bond, theta_deg * deg, 1e-10, 2001);
            ASSERT_TRUE(m.converged()) << bond << " " << theta_deg << ": " << m.message;
            EXPECT_NEAR(m.volume, V, 1e-9 * V);
            double under = 0;
            const auto& p = m.points;
            for (std::size_t k = 0; k + 2 < p.size(); k += 2) {
                auto f = [&](std::size_t i) { return p[i].r * p[i].r * std::sin(p[i].psi); };
                under += (p[k + 2].s - p[k].s) / 6 * (f(k) + 4 * f(k + 1) + f(k + 2));
            }
            // Simpson on 2000 intervals of a smooth integrand: below 1e-12 relative.
            EXPECT_NEAR(pi * R * R * m.contact.p.z - pi * under, V, 1e-9 * V)
                << bond << " " << theta_deg;
        }
}

// 90 degrees on a vertical wall: k0 = 0 is the root, the surface is flat at the flat height.
TEST(Meniscus, NinetyDegreesOnAVerticalWallIsFlat) {
    const auto loop = slosh::test::cylinder_loop(1.0, 2.0);
    for (double bond : {0.0, 10.0, 1e4}) {
        const Meniscus m = solve(loop, 0.8 * pi, bond, pi / 2);
        ASSERT_TRUE(m.converged()) << m.message;
        EXPECT_EQ(m.apex_curvature, 0.0);
        EXPECT_NEAR(m.flat_height, 0.8, 1e-12);
        for (const auto& p : m.points) {
            EXPECT_EQ(p.psi, 0.0);
            EXPECT_EQ(p.k1, 0.0);
            EXPECT_EQ(p.k2, 0.0);
            // The apex height is the volume's root, to the tolerance 1e-3 of 1e-10 of the tank.
            EXPECT_NEAR(p.z, m.flat_height, 1e-12);
        }
    }
}

// The shape converges with the tolerance: against a run at 1e-13, the apex, the contact point
// and the curvature differ by no more than ten times the tolerance, and by less as it shrinks.
TEST(Meniscus, ShapeConvergesWithTheTolerance) {
    const auto loop = slosh::test::sphere_loop(1.0);
    const double V = 0.6 * 4 * pi / 3;
    const Meniscus ref = solve(loop, V, 5.0, 40 * deg, 1e-13);
    ASSERT_TRUE(ref.converged()) << ref.message;
    double last = HUGE_VAL;
    for (double tol : {1e-5, 1e-7, 1e-9, 1e-11}) {
        const Meniscus m = solve(loop, V, 5.0, 40 * deg, tol);
        ASSERT_TRUE(m.converged()) << m.message;
        const double d = std::max({std::abs(m.apex_height - ref.apex_height),
                                   std::abs(m.apex_curvature - ref.apex_curvature),
                                   distance(m.contact.p, ref.contact.p)});
        EXPECT_LE(d, 10 * tol) << tol;
        EXPECT_LE(d, last) << tol;
        last = d;
    }
}

// Walls of every kind: a tabulated vertical wall is the cylinder (k0 = cos(theta) / R at zero
// gravity), and an ellipsoidal tank keeps the volume with gravity.
TEST(Meniscus, TabulatedAndEllipticalWalls) {
    Contour table;
    table.add(std::make_shared<LineSegment>(Point{0, 0}, Point{1, 0}));
    table.add(std::make_shared<TabulatedCurve>(std::vector<double>{0, 0.5, 1.2, 2},
                                               std::vector<double>{1, 1, 1, 1}));
    table.add(std::make_shared<LineSegment>(Point{1, 2}, Point{0, 2}));
    const Meniscus t = solve(table.close(), 1.0, 0.0, 50 * deg);
    ASSERT_TRUE(t.converged()) << t.message;
    EXPECT_NEAR(t.apex_curvature, std::cos(50 * deg), 1e-9);

    Contour ellipse;
    ellipse.add(EllipticalArc::through({0, 0}, 1.0, 0.6, {0, -0.6}, {0, 0.6}, true));
    const auto loop = ellipse.close();
    const double V = 0.3 * 4 * pi * 0.6 / 3;
    const Meniscus e = solve(loop, V, 2.0, 20 * deg);
    ASSERT_TRUE(e.converged()) << e.message;
    EXPECT_NEAR(e.volume, V, 1e-9 * V);
    EXPECT_NEAR(e.contact.contact_angle, 20 * deg, 1e-9);
    // The contact is on the ellipse.
    EXPECT_NEAR(std::hypot(e.contact.p.r, e.contact.p.z / 0.6), 1.0, 1e-12);
}

// Where no axisymmetric meniscus across the axis exists: a status and a message, no NaN. A
// perfectly wetting liquid in a sphere at zero gravity makes a spherical bubble touching the wall
// at one point; in a cylinder with too little liquid the hemisphere's apex would lie below the
// bottom.
TEST(Meniscus, NoEquilibriumIsAStatusAndAMessage) {
    const Meniscus bubble = solve(slosh::test::sphere_loop(1.0), 2 * pi / 3, 0.0, 0.0);
    EXPECT_FALSE(bubble.converged());
    EXPECT_NE(bubble.message.find("closes on the axis"), std::string::npos) << bubble.message;
    EXPECT_TRUE(finite(bubble));
    EXPECT_TRUE(bubble.points.empty());
    EXPECT_EQ(bubble.curve, nullptr);

    const Meniscus dry = solve(slosh::test::cylinder_loop(1.0, 3.0), 0.2 * pi, 0.0, 0.0);
    EXPECT_FALSE(dry.converged());
    EXPECT_NE(dry.message.find("bottom"), std::string::npos) << dry.message;
    EXPECT_TRUE(finite(dry));
}

TEST(Meniscus, InvalidInputNamesTheField) {
    const auto loop = slosh::test::cylinder_loop(1.0, 1.0);
    auto message = [&](double volume, double bond, double angle) {
        try {
            solve(loop, volume, bond, angle);
        } catch (const ContourError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(10.0, 0, 1).find("liquid volume"), std::string::npos);
    EXPECT_NE(message(std::nan(""), 0, 1).find("liquid volume"), std::string::npos);
    EXPECT_NE(message(1.0, -1, 1).find("Bond number"), std::string::npos);
    EXPECT_NE(message(1.0, 0, 200 * deg).find("contact angle"), std::string::npos);
    EXPECT_NE(message(1.0, std::numeric_limits<double>::infinity(), 1).find("Bond number"),
              std::string::npos);
    EXPECT_THROW(bond_number(1000, 9.8, 0, 1), ContourError);
    EXPECT_DOUBLE_EQ(bond_number(1000, 9.8, 0.07, 0.1), 1000 * 9.8 * 0.01 / 0.07);
}
