#pragma once
// Running out of memory is a resource failure (exit status 6), not a numerical one: the same
// problem succeeds on a machine with more memory or with a coarser mesh.
#include <new>
#include <string>

namespace slosh::fem {

/// Memory ran out where slosh can say where (a CHOLMOD factorization or solve). A std::bad_alloc,
/// so that every handler of allocation failure treats both alike; what() names the step.
class OutOfMemoryError : public std::bad_alloc {
  public:
    explicit OutOfMemoryError(std::string what) : m_what(std::move(what)) {}
    const char* what() const noexcept override { return m_what.c_str(); }

  private:
    std::string m_what;
};

} // namespace slosh::fem
