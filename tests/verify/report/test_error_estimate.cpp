// The three-mesh estimator on sequences whose error is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "verify/report/error_estimate.hpp"

using namespace slosh::verify;

namespace {
constexpr double ratio = 1.5;
// Q(h) = Q + C h^q on three meshes h, r h, r^2 h.
struct Sequence {
    double fine, medium, coarse, truth;
};
Sequence power_law(double truth, double c, double h, double q) {
    return {truth + c * std::pow(h, q), truth + c * std::pow(ratio * h, q),
            truth + c * std::pow(ratio * ratio * h, q), truth};
}
} // namespace

TEST(ErrorEstimate, AsymptoticSequenceRecoversItsOrderAndBoundsTheError) {
    const auto s = power_law(2.0, 0.3, 0.2, 6.0);
    const auto e = three_mesh_error(s.fine, s.medium, s.coarse, ratio, 6.0, 0.0);
    EXPECT_EQ(e.rule, EstimateRule::asymptotic);
    // exact power law: its order, to the round-off of differences of about 2e-5 in values of 2
    EXPECT_NEAR(e.observed_order, 6.0, 1e-8);
    const double err = std::abs(s.fine - s.truth);
    EXPECT_GE(e.error, err);
    EXPECT_NEAR(e.error / err, 1.25, 1e-6); // the safety factor, nothing more
}

TEST(ErrorEstimate, LowerObservedOrderIsUsedWithTheTwoGridFactor) {
    // A corner-limited rate 2 where the theory for smooth problems says 6.
    const auto s = power_law(1.0, -0.5, 0.05, 2.0);
    const auto e = three_mesh_error(s.fine, s.medium, s.coarse, ratio, 6.0, 0.0);
    EXPECT_EQ(e.rule, EstimateRule::preasymptotic);
    EXPECT_NEAR(e.observed_order, 2.0, 1e-8);
    EXPECT_NEAR(e.error / std::abs(s.fine - s.truth), 3.0, 1e-6);
}

TEST(ErrorEstimate, HigherObservedOrderIsCappedAtTheTheory) {
    const auto s = power_law(1.0, 1.0, 0.05, 8.0);
    const auto e = three_mesh_error(s.fine, s.medium, s.coarse, ratio, 4.0, 0.0);
    // Order 4 assumed: a larger estimate than the exact order 8 would give.
    EXPECT_GT(e.error, std::abs(s.fine - s.truth));
}

TEST(ErrorEstimate, OscillatingDifferencesGiveABoundFromTheLargerOne) {
    const auto e = three_mesh_error(1.0 + 1e-6, 1.0 - 2e-6, 1.0 + 5e-6, ratio, 4.0, 0.0);
    EXPECT_EQ(e.rule, EstimateRule::oscillatory);
    EXPECT_TRUE(std::isnan(e.observed_order));
    EXPECT_GE(e.error, 1e-6); // at least the fine value's distance to the truth 1
}

TEST(ErrorEstimate, NoEstimateBelowTheRoundOffFloor) {
    const double v = 3.0;
    const double floor = round_off_floor(v);
    EXPECT_GE(floor, 100 * std::numeric_limits<double>::epsilon() * v);
    EXPECT_LE(floor, 1e-12 * v);
    const auto e = three_mesh_error(v, v * (1 + 1e-16), v * (1 - 1e-16), ratio, 6.0, floor);
    EXPECT_EQ(e.rule, EstimateRule::round_off);
    EXPECT_EQ(e.error, floor);
    // A solver residual above the epsilon floor raises it.
    EXPECT_GT(round_off_floor(v, 1e-11), floor);
}
