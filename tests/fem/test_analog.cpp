// The mechanical analog against closed forms (flat-bottom cylinder, 45-degree cone) and the
// sphere's moment property.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../support.hpp"
#include "fem/analog.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/cylinder_analog.hpp"

using namespace slosh;

namespace {
constexpr double rho = 1000.0, ax = 9.80665;

fem::MechanicalAnalog analog_of(const mesh::BoundaryLoop& loop, double h, int modes, const char* preset = "fine") {
    auto s = fem::preset(preset);
    s.orders = {1};
    s.modes = modes;
    fem::SloshProblem p(loop, h, s);
    p.setup();
    p.solve();
    return p.analog(rho, ax);
}
} // namespace

class CylinderAnalog : public ::testing::TestWithParam<double> {};

TEST_P(CylinderAnalog, MatchesTheClosedForms) {
    const double R = 1.0, h = GetParam() * R;
    constexpr int kept = 20;
    const auto a = analog_of(test::cylinder_loop(R, 3 * h), h, kept);
    const double M = a.liquid_mass;
    EXPECT_NEAR(M, rho * M_PI * R * R * h, 1e-9 * M);
    double sum = 0, sum_z = 0;
    for (int n = 1; n <= 5; ++n) {
        const auto& s = a.modes[n - 1];
        const double f = verify::cylinder_slosh_mass_fraction(n, R, h), d = verify::cylinder_slosh_depth(n, R, h);
        EXPECT_NEAR(s.mass / M, f, 1e-6 * f) << "n=" << n;
        EXPECT_NEAR(s.depth, d, 1e-6 * d) << "n=" << n;
        EXPECT_NEAR(s.pendulum_length, 1 / s.kappa, 1e-15);
        EXPECT_NEAR(s.spring, s.mass * s.kappa * ax, 1e-9 * s.spring);
    }
    for (int n = 1; n <= kept; ++n) {
        const double f = verify::cylinder_slosh_mass_fraction(n, R, h);
        sum += f;
        sum_z += f * (h - verify::cylinder_slosh_depth(n, R, h));
    }
    // Fixed mass and height with the same 20 modes kept.
    const double m0 = 1 - sum, z0 = (h / 2 - sum_z) / m0;
    EXPECT_NEAR(a.fixed_mass / M, m0, 1e-6 * m0);
    EXPECT_NEAR(a.fixed_height, z0, 1e-6 * z0);
    // NSTS 08209's Hs = 1.086 R tanh(0.9205 h/R): 2/e and e/2 rounded to four digits, which
    // moves the value by at most 3.3e-4 relative.
    EXPECT_NEAR(a.modes[0].depth, 1.086 * R * std::tanh(0.9205 * h / R), 5e-4 * a.modes[0].depth);
    // Pitch: impulsive inertia and I_0 against the series solution (docs/theory.md). The
    // impulsive problems have a contact-line singularity (chi = 0 on F meets d chi/dn = 1 on
    // W), so they converge more slowly than the modes: 1e-4.
    const auto c = verify::cylinder_impulsive(R, h);
    EXPECT_NEAR(a.impulsive_mass / M, c.mass_fraction, 1e-4 * c.mass_fraction);
    EXPECT_NEAR(a.impulsive_pitch_inertia / rho, c.pitch_inertia, 1e-4 * c.pitch_inertia);
    EXPECT_NEAR(a.fixed_inertia / rho, c.fixed_inertia, 1e-4 * c.fixed_inertia);
    std::printf("h/R = %g: m_imp/M %.8f (series %.8f), I_0 %.8f rho R^5 (series %.8f), sum-rule residual %.2e M\n",
                GetParam(), a.impulsive_mass / M, c.mass_fraction, a.fixed_inertia / rho, c.fixed_inertia,
                a.sum_rule_residual / M);
}

INSTANTIATE_TEST_SUITE_P(Depths, CylinderAnalog, ::testing::Values(0.5, 1.0, 2.0));

TEST(SumRule, ResidualFallsAsModesAreAddedAndIsSmallWith20) {
    const double R = 1.0, h = 1.0;
    double previous = 1e300;
    for (int kept : {1, 2, 5, 10, 20}) {
        const auto a = analog_of(test::cylinder_loop(R, 3.0), h, kept, "medium");
        const double r = std::abs(a.sum_rule_residual) / a.liquid_mass;
        std::printf("%2d modes: sum-rule residual %.3e M\n", kept, r);
        EXPECT_LT(r, previous);
        previous = r;
        if (kept == 20) EXPECT_LT(r, 1e-3);
    }
}

TEST(Cone45, FirstSloshMassIsThreeQuarters) {
    const auto a = analog_of(test::cone45_loop(1.0), 0.8, 3, "medium");
    EXPECT_NEAR(a.modes[0].mass / a.liquid_mass, 0.75, 1e-6);
}

// The wall pressure of a sphere passes through its centre: no moment about it, so every
// pendulum hinges at the centre, the fixed mass sits there and has no inertia about it.
TEST(Sphere, HingesAtTheCentreAndNoFixedInertia) {
    const double R = 1.0;
    for (double h : {-0.8, -0.4, 0.0, 0.4, 0.8}) {
        const auto a = analog_of(test::sphere_loop(R), h, 20, "fine");
        for (const auto& s : a.modes) EXPECT_NEAR(h - s.hinge_depth, 0.0, 1e-6 * R) << "h=" << h << " n=" << s.n;
        // z_0 off the centre by no more than the moment the missing modes could carry.
        const double tolerance = std::abs(a.sum_rule_residual) / a.fixed_mass * 2 * R;
        EXPECT_NEAR(a.fixed_height, 0.0, tolerance) << "h=" << h;
        EXPECT_NEAR(a.impulsive_height, 0.0, 1e-6 * R) << "h=" << h;
        EXPECT_NEAR(a.fixed_inertia / (a.liquid_mass * R * R), 0.0, 1e-6) << "h=" << h;
        std::printf("sphere h = %+.1f R: z_0 = %+.2e R, residual %.2e M, I_0 = %.2e M R^2\n", h, a.fixed_height,
                    a.sum_rule_residual / a.liquid_mass, a.fixed_inertia / (a.liquid_mass * R * R));
    }
}
