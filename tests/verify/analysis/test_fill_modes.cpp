// The modes of one solved fill (verify/analysis/fill_modes): the values every mode output prints,
// against the flat cylinder's closed form, and the damping only where asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "verify/analysis/fill_modes.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;

namespace {

// The fine preset reaches 1e-8 relative in kappa on the flat cylinder for m = 0..3, n = 1..5
// (issue 2's acceptance, tests/fem/test_exact_solutions.cpp); the baffles are no part of the
// mesh (their drag is a damping model), so the baffled cylinder has the same modes.
constexpr double fine_accuracy = 1e-8;

} // namespace

TEST(FillModes, ValuesOfTheBaffledCylinderAgainstItsClosedForm) {
    const auto tank =
        verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/cylinder-baffled.toml");
    fem::ProblemSettings s = fem::preset("fine");
    s.orders = {1};
    s.modes = 2;
    const double h = 3.0, g = 9.80665;
    fem::SloshProblem problem(tank.contour.close(), h, s);
    problem.setup();
    problem.solve();
    const auto plain = verify::fill_modes(tank, problem, h, g, false, 0.0);
    const auto damped = verify::fill_modes(tank, problem, h, g, true, 0.05);
    const auto zeta = verify::mode_damping(tank, problem, h, 0.05);
    ASSERT_EQ(plain.size(), 2u);
    ASSERT_EQ(damped.size(), 2u);
    for (std::size_t k = 0; k < plain.size(); ++k) {
        const auto& v = plain[k];
        EXPECT_EQ(v.m, 1);
        EXPECT_EQ(v.n, static_cast<int>(k) + 1);
        const double exact = verify::cylinder_kappa(1, v.n, 1.0, h);
        EXPECT_NEAR(v.kappa, exact, fine_accuracy * exact);
        EXPECT_DOUBLE_EQ(v.lambda * v.lambda, v.kappa * problem.region().surface_radius());
        EXPECT_DOUBLE_EQ(v.omega * v.omega, v.kappa * g);
        EXPECT_DOUBLE_EQ(v.frequency, v.omega / (2 * std::numbers::pi));
        EXPECT_EQ(v.damping.total(), 0.0); // not asked for
        EXPECT_EQ(damped[k].kappa, v.kappa);
        EXPECT_EQ(damped[k].damping.wall, zeta[k].wall);
        EXPECT_EQ(damped[k].damping.baffles, zeta[k].baffles);
        EXPECT_GT(damped[k].damping.baffles, 0.0); // both baffles below 3 m
    }
}
