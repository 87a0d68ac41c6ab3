#pragma once
// CHOLMOD prints its own errors ("out of memory") on stdout, where they corrupt `--format json`;
// the tool reports a failed factorization through its status and message instead.
#include <Eigen/CholmodSupport>

namespace slosh::fem {

/// Turns CHOLMOD's printing off for this factorization object (before compute()).
template <class Factor> void silence_cholmod(Factor& f) {
    f.cholmod().print = 0;
}

/// True when the last CHOLMOD call of this object failed for lack of memory.
template <class Factor> bool cholmod_out_of_memory(Factor& f) {
    return f.cholmod().status == CHOLMOD_OUT_OF_MEMORY;
}

enum class FactorOutcome { success, out_of_memory, failed };

/// Eigen's compute(A) without its crash: when cholmod_analyze fails (out of memory) it leaves the
/// symbolic factor null and Eigen's factorize() dereferences it. CHOLMOD's status says why a step
/// failed (negative: an error; positive, e.g. not positive definite: a warning Eigen's info()
/// reports).
template <class Factor, class Matrix> FactorOutcome factorize_checked(Factor& f, const Matrix& A) {
    auto outcome = [&] {
        return f.cholmod().status == CHOLMOD_OUT_OF_MEMORY ? FactorOutcome::out_of_memory
                                                           : FactorOutcome::failed;
    };
    f.analyzePattern(A);
    if (f.cholmod().status < CHOLMOD_OK)
        return outcome();
    f.factorize(A);
    if (f.cholmod().status < CHOLMOD_OK)
        return outcome();
    return f.info() == Eigen::Success ? FactorOutcome::success : FactorOutcome::failed;
}

} // namespace slosh::fem
