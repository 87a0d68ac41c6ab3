// The comparison rows: every FEM quantity carries the error of its own mode.
#include <gtest/gtest.h>

#include <cmath>

#include "verify/analysis/comparison.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;

// The report solves m = 0, 1, 2: the sweep's first mode is then an m = 0 mode, and the lambda
// error of the table columns must still be the first lateral (m = 1) mode's. The same fills
// solved for m = 1 alone mesh identically, so both rows must carry the same estimate, and on the
// cylinder it must cover the true error of lambda.
TEST(Comparison, LambdaErrorIsTheFirstLateralModesError) {
    const auto tank =
        verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/cylinder-flat.toml");
    verify::SweepSettings s;
    s.problem = fem::preset("coarse");
    s.problem.modes = 2;
    s.jobs = 2;
    const std::vector<double> fills = {0.5, 1.0};
    s.problem.orders = {0, 1, 2};
    const auto all = verify::run_sweep(tank, fills, s);
    s.problem.orders = {1};
    const auto lateral = verify::run_sweep(tank, fills, s);
    const auto rows_all = verify::compare_fills(tank, all),
               rows_lateral = verify::compare_fills(tank, lateral);
    ASSERT_EQ(all.front().modes.front().m, 0)
        << "the test needs a sweep whose first mode is not m = 1";
    const double R = 1.0;
    for (std::size_t i = 0; i < fills.size(); ++i) {
        const auto& r = rows_all[i];
        const double lambda_true = std::sqrt(verify::cylinder_kappa(1, 1, R, fills[i]) * R);
        EXPECT_DOUBLE_EQ(r.fem_error.lambda, rows_lateral[i].fem_error.lambda)
            << "h = " << fills[i];
        EXPECT_NE(r.fem_error.lambda, verify::lambda_of(all[i], 0, 1).error)
            << "the m = 0 mode's error";
        EXPECT_GT(r.fem_error.lambda, 0.0);
        EXPECT_LE(std::abs(r.fem.lambda - lambda_true), r.fem_error.lambda) << "h = " << fills[i];
    }
}
