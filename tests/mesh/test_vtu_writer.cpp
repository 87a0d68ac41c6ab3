#include <gtest/gtest.h>

#include <zlib.h>

#include <array>
#include <cstring>
#include <sstream>
#include <vector>

#include "../support.hpp"
#include "mesh/liquid_region.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/mesher.hpp"
#include "mesh/vtu_writer.hpp"

using namespace slosh::mesh;

namespace {
VtuGrid cylinder_grid() {
    const auto g = clip(slosh::test::cylinder_loop(1.0, 2.0), 1.0);
    MeshOptions o;
    o.surface_size = 0.05;
    VtuGrid grid = meridian_grid(nodal_mesh(triangulate(g, o), 2));
    std::vector<double> f;
    for (const auto& p : grid.points)
        f.push_back(0.3 + p[0] * p[0] - 0.7 * p[2]);
    grid.point_data.emplace_back("f", f);
    grid.field_data.push_back({"kappa_m1_n1_per_m", {1.8411837813406593}});
    return grid;
}
} // namespace

// The acceptance asks for binary files at least 3 times smaller than the ASCII ones.
TEST(VtuWriter, BinaryIsAtLeastThreeTimesSmaller) {
    const VtuGrid grid = cylinder_grid();
    const std::string ascii = vtu_text(grid, VtkEncoding::ascii),
                      binary = vtu_text(grid, VtkEncoding::binary);
    EXPECT_GE(static_cast<double>(ascii.size()) / static_cast<double>(binary.size()), 3.0)
        << ascii.size() << " / " << binary.size() << " bytes";
}

// The appended block of the points, inflated as VTK's zlib reader does, holds every coordinate
// as a Float32; the field data stays ASCII with all 17 digits.
TEST(VtuWriter, AppendedBlocksHoldTheValues) {
    const VtuGrid grid = cylinder_grid();
    const std::string b = vtu_text(grid, VtkEncoding::binary);
    EXPECT_NE(b.find("header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\""),
              std::string::npos);
    EXPECT_NE(b.find("1.8411837813406593"), std::string::npos);
    const std::string tag = "<AppendedData encoding=\"raw\">\n_";
    const std::size_t start = b.find(tag);
    ASSERT_NE(start, std::string::npos);
    const char* data = b.data() + start + tag.size();
    // The points are the first array: offset 0.
    EXPECT_NE(b.find("Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\""),
              std::string::npos);
    std::uint64_t head[3];
    std::memcpy(head, data, sizeof head);
    const std::size_t bytes = grid.points.size() * 3 * sizeof(float);
    ASSERT_EQ(head[0], (bytes + head[1] - 1) / head[1]);
    ASSERT_EQ(head[2], bytes % head[1]);
    std::vector<std::uint64_t> sizes(head[0]);
    std::memcpy(sizes.data(), data + sizeof head, sizes.size() * sizeof(std::uint64_t));
    std::string raw;
    const char* block = data + sizeof head + sizes.size() * sizeof(std::uint64_t);
    for (std::uint64_t s : sizes) {
        std::string out(head[1], '\0');
        uLongf n = static_cast<uLongf>(out.size());
        ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                             reinterpret_cast<const Bytef*>(block), s),
                  Z_OK);
        raw.append(out.data(), n);
        block += s;
    }
    ASSERT_EQ(raw.size(), bytes);
    for (std::size_t i = 0; i < grid.points.size(); ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            float v = 0;
            std::memcpy(&v, raw.data() + (3 * i + c) * sizeof v, sizeof v);
            EXPECT_EQ(v, static_cast<float>(grid.points[i][c]));
        }
}

TEST(VtuWriter, MismatchedArraysAreRejected) {
    VtuGrid grid = cylinder_grid();
    grid.point_data.emplace_back("short", std::vector<double>{1.0});
    EXPECT_THROW(vtu_text(grid, VtkEncoding::binary), std::invalid_argument);
    EXPECT_THROW(vtk_encoding("base85"), std::invalid_argument);
}

