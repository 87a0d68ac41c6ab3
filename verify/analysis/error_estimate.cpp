#include "verify/analysis/error_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace slosh::verify {

namespace {
// Roache, "Verification and Validation in Computational Science and Engineering" (Hermosa,
// 1998), ch. 5: Fs = 1.25 for three or more grids whose observed order is consistent, 3 for two
// grids or an order that is not established.
constexpr double consistent_safety = 1.25;
constexpr double conservative_safety = 3.0;
// The observed order is "consistent" within this fraction of the theoretical order.
constexpr double order_band = 0.25;
// Below this order the differences are not a convergence signal; the estimate uses it instead.
constexpr double smallest_order = 0.5;
// Round-off: unstructured non-nested meshes and a Lanczos solution leave a few hundred ulps of
// noise in every functional (measured: docs/verification.md, "Error estimates").
constexpr double floor_ulps = 512.0;
constexpr double residual_factor = 10.0;
// Element-order hierarchy. Below this contraction one more order is a far better solution and
// Q_p - Q_p+1 is Q_p's error up to the geometric tail; above it the saturation assumption is not
// established (a singularity the mesh does not resolve, a preasymptotic analog value).
constexpr double largest_contraction = 0.5;
// Even a "converging" hierarchy with a contraction near one says little: the tail bound uses at
// most this contraction (a factor 4 on the difference), with the conservative safety factor.
constexpr double capped_contraction = 0.75;
// Safety factor of the hierarchy's asymptotic rule. The ratio of true error to the tail estimate
// |Q_p - Q_p+1| / (1 - |rho|) was measured from 0.60 (a lip whose corner the P_p+1 solution on the
// P_p-graded mesh resolves little better) to 1.3 over the verification tanks of the coverage test
// (docs/verification.md, "Error estimates"): a factor 2 bounds the worst with a margin.
constexpr double hierarchy_safety = 2.0;

} // namespace

const std::string& hierarchy_estimate_sentence() {
    // No bare number: the element orders are named by p, so that the sentence reads the same for
    // every order and passes the outputs' unit check (tests/verify/commands/unit_check.hpp).
    static const std::string sentence =
        "Every value's discretisation error is estimated from element orders p - 1, p and p + 1 "
        "on the same mesh: the order-p value is reported, its error bounded by the "
        "observed-contraction rule (docs/theory.md, \"Error estimates\"; first-order elements: "
        "from p and p + 1 alone).";
    return sentence;
}

std::string three_mesh_estimate_sentence(double ratio) {
    // The numbers are the rule's own constants, so that the sentence follows the code.
    char b[512];
    std::snprintf(b, sizeof b,
                  "The convergence study solves three meshes, each %.3g times finer in every size "
                  "than the last, and estimates the finest one's error by Roache's grid "
                  "convergence index (safety factor %.3g where the observed order lies within "
                  "%.3g %% of the theory, safety factor %.3g otherwise; docs/theory.md, \"Error "
                  "estimates\").",
                  ratio, consistent_safety, 100 * order_band, conservative_safety);
    return b;
}

ErrorEstimate hierarchical_error(double lower, double value, double higher, double floor) {
    const double d_high = value - higher, d_low = lower - value;
    ErrorEstimate out;
    out.observed_order = std::numeric_limits<double>::quiet_NaN();
    out.observed_ratio = std::numeric_limits<double>::quiet_NaN();
    const bool has_lower = std::isfinite(lower);
    if (std::abs(d_high) <= floor && (!has_lower || std::abs(d_low) <= floor)) {
        out.error = floor;
        out.rule = EstimateRule::round_off;
        return out;
    }
    if (has_lower && std::abs(d_low) > floor) {
        const double rho = d_high / d_low;
        out.observed_ratio = rho;
        if (std::abs(rho) <= largest_contraction) {
            // Errors e_p+1 = rho e_p: e_p = d_high / (1 - rho) for rho of either sign; the
            // larger |1 - rho| is not trusted, so the tail is bounded with |rho|.
            out.rule = EstimateRule::asymptotic;
            out.error = hierarchy_safety * std::abs(d_high) / (1.0 - std::abs(rho));
        } else {
            // No contraction (or one too weak to trust): the larger difference, with the
            // conservative factor and the capped tail.
            out.rule = EstimateRule::preasymptotic;
            out.error = conservative_safety * std::max(std::abs(d_high), std::abs(d_low)) /
                        (1.0 - capped_contraction);
        }
    } else {
        // p = 1, or the lower difference at round-off: the difference alone, conservatively.
        out.rule = EstimateRule::preasymptotic;
        out.error = conservative_safety * std::abs(d_high);
    }
    out.error = std::max(out.error, floor);
    return out;
}

std::string to_string(EstimateRule rule) {
    switch (rule) {
    case EstimateRule::asymptotic:
        return "asymptotic";
    case EstimateRule::preasymptotic:
        return "preasymptotic";
    case EstimateRule::oscillatory:
        return "oscillatory";
    case EstimateRule::round_off:
        return "round-off";
    }
    return "?";
}

double relative_round_off_floor() {
    return floor_ulps * std::numeric_limits<double>::epsilon();
}

double round_off_floor(double value, double relative_residual) {
    const double rel = std::max(floor_ulps * std::numeric_limits<double>::epsilon(),
                                residual_factor * relative_residual);
    return rel * std::abs(value);
}

ErrorEstimate three_mesh_error(double fine, double medium, double coarse, double ratio,
                               double theoretical_order, double floor) {
    const double e21 = fine - medium, e32 = medium - coarse;
    ErrorEstimate out;
    out.observed_order = std::numeric_limits<double>::quiet_NaN();
    out.observed_ratio = std::numeric_limits<double>::quiet_NaN();
    if (std::abs(e21) <= floor && std::abs(e32) <= floor) {
        out.error = floor;
        out.rule = EstimateRule::round_off;
        return out;
    }
    if (e21 * e32 > 0.0) {
        const double p = std::log(e32 / e21) / std::log(ratio);
        out.observed_order = p;
        const bool consistent = std::abs(p - theoretical_order) <= order_band * theoretical_order;
        const double q = std::clamp(p, smallest_order, theoretical_order);
        const double fs = consistent ? consistent_safety : conservative_safety;
        out.rule = consistent ? EstimateRule::asymptotic : EstimateRule::preasymptotic;
        out.error = fs * std::abs(e21) / (std::pow(ratio, q) - 1.0);
    } else {
        // The sign changes: no order. Two-grid GCI (Fs = 3, theoretical order) of the larger of
        // the fine difference and the coarse one scaled down to the fine mesh at that order.
        out.rule = EstimateRule::oscillatory;
        const double rp = std::pow(ratio, theoretical_order);
        out.error = conservative_safety * std::max(std::abs(e21), std::abs(e32) / rp) / (rp - 1.0);
    }
    out.error = std::max(out.error, floor);
    return out;
}

} // namespace slosh::verify
