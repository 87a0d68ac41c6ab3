#pragma once
// Mesh export: Gmsh 2.2 ASCII (.msh) and VTK XML unstructured grid (.vtu) of the meridian
// section, with the nodes of the element order solved.
#include <map>
#include <string>
#include <vector>

#include "mesh/nodal_mesh.hpp"
#include "mesh/tri_mesh.hpp"
#include "mesh/vtu_writer.hpp"

namespace slosh::mesh {

/// The mesh with linear (order 1) or quadratic (order 2, edge midpoints on the true curves) nodes.
NodalMesh nodal_mesh(const TriMesh& mesh, int order);

/// Gmsh 2.2 text with physical groups 1 = W, 2 = F, 3 = A (lines) and 10 = liquid (triangles);
/// coordinates divided by `length_unit` (metres per output unit).
std::string gmsh_text(const NodalMesh& mesh, double length_unit = 1.0);
std::string gmsh_text(const TriMesh& mesh, int order);

/// The meridian plane (r, z) as the x-z plane of a VTK grid: linear, quadratic or VTK
/// Lagrange triangles of the mesh's order; coordinates divided by `length_unit`.
VtuGrid meridian_grid(const NodalMesh& mesh, double length_unit = 1.0);

/// ASCII VTU text; point data arrays must have one value per node of the chosen order.
std::string vtu_text(const TriMesh& mesh, int order,
                     const std::map<std::string, std::vector<double>>& point_data = {});

} // namespace slosh::mesh