// Higher-order Gmsh files: 10-node triangles (type 21) and 4-node lines (type 26) at p = 3.
TEST(MeshIo, GmshWritesTheOrderGiven) {
    NodalMesh n;
    n.order = 3;
    for (int i = 0; i < 10; ++i)
        n.nodes.push_back({0.5 * i, 0.0});
    n.triangles.push_back({0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    n.lines.push_back({0, 1, 3, 4});
    n.line_tags.push_back(BoundaryTag::wall);
    const std::string msh = gmsh_text(n, 0.5);
    EXPECT_NE(msh.find("\n1 26 2 1 1 1 2 4 5\n"), std::string::npos) << msh;
    EXPECT_NE(msh.find("\n2 21 2 10 10 1 2 3 4 5 6 7 8 9 10\n"), std::string::npos) << msh;
    EXPECT_NE(msh.find("\n10 9 0 0\n"), std::string::npos) << msh; // x = 4.5 m in units of 0.5 m
}

// Fifth order: 21-node triangles (type 25) and 6-node lines (type 28). Gmsh numbers a triangle's
// interior nodes recursively, as a triangle of order p - 3 = 2 (Gmsh reference manual, "Node
// ordering"): the inner triangle's vertices, near the outer vertices 0, 1, 2, then the nodes of
// its edges (0 1), (1 2), (2 0). The test places each node of slosh's lattice layout at its
// barycentric point and checks the written element against that rule, stated here by position.
TEST(MeshIo, GmshOrdersTheFifthOrderInteriorRecursively) {
    constexpr int p = 5;
    // slosh's layout (fem/lagrange_triangle.hpp): vertices, edge nodes from first to second
    // vertex, interior nodes row by row of constant l1.
    std::vector<std::array<int, 3>> lattice = {{p, 0, 0}, {0, p, 0}, {0, 0, p}};
    for (int e = 0; e < 3; ++e)
        for (int q = 1; q < p; ++q) {
            std::array<int, 3> idx{0, 0, 0};
            idx[e] = p - q;
            idx[(e + 1) % 3] = q;
            lattice.push_back(idx);
        }
    for (int j = 1; j < p; ++j)
        for (int k = 1; j + k < p; ++k)
            lattice.push_back({p - j - k, j, k});
    ASSERT_EQ(lattice.size(), 21u);
    NodalMesh n;
    n.order = p;
    std::vector<int> all;
    for (std::size_t i = 0; i < lattice.size(); ++i) {
        n.nodes.push_back({static_cast<double>(lattice[i][1]), static_cast<double>(lattice[i][2])});
        all.push_back(static_cast<int>(i));
    }
    n.triangles.push_back(all);
    n.lines.push_back({0, 1, 3, 4, 5, 6});
    n.line_tags.push_back(BoundaryTag::wall);
    const std::string msh = gmsh_text(n, 1.0);
    EXPECT_NE(msh.find("\n1 28 2 1 1 1 2 4 5 6 7\n"), std::string::npos) << msh;
    const auto at = msh.find("\n2 25 2 10 10 ");
    ASSERT_NE(at, std::string::npos) << msh;
    std::istringstream line(msh.substr(at + 14));
    std::vector<std::array<int, 3>> written;
    for (int k = 0; k < 21; ++k) {
        int id = 0;
        line >> id;
        written.push_back(lattice[static_cast<std::size_t>(id - 1)]);
    }
    // Vertices and edge nodes keep slosh's order; the interior follows the recursion.
    for (std::size_t k = 0; k < 15; ++k)
        EXPECT_EQ(written[k], lattice[k]) << "node " << k;
    const std::vector<std::array<int, 3>> interior = {{3, 1, 1}, {1, 3, 1}, {1, 1, 3},
                                                      {2, 2, 1}, {1, 2, 2}, {2, 1, 2}};
    for (std::size_t k = 0; k < interior.size(); ++k)
        EXPECT_EQ(written[15 + k], interior[k]) << "interior node " << k;
}
