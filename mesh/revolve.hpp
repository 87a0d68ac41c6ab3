#pragma once
// A meridian mesh revolved about the axis into 3-D wedges, for ParaView: point data are
// reconstructed as f(r, z) cos(m theta).
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"
#include "mesh/vtu_writer.hpp"

namespace slosh::mesh {

struct RevolvedField {
    std::string name;
    int m;                        // azimuthal order: values scale with cos(m theta)
    std::vector<double> values;   // per meridian vertex
};

/// The revolved mesh (VTK_WEDGE cells, `segments` around the axis), coordinates divided by
/// `length_unit` (metres per output unit).
VtuGrid revolved_grid(const TriMesh& mesh, int segments, const std::vector<RevolvedField>& fields,
                      double length_unit = 1.0);

} // namespace slosh::mesh
