#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

// Large meshes are seeded with interior rows before CGAL's refinement (mesher.cpp): the same
// size field must give about the same mesh density (the presets' accuracy is calibrated on it), the
// same angle bound and the same tiling, on a straight section and on a sphere's graded contact
// lines. Measured: 0.996 and 1.009 of the triangles, smallest angles 30.0 and 21.2 degrees.
TEST(Mesher, SeededMeshesHaveTheDensityAndAnglesOfRefinedOnes) {
    const double min_angle_degrees = std::asin(std::sqrt(0.125)) * 180.0 / 3.141592653589793;
    struct Case {
        const char* name;
        LiquidRegion region;
        double size, grading, exact_area, area_tolerance;
    };
    // The section of the unit sphere below z = 0.5 (half a circular segment of height 1.5).
    const double d = 1.5,
                 sphere_area = 0.5 * (std::acos(1.0 - d) - (1.0 - d) * std::sqrt(2.0 * d - d * d));
    // Uniform on the cylinder; graded with depth and into the contact lines on the sphere.
    const Case cases[] = {
        {"cylinder", clip(slosh::test::cylinder_loop(1.0, 2.0), 1.0), 0.012, 0.0, 1.0, 1e-12},
        {"sphere", clip(slosh::test::sphere_loop(1.0), 0.5), 0.012, 4.0, sphere_area, 1e-4}};
    for (const auto& c : cases) {
        MeshOptions o;
        o.surface_size = c.size;
        o.global_size = 2.5 * c.size;
        o.grading = c.grading;
        o.seeding = MeshOptions::Seeding::never;
        const TriMesh refined = triangulate(c.region, o);
        o.seeding = MeshOptions::Seeding::always;
        const TriMesh seeded = triangulate(c.region, o);
        ASSERT_GT(refined.triangles.size(), 20000u) << c.name; // where seeding is automatic
        const double ratio = double(seeded.triangles.size()) / double(refined.triangles.size());
        EXPECT_GT(ratio, 0.9) << c.name;
        EXPECT_LT(ratio, 1.1) << c.name;
        // CGAL's bound holds on both (no input angle below 90 degrees here); 0.1 degree for the
        // vertices moved onto the curved wall.
        double smallest = 180;
        for (const auto& t : seeded.triangles)
            for (int k = 0; k < 3; ++k) {
                const auto &p = seeded.vertices[t[k]], &q = seeded.vertices[t[(k + 1) % 3]],
                           &r = seeded.vertices[t[(k + 2) % 3]];
                const double ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0], vy = r[1] - p[1];
                smallest =
                    std::min(smallest, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) *
                                           180.0 / 3.141592653589793);
            }
        EXPECT_GT(smallest, min_angle_degrees - 0.1) << c.name;
        // Straight chords tile the cylinder exactly; along the sphere's wall they cut off about
        // h^3 / 12 a chord (h up to 2.5 sizes at depth): 1e-4 of the area bounds both meshes
        // (3.9e-5 and 3.7e-5 measured).
        EXPECT_NEAR(area(seeded), c.exact_area, c.area_tolerance * c.exact_area) << c.name;
        EXPECT_NEAR(area(refined), c.exact_area, c.area_tolerance * c.exact_area) << c.name;
        std::printf("%s: %zu triangles seeded, %zu refined (%.3f); smallest angle %.2f degrees\n",
                    c.name, seeded.triangles.size(), refined.triangles.size(), ratio, smallest);
    }
}
