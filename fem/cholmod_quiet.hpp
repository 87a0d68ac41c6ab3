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

} // namespace slosh::fem
