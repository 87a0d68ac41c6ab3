#pragma once
// A triangle mesh with every node of its Lagrange elements of order p = 1..5: the layout the
// mesh files (.msh, .vtu) are written from, so that they carry the element order solved.
#include <array>
#include <vector>

#include "mesh/boundary_tag.hpp"

namespace slosh::mesh {

struct NodalMesh {
    int order = 1;
    std::vector<std::array<double, 2>> nodes; // (r, z), metres
    /// (p + 1)(p + 2) / 2 nodes per triangle: the three vertices; the p - 1 nodes of edges
    /// (0 1), (1 2), (2 0), each from its first vertex to its second; then the interior nodes
    /// in the order of the lattice (i, j, k) = (p - j - k, j, k), j = 1.., k = 1..
    /// (fem/lagrange_triangle.hpp).
    std::vector<std::vector<int>> triangles;
    /// Boundary edges: the two ends, then the p - 1 interior nodes from the first end.
    std::vector<std::vector<int>> lines;
    std::vector<BoundaryTag> line_tags;
};

} // namespace slosh::mesh
