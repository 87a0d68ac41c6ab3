#include <gtest/gtest.h>

#include <cmath>

#include "../support.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/mesher.hpp"

using namespace slosh::mesh;

namespace {
double area(const TriMesh& m) {
    double a = 0;
    for (const auto& t : m.triangles) {
        const auto &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
        a += 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
    }
    return a;
}
} // namespace

TEST(Mesher, StraightSectionIsTiledExactly) {
    const auto g = clip(slosh::test::cylinder_loop(1.0, 3.0), 1.0);
    MeshOptions o;
    o.surface_size = 0.05;
    const auto m = triangulate(g, o);
    EXPECT_NEAR(area(m), 1.0, 1e-13);
    double fs = 0, axis = 0, wall = 0;
    for (const auto& e : m.boundary) {
        const double len = std::hypot(m.vertices[e.v1][0] - m.vertices[e.v0][0], m.vertices[e.v1][1] - m.vertices[e.v0][1]);
        (e.tag == BoundaryTag::free_surface ? fs : e.tag == BoundaryTag::axis ? axis : wall) += len;
        if (e.tag == BoundaryTag::free_surface) {
            EXPECT_EQ(m.vertices[e.v0][1], 1.0);
            EXPECT_EQ(m.vertices[e.v1][1], 1.0);
        }
        if (e.tag == BoundaryTag::axis) EXPECT_EQ(m.vertices[e.v0][0], 0.0);
    }
    EXPECT_NEAR(fs, 1.0, 1e-14);
    EXPECT_NEAR(axis, 1.0, 1e-14);
    EXPECT_NEAR(wall, 2.0, 1e-14);
}

TEST(Mesher, SizeFieldRefinesTowardTheSurface) {
    const auto g = clip(slosh::test::cylinder_loop(1.0, 3.0), 2.0);
    MeshOptions o;
    o.surface_size = 0.02;
    o.grading = 4.0;
    o.global_size = 0.2;
    const auto m = triangulate(g, o);
    double near = 0, far = 0;
    int nn = 0, nf = 0;
    for (const auto& t : m.triangles) {
        double zc = 0, len = 0;
        for (int k = 0; k < 3; ++k) {
            zc += m.vertices[t[k]][1] / 3;
            len = std::max(len, std::hypot(m.vertices[t[k]][0] - m.vertices[t[(k + 1) % 3]][0],
                                           m.vertices[t[k]][1] - m.vertices[t[(k + 1) % 3]][1]));
        }
        if (zc > 1.95) near += len, ++nn;
        if (zc < 0.5) far += len, ++nf;
    }
    ASSERT_GT(nn, 0);
    ASSERT_GT(nf, 0);
    EXPECT_LE(near / nn, 0.02 * 1.25); // longest edges bounded by the size field at the surface
    EXPECT_GT(far / nf, 4 * near / nn);
}

TEST(Mesher, CurvedWallVerticesAndMidpointsLieOnTheSphere) {
    const double R = 2.0;
    const auto g = clip(slosh::test::sphere_loop(R), 0.5);
    MeshOptions o;
    o.surface_size = 0.1;
    const auto m = triangulate(g, o);
    int walls = 0;
    for (const auto& e : m.boundary) {
        if (e.tag != BoundaryTag::wall) continue;
        ++walls;
        EXPECT_NEAR(std::hypot(m.vertices[e.v0][0], m.vertices[e.v0][1]), R, 1e-13);
        EXPECT_NEAR(std::hypot(e.mid[0], e.mid[1]), R, 1e-13);
        ASSERT_TRUE(e.curve);
        const Point p0 = e.curve->point(e.t0);
        EXPECT_NEAR(p0.r, m.vertices[e.v0][0], 1e-13);
        EXPECT_NEAR(p0.z, m.vertices[e.v0][1], 1e-13);
    }
    EXPECT_GT(walls, 10);
}

TEST(Mesher, ContactLineIsGradedWhenTheWallLeansOver) {
    // Sphere above its equator: the liquid meets the surface at an interior angle above 90
    // degrees, a singular corner, so the size field shrinks toward the contact point.
    const auto g = clip(slosh::test::sphere_loop(1.0), 0.6);
    MeshOptions o;
    o.element_order = 2;
    const SizeField f(g, o);
    ASSERT_EQ(f.contacts().size(), 1u);
    EXPECT_GT(f.contacts()[0].angle, pi / 2);
    EXPECT_GT(f.contacts()[0].exponent, 0.0);
    const Point c = f.contacts()[0].p;
    EXPECT_LT(f({c.r - 1e-3, c.z - 1e-3}), 0.5 * f({c.r - 0.3, c.z - 0.01}));
    // Below the equator the corner is convex enough: no grading.
    const auto low = clip(slosh::test::sphere_loop(1.0), -0.3);
    EXPECT_EQ(SizeField(low, o).contacts()[0].exponent, 0.0);
}

TEST(MeshIo, GmshAndVtuCountNodesAndElements) {
    const auto g = clip(slosh::test::cylinder_loop(1.0, 2.0), 1.0);
    MeshOptions o;
    o.surface_size = 0.25;
    const auto m = triangulate(g, o);
    const std::string msh = gmsh_text(m, 2);
    EXPECT_NE(msh.find("$MeshFormat\n2.2 0 8"), std::string::npos);
    const std::size_t nodes_at = msh.find("$Nodes\n") + 7;
    const int nodes = std::stoi(msh.substr(nodes_at));
    // P2: vertices + edges; Euler for a disc: E = V + T - 1.
    EXPECT_EQ(nodes, static_cast<int>(2 * m.vertices.size() + m.triangles.size() - 1));
    const std::string vtu = vtu_text(m, 1, {{"f", std::vector<double>(m.vertices.size(), 1.0)}});
    EXPECT_NE(vtu.find("NumberOfCells=\"" + std::to_string(m.triangles.size()) + "\""), std::string::npos);
    EXPECT_THROW(vtu_text(m, 1, {{"f", {1.0}}}), std::invalid_argument);
}
