#include "mesh/revolve.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesh/curve.hpp"

namespace slosh::mesh {

std::string revolved_vtu(const TriMesh& mesh, int segments, const std::vector<RevolvedField>& fields) {
    if (segments < 3) throw std::invalid_argument("revolved mesh: at least 3 segments");
    const std::size_t nv = mesh.vertices.size();
    for (const auto& f : fields)
        if (f.values.size() != nv) throw std::invalid_argument("revolved mesh: field '" + f.name + "' has the wrong length");
    const std::size_t np = nv * static_cast<std::size_t>(segments);
    std::ostringstream os;
    os.precision(12);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
       << np << "\" NumberOfCells=\"" << mesh.triangles.size() * segments << "\">\n<Points>\n"
       << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    // Point (vertex v, segment k) has index k * nv + v.
    for (int k = 0; k < segments; ++k) {
        const double th = two_pi * k / segments;
        for (const auto& v : mesh.vertices) os << v[0] * std::cos(th) << " " << v[0] * std::sin(th) << " " << v[1] << "\n";
    }
    os << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (int k = 0; k < segments; ++k) {
        const std::size_t a = static_cast<std::size_t>(k) * nv, b = static_cast<std::size_t>((k + 1) % segments) * nv;
        for (const auto& t : mesh.triangles)
            os << a + t[0] << " " << a + t[1] << " " << a + t[2] << " " << b + t[0] << " " << b + t[1] << " " << b + t[2] << "\n";
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t c = 1; c <= mesh.triangles.size() * segments; ++c) os << 6 * c << "\n";
    os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < mesh.triangles.size() * segments; ++c) os << "13\n"; // VTK_WEDGE
    os << "</DataArray>\n</Cells>\n<PointData>\n";
    for (const auto& f : fields) {
        os << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" format=\"ascii\">\n";
        for (int k = 0; k < segments; ++k) {
            const double c = std::cos(f.m * two_pi * k / segments);
            for (double v : f.values) os << v * c << "\n";
        }
        os << "</DataArray>\n";
    }
    os << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return os.str();
}

} // namespace slosh::mesh
