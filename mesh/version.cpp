#include "mesh/version.hpp"

#include <CGAL/version.h>

namespace slosh::mesh {
std::string cgal_version() { return std::string("CGAL ") + CGAL_VERSION_STR; }
} // namespace slosh::mesh
