#pragma once
// Mesh export: Gmsh 2.2 ASCII (.msh) and VTK XML unstructured grid (.vtu).
#include <map>
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace slosh::mesh {

/// Writes linear (order 1) or quadratic (order 2) elements with physical groups
/// 1 = W, 2 = F, 3 = A (lines) and 10 = liquid (triangles).
std::string gmsh_text(const TriMesh& mesh, int order);

/// VTU text; point data arrays must have one value per node of the chosen order.
std::string vtu_text(const TriMesh& mesh, int order,
                     const std::map<std::string, std::vector<double>>& point_data = {});

} // namespace slosh::mesh
