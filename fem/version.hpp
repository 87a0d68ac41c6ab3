#pragma once
#include <string>

namespace slosh::fem {
/// The numerical libraries as compiled in: Eigen, CHOLMOD, Spectra, and the compiler.
std::string library_versions();
} // namespace slosh::fem
