#pragma once
// Triangulation of the liquid section: CGAL constrained Delaunay refinement under the size field,
// boundary vertices and edge mid-points on the true curves.
#include <stdexcept>

#include "mesh/liquid_region.hpp"
#include "mesh/size_field.hpp"
#include "mesh/tri_mesh.hpp"

namespace slosh::mesh {

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Meshes the region; throws MeshError on failure (inverted element, empty mesh).
TriMesh triangulate(const LiquidRegion& region, const MeshOptions& options);

} // namespace slosh::mesh
