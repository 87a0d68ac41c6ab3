#pragma once
// Discretisation error of a value from three systematically refined discretisations: element
// orders p - 1, p, p + 1 on one mesh (the estimate every solution carries), or three meshes of one
// order (the convergence studies); a stated rule for each behaviour of the differences and a
// round-off floor (docs/theory.md, "Error estimates").
#include <string>

namespace slosh::verify {

/// How the estimate every solution carries is made (hierarchical_error on the solution's own
/// mesh), as one sentence: the only text any output (JSON "error_estimate", text headers, the
/// report, the profile figure's data) uses to state it.
const std::string& hierarchy_estimate_sentence();

/// How the convergence study's estimate is made (three_mesh_error on meshes `ratio` times finer
/// in every size than the last), as one sentence.
std::string three_mesh_estimate_sentence(double ratio);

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
    double observed_order = 0; // three meshes: the order in h; NaN where not defined
    /// Element-order hierarchy: the observed contraction (Q_p - Q_p+1) / (Q_p-1 - Q_p), the ratio
    /// by which one more order reduces the error; NaN where not defined.
    double observed_ratio = 0;
    EstimateRule rule = EstimateRule::round_off;
};

/// The estimate for `value`, solved with elements of order p, from the same mesh's solutions of
/// order p + 1 (`higher`) and p - 1 (`lower`; NaN when p = 1). The saturation assumption (one
/// more order reduces the error by a factor the p - 1, p, p + 1 differences measure) is checked,
/// and a conservative bound replaces it where the contraction is not established. `floor` as
/// for three_mesh_error.
ErrorEstimate hierarchical_error(double lower, double value, double higher, double floor);

/// The estimate for `fine` from `medium` and `coarse`, each on a discretisation `ratio` times
/// coarser than the previous, for a value whose theoretical order of convergence in the mesh
/// size is `theoretical_order`. `floor` (same unit as the value) is the smallest error the
/// arithmetic can claim; the estimate is never below it.
ErrorEstimate three_mesh_error(double fine, double medium, double coarse, double ratio,
                               double theoretical_order, double floor);

/// Round-off floor of a value: a fixed multiple of the machine epsilon, or the solver's relative
/// residual times a factor when that is larger, relative to |value|.
double round_off_floor(double value, double relative_residual = 0.0);

/// The smallest relative error any estimate can state (round_off_floor of a solve without
/// residual): a tolerance below it can never be reached.
double relative_round_off_floor();

} // namespace slosh::verify
