// Capillary-gravity modes of a tank case (verify/analysis/capillary_analysis): where the flat
// surface meets the wall, and which contact angles a flat meniscus takes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../support.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/legacy/capillary_cylinder.hpp"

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

// A contact angle the flat meniscus cannot have is refused with the wall's angle; the one it has
// gives the flat cylinder's exact modes.
TEST(CapillaryAnalysis, TakesOnlyTheFlatMeniscusAngle) {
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
    try {
        verify::capillary_analysis(tank, p, 1e-3);
        FAIL();
    } catch (const verify::InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("probe.toml: liquid.contact_angle 60 deg"), std::string::npos) << w;
        EXPECT_NE(w.find("meets the wall at 90 deg"), std::string::npos) << w;
    }
    tank.contact_angle = 90 * deg;
    const auto c = verify::capillary_analysis(tank, p, 1e-3);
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
