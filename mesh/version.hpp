#pragma once
#include <string>

namespace slosh::mesh {
/// "CGAL 5.5.1" as compiled in.
std::string cgal_version();
} // namespace slosh::mesh
