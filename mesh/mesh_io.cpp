#include "mesh/text_stream.hpp"
#include "mesh/mesh_io.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "mesh/quadratic_nodes.hpp"

namespace slosh::mesh {

namespace {

constexpr int max_order = 5;

// Gmsh 2.2 element types of lines and triangles by order (Gmsh reference manual, section
// "MSH file format version 2": 1, 8, 26, 27, 28 lines; 2, 9, 21, 23, 25 complete triangles).
constexpr int gmsh_line[max_order + 1] = {0, 1, 8, 26, 27, 28};
constexpr int gmsh_triangle[max_order + 1] = {0, 2, 9, 21, 23, 25};

void check_order(const NodalMesh& m) {
    if (m.order < 1 || m.order > max_order)
        throw std::invalid_argument("mesh export: order must be 1.." + std::to_string(max_order));
}

// VTK and Gmsh both order a triangle's interior nodes recursively, as a triangle of order
// p - 3 (its vertices, then its edges' nodes). The lattice order (rows of constant l1) differs
// from that from p = 4 on. p = 4: the interior nodes (2,1,1), (1,1,2), (1,2,1) (local 12, 13,
// 14) are the inner triangle's vertices 0, 2, 1. p = 5: the six interior nodes (3,1,1),
// (2,1,2), (1,1,3), (2,2,1), (1,2,2), (1,3,1) (local 15 to 20) are the inner P2 triangle's
// vertex 0, edge (2 0), vertex 2, edge (0 1), edge (1 2), vertex 1.
std::vector<int> file_order(const std::vector<int>& t, int order) {
    std::vector<int> n = t;
    if (order == 4)
        std::swap(n[13], n[14]);
    if (order == 5) {
        constexpr std::size_t first_interior = 15;
        constexpr std::size_t interior_in_file_order[] = {15, 20, 17, 18, 19, 16};
        for (std::size_t k = 0; k < 6; ++k)
            n[first_interior + k] = t[interior_in_file_order[k]];
    }
    return n;
}

} // namespace

NodalMesh nodal_mesh(const TriMesh& mesh, int order) {
    if (order != 1 && order != 2) throw std::invalid_argument("mesh export: order must be 1 or 2");
    NodalMesh l;
    l.order = order;
    if (order == 1) {
        l.nodes = mesh.vertices;
        for (const auto& t : mesh.triangles)
            l.triangles.push_back({t[0], t[1], t[2]});
        for (const auto& e : mesh.boundary) l.lines.push_back({e.v0, e.v1});
    } else {
        const auto q = quadratic_nodes(mesh);
        l.nodes = q.nodes;
        for (const auto& t : q.triangles)
            l.triangles.push_back({t.begin(), t.end()});
        for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
            l.lines.push_back({mesh.boundary[i].v0, mesh.boundary[i].v1, q.boundary_mid[i]});
    }
    for (const auto& e : mesh.boundary) l.line_tags.push_back(e.tag);
    return l;
}

std::string gmsh_text(const NodalMesh& l, double length_unit) {
    check_order(l);
    slosh::mesh::TextStream os;
    os.precision(17);
    os << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
    os << "$PhysicalNames\n4\n1 1 \"W\"\n1 2 \"F\"\n1 3 \"A\"\n2 10 \"liquid\"\n$EndPhysicalNames\n";
    os << "$Nodes\n" << l.nodes.size() << "\n";
    for (std::size_t i = 0; i < l.nodes.size(); ++i)
        os << i + 1 << " " << l.nodes[i][0] / length_unit << " " << l.nodes[i][1] / length_unit
           << " 0\n";
    os << "$EndNodes\n$Elements\n" << l.lines.size() + l.triangles.size() << "\n";
    std::size_t id = 1;
    for (std::size_t i = 0; i < l.lines.size(); ++i) {
        const int tag = static_cast<int>(l.line_tags[i]);
        os << id++ << " " << gmsh_line[l.order] << " 2 " << tag << " " << tag;
        for (int n : l.lines[i]) os << " " << n + 1;
        os << "\n";
    }
    for (const auto& c : l.triangles) {
        os << id++ << " " << gmsh_triangle[l.order] << " 2 10 10";
        for (int n : file_order(c, l.order))
            os << " " << n + 1;
        os << "\n";
    }
    os << "$EndElements\n";
    return os.str();
}

std::string gmsh_text(const TriMesh& mesh, int order) {
    return gmsh_text(nodal_mesh(mesh, order));
}

VtuGrid meridian_grid(const NodalMesh& l, double length_unit) {
    check_order(l);
    VtuGrid g;
    for (const auto& p : l.nodes)
        g.points.push_back({p[0] / length_unit, 0.0, p[1] / length_unit});
    const std::uint8_t type = l.order == 1   ? vtk_triangle
                              : l.order == 2 ? vtk_quadratic_triangle
                                             : vtk_lagrange_triangle;
    for (const auto& c : l.triangles) {
        for (int n : file_order(c, l.order))
            g.connectivity.push_back(n);
        g.offsets.push_back(static_cast<std::int64_t>(g.connectivity.size()));
        g.types.push_back(type);
    }
    return g;
}

std::string vtu_text(const TriMesh& mesh, int order,
                     const std::map<std::string, std::vector<double>>& point_data) {
    VtuGrid g = meridian_grid(nodal_mesh(mesh, order));
    for (const auto& [name, values] : point_data)
        g.point_data.emplace_back(name, values);
    return vtu_text(g, VtkEncoding::ascii);
}

} // namespace slosh::mesh
