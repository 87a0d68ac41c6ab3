#pragma once
// Discretisation error of a value from three systematically refined discretisations: the
// observed order of convergence, Roache's grid convergence index when that order is consistent,
// a conservative bound when it is not, and a round-off floor (docs/theory.md, "Error estimates").
#include <string>

namespace slosh::verify {

/// Which rule produced an estimate (docs/theory.md states each one).
enum class EstimateRule {
    asymptotic,    // monotone, observed order near the theoretical one: GCI, Fs = 1.25
    preasymptotic, // monotone, observed order away from the theory: GCI, Fs = 3, smaller order
    oscillatory,   // differences change sign: a multiple of the larger difference
    round_off,     // the differences are at the round-off floor
};

std::string to_string(EstimateRule rule);

struct ErrorEstimate {
    double error = 0;
    double observed_order = 0; // NaN where the differences do not define one
    EstimateRule rule = EstimateRule::round_off;
};

/// The estimate for `fine` from `medium` and `coarse`, each on a discretisation `ratio` times
/// coarser than the previous, for a value whose theoretical order of convergence in the mesh
/// size is `theoretical_order`. `floor` (same unit as the value) is the smallest error the
/// arithmetic can claim; the estimate is never below it.
ErrorEstimate three_mesh_error(double fine, double medium, double coarse, double ratio,
                               double theoretical_order, double floor);

/// Round-off floor of a value: a fixed multiple of the machine epsilon, or the solver's relative
/// residual times a factor when that is larger, relative to |value|.
double round_off_floor(double value, double relative_residual = 0.0);

} // namespace slosh::verify
