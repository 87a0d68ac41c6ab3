#pragma once
// Node numbering of the quadratic (6-node) triangles over a TriMesh: the vertices first, then one
// node per edge, at the chord mid-point inside and on the true curve on the boundary.
#include <array>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace slosh::mesh {

struct QuadraticNodes {
    std::vector<std::array<double, 2>> nodes;
    /// Per triangle: v0, v1, v2, then the nodes of edges (v0 v1), (v1 v2), (v2 v0).
    std::vector<std::array<int, 6>> triangles;
    /// Per boundary edge of the TriMesh: its mid node.
    std::vector<int> boundary_mid;
};

QuadraticNodes quadratic_nodes(const TriMesh& mesh);

} // namespace slosh::mesh
