#include "mesh/mesh_io.hpp"

#include <sstream>
#include <stdexcept>

#include "mesh/quadratic_nodes.hpp"

namespace slosh::mesh {

namespace {
struct Layout {
    std::vector<std::array<double, 2>> nodes;
    std::vector<std::vector<int>> cells;         // triangles
    std::vector<std::vector<int>> lines;         // boundary edges
    std::vector<BoundaryTag> line_tags;
};

Layout layout(const TriMesh& mesh, int order) {
    if (order != 1 && order != 2) throw std::invalid_argument("mesh export: order must be 1 or 2");
    Layout l;
    if (order == 1) {
        l.nodes = mesh.vertices;
        for (const auto& t : mesh.triangles) l.cells.push_back({t[0], t[1], t[2]});
        for (const auto& e : mesh.boundary) l.lines.push_back({e.v0, e.v1});
    } else {
        const auto q = quadratic_nodes(mesh);
        l.nodes = q.nodes;
        for (const auto& t : q.triangles) l.cells.push_back({t.begin(), t.end()});
        for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
            l.lines.push_back({mesh.boundary[i].v0, mesh.boundary[i].v1, q.boundary_mid[i]});
    }
    for (const auto& e : mesh.boundary) l.line_tags.push_back(e.tag);
    return l;
}
} // namespace

std::string gmsh_text(const TriMesh& mesh, int order) {
    const Layout l = layout(mesh, order);
    std::ostringstream os;
    os.precision(17);
    os << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    os << "$PhysicalNames\n4\n1 1 \"W\"\n1 2 \"F\"\n1 3 \"A\"\n2 10 \"liquid\"\n$EndPhysicalNames\n";
    os << "$Nodes\n" << l.nodes.size() << "\n";
    for (std::size_t i = 0; i < l.nodes.size(); ++i)
        os << i + 1 << " " << l.nodes[i][0] << " " << l.nodes[i][1] << " 0\n";
    os << "$EndNodes\n$Elements\n" << l.lines.size() + l.cells.size() << "\n";
    std::size_t id = 1;
    const int line_type = order == 1 ? 1 : 8, tri_type = order == 1 ? 2 : 9;
    for (std::size_t i = 0; i < l.lines.size(); ++i) {
        const int tag = static_cast<int>(l.line_tags[i]);
        os << id++ << " " << line_type << " 2 " << tag << " " << tag;
        for (int n : l.lines[i]) os << " " << n + 1;
        os << "\n";
    }
    for (const auto& c : l.cells) {
        os << id++ << " " << tri_type << " 2 10 10";
        for (int n : c) os << " " << n + 1;
        os << "\n";
    }
    os << "$EndElements\n";
    return os.str();
}

std::string vtu_text(const TriMesh& mesh, int order,
                     const std::map<std::string, std::vector<double>>& point_data) {
    const Layout l = layout(mesh, order);
    for (const auto& [name, values] : point_data)
        if (values.size() != l.nodes.size())
            throw std::invalid_argument("vtu export: array '" + name + "' has the wrong length");
    std::ostringstream os;
    os.precision(17);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n";
    os << "<Piece NumberOfPoints=\"" << l.nodes.size() << "\" NumberOfCells=\"" << l.cells.size()
       << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    // The meridian plane (r, z) is drawn as the x-z plane.
    for (const auto& p : l.nodes) os << p[0] << " 0 " << p[1] << "\n";
    os << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
          "format=\"ascii\">\n";
    for (const auto& c : l.cells) {
        for (int n : c) os << n << " ";
        os << "\n";
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    std::size_t off = 0;
    for (const auto& c : l.cells) os << (off += c.size()) << "\n";
    os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < l.cells.size(); ++i) os << (order == 1 ? 5 : 22) << "\n";
    os << "</DataArray>\n</Cells>\n";
    if (!point_data.empty()) {
        os << "<PointData>\n";
        for (const auto& [name, values] : point_data) {
            os << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
            for (double v : values) os << v << "\n";
            os << "</DataArray>\n";
        }
        os << "</PointData>\n";
    }
    os << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return os.str();
}

} // namespace slosh::mesh
