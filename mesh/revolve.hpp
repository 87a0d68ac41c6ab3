#pragma once
// A meridian mesh revolved about the axis into 3-D wedges, for ParaView: point data are
// reconstructed as f(r, z) cos(m theta).
#include <map>
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace slosh::mesh {

struct RevolvedField {
    std::string name;
    int m;                        // azimuthal order: values scale with cos(m theta)
    std::vector<double> values;   // per meridian vertex
};

/// VTU text of the revolved mesh (VTK_WEDGE cells, `segments` around the axis).
std::string revolved_vtu(const TriMesh& mesh, int segments, const std::vector<RevolvedField>& fields);

} // namespace slosh::mesh
