// Threads inside one solve change nothing; the highest azimuthal order a preset accepts is still
// accurate, and the next one is refused:
// `--orders 1000` returned kappa with a relative error of 1.85 and a residual of 2e-16.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../support.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;

// Exact: kappa_m1 R = e_m1 tanh(e_m1 h / R) of the flat-bottom cylinder, h = R. The limit is set
// for a relative error of 1e-3 with element orders 2 to 4 (resolved_layer_fraction).
TEST(SloshProblem, HighestResolvedOrderIsAccurateAndTheNextIsRefused) {
    const double R = 1.0, h = 1.0;
    for (const char* name : {"coarse", "medium", "fine"}) {
        auto s = fem::preset(name);
        const int m_max = fem::max_resolved_order(s);
        EXPECT_GE(m_max, 10) << name; // every preset serves the orders the report uses, and more
        s.orders = {m_max};
        s.modes = 1;
        fem::SloshProblem p(test::cylinder_loop(R, 4.0), h, s);
        p.solve();
        const double exact = verify::cylinder_kappa(m_max, 1, R, h);
        EXPECT_LT(std::abs(p.modes().front().kappa / exact - 1.0), 1e-3)
            << name << " m = " << m_max;
        s.orders = {m_max + 1};
        EXPECT_THROW(fem::SloshProblem(test::cylinder_loop(R, 4.0), h, s), std::invalid_argument)
            << name;
    }
}

TEST(SloshProblem, TwoThreadsGiveBitIdenticalModes) {
    fem::ProblemSettings s = fem::preset("coarse");
    s.orders = {0, 1, 2};
    s.modes = 4;
    fem::SloshProblem one(test::sphere_loop(1.0), 0.2, s);
    one.solve();
    s.threads = 2;
    fem::SloshProblem two(test::sphere_loop(1.0), 0.2, s);
    two.solve();
    ASSERT_EQ(one.modes().size(), two.modes().size());
    for (std::size_t k = 0; k < one.modes().size(); ++k) {
        EXPECT_EQ(one.modes()[k].m, two.modes()[k].m);
        EXPECT_EQ(one.modes()[k].kappa, two.modes()[k].kappa);
        EXPECT_EQ(one.modes()[k].psi, two.modes()[k].psi);
    }
}

// The analog through the m = 1 eigen-solution's surface-last factor (its interior block solves
// the impulsive problems) against the AMD factor and an impulsive factorization of its own: the
// same quantities to rounding. Relative 1e-10: two factorizations in different orders, each
// solution's rounding amplified by the condition number of K (about 1e4 on this mesh); the
// sum-rule residual and the fixed inertia, differences, against what they are differences of.
TEST(SloshProblem, TheAnalogIsTheSameThroughEitherFactor) {
    constexpr double two_factors = 1e-10;
    fem::ProblemSettings s = fem::preset("medium");
    s.modes = 4;
    const double rho = 1000.0, g = 9.81;
    fem::SloshProblem shared(test::sphere_loop(1.0), 0.3, s);
    shared.solve();
    const fem::MechanicalAnalog a = shared.analog(rho, g);
    s.surface_last_factors = false;
    fem::SloshProblem own(test::sphere_loop(1.0), 0.3, s);
    own.solve();
    const fem::MechanicalAnalog b = own.analog(rho, g);
    auto same = [&](double x, double y, const char* what) {
        EXPECT_LT(std::abs(x - y), two_factors * std::abs(y)) << what << ": " << x << " " << y;
    };
    same(a.impulsive_mass, b.impulsive_mass, "impulsive mass");
    same(a.impulsive_height, b.impulsive_height, "impulsive height");
    same(a.impulsive_pitch_inertia, b.impulsive_pitch_inertia, "impulsive pitch inertia");
    // The sphere's fixed inertia vanishes (the wall pushes through the centre): a difference of
    // inertias, compared against them.
    EXPECT_LT(std::abs(a.fixed_inertia - b.fixed_inertia), two_factors * b.impulsive_pitch_inertia);
    EXPECT_LT(std::abs(a.sum_rule_residual - b.sum_rule_residual), two_factors * a.liquid_mass);
    ASSERT_EQ(a.modes.size(), b.modes.size());
    for (std::size_t k = 0; k < a.modes.size(); ++k) {
        same(a.modes[k].mass, b.modes[k].mass, "slosh mass");
        same(a.modes[k].depth, b.modes[k].depth, "slosh depth");
    }
}
