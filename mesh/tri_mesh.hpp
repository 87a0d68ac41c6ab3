#pragma once
// The mesh handed to fem/: plain arrays and boundary tags, no CGAL types.
#include <array>
#include <vector>

#include "mesh/boundary_tag.hpp"
#include "mesh/curve.hpp"

namespace slosh::mesh {

struct BoundaryEdge {
    int v0, v1;          // vertex indices, counter-clockwise along the boundary (interior left)
    BoundaryTag tag;
    std::array<double, 2> mid; // the point of the true curve half-way (in parameter) along the edge
    /// The true boundary curve between the edge's ends: curve(t0) at v0, curve(t1) at v1, so
    /// that higher-order nodes can be placed on it.
    CurvePtr curve;
    double t0 = 0, t1 = 1;
};

struct TriMesh {
    std::vector<std::array<double, 2>> vertices; // (r, z)
    std::vector<std::array<int, 3>> triangles;   // counter-clockwise
    std::vector<BoundaryEdge> boundary;
    double fill_height = 0;
    double surface_radius = 0;
};

} // namespace slosh::mesh
