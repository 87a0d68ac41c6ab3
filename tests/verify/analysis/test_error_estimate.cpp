// The three-mesh estimator on sequences whose error is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "verify/analysis/error_estimate.hpp"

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

// The element-order hierarchy: Q_k = Q + e rho^k for orders p - 1, p, p + 1 (a geometric
// p-convergence with contraction rho), whose error at p is known exactly.
namespace {
struct Hierarchy {
    double lower, value, higher, truth;
};
Hierarchy geometric(double truth, double error_at_p, double rho) {
    return {truth + error_at_p / rho, truth + error_at_p, truth + error_at_p * rho, truth};
}
} // namespace

TEST(HierarchicalError, GeometricContractionIsMeasuredAndTheErrorBoundedWithItsFactor) {
    for (double rho : {0.01, 0.2, -0.3, 0.5}) {
        const auto s = geometric(1.5, 2e-7, rho);
        const auto e = hierarchical_error(s.lower, s.value, s.higher, 0.0);
        EXPECT_EQ(e.rule, EstimateRule::asymptotic) << rho;
        // the differences of values near 1.5 carry round-off of about 1e-16 / 2e-7 relative
        EXPECT_NEAR(e.observed_ratio, rho, 1e-8) << rho;
        const double err = std::abs(s.value - s.truth);
        EXPECT_GE(e.error, err) << rho;
        // The tail d / (1 - |rho|) is exact for rho > 0 and larger for rho < 0; the factor 2
        // is all that is added, so the estimate is never more than 2 (1 + |rho|) / (1 - |rho|)
        // times the error.
        EXPECT_LE(e.error / err, 2.0 * (1 + std::abs(rho)) / (1 - std::abs(rho)) + 1e-6) << rho;
        EXPECT_TRUE(std::isnan(e.observed_order));
    }
}

TEST(HierarchicalError, WeakContractionGivesTheConservativeBound) {
    // One more order gains little (an unresolved singularity): rho = 0.9. The estimate must
    // still bound the error, which the tail of a contraction of 0.9 makes 10 times the
    // difference.
    const auto s = geometric(2.0, 1e-6, 0.9);
    const auto e = hierarchical_error(s.lower, s.value, s.higher, 0.0);
    EXPECT_EQ(e.rule, EstimateRule::preasymptotic);
    EXPECT_GE(e.error, 0.9 * std::abs(s.value - s.truth)); // 12 d / 0.9-ish: within 10 %
    // Growing differences (no convergence at all): the larger one, conservatively.
    const auto g = hierarchical_error(1.0 + 1e-8, 1.0, 1.0 - 1e-6, 0.0);
    EXPECT_EQ(g.rule, EstimateRule::preasymptotic);
    EXPECT_GE(g.error, 1e-6);
}

TEST(HierarchicalError, FirstOrderUsesTheHigherDifferenceAloneConservatively) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto e = hierarchical_error(nan, 1.0 + 1e-4, 1.0 + 1e-5, 0.0);
    EXPECT_EQ(e.rule, EstimateRule::preasymptotic);
    EXPECT_NEAR(e.error, 3.0 * 9e-5, 1e-15);
    EXPECT_TRUE(std::isnan(e.observed_ratio));
}

TEST(HierarchicalError, NoEstimateBelowTheRoundOffFloor) {
    const double v = 0.7, floor = round_off_floor(v);
    const auto e = hierarchical_error(v * (1 + 2e-16), v, v * (1 - 1e-16), floor);
    EXPECT_EQ(e.rule, EstimateRule::round_off);
    EXPECT_EQ(e.error, floor);
    // A real difference above the floor is never replaced by it.
    const auto s = geometric(v, 1e-9, 0.1);
    EXPECT_GT(hierarchical_error(s.lower, s.value, s.higher, floor).error, floor);
}
