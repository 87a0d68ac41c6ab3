// The size field's indexed query against the scan of every singular point it replaces.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "../support.hpp"
#include "mesh/mesher.hpp"
#include "mesh/size_field.hpp"
#include "zigzag_wall.hpp"

using namespace slosh::mesh;

namespace {
// A sphere of radius 1 m as a polyline of `sides` chords: every vertex is a wall corner of
// interior angle just below 180 degrees, graded for P2 (pi/alpha just above 1, not an integer).
BoundaryLoop polygon_sphere(int sides) {
    Contour c;
    Point prev{0, -1};
    for (int k = 1; k <= sides; ++k) {
        const double t = pi * k / sides;
        const Point p{k == sides ? 0.0 : std::sin(t), -std::cos(t)};
        c.add(std::make_shared<LineSegment>(prev, p));
        prev = p;
    }
    return c.close();
}
} // namespace

// Exact equality: the index changes which singular points are visited, not the arithmetic of
// any one of them, and those it skips are out of reach (their term would leave the minimum).
TEST(SizeField, IndexedQueryEqualsTheScanOfEverySingularPoint) {
    const auto region = clip(polygon_sphere(400), 0.3);
    MeshOptions o;
    o.element_order = 2;
    const SizeField size(region, o);
    int graded = 0;
    for (const auto& c : size.contacts())
        graded += c.exponent > 0.0;
    ASSERT_GT(graded, 100); // the index has many points to choose among
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> r(-0.05, 1.05), z(-1.05, 0.35);
    int reached = 0;
    for (int k = 0; k < 200000; ++k) {
        const Point p{r(rng), z(rng)};
        const double s = size(p);
        ASSERT_EQ(s, size.by_scan(p)) << p.r << " " << p.z;
        for (const auto& c : size.contacts())
            if (c.exponent > 0.0 && distance(p, c.p) < c.reach) {
                ++reached;
                break;
            }
    }
    EXPECT_GT(reached, 1000); // many queries are inside a graded neighbourhood
    // The points CGAL asks about: the centroids of the section's mesh.
    o.surface_size = 0.05;
    const auto mesh = triangulate(region, o);
    for (const auto& t : mesh.triangles) {
        Point c{};
        for (int v : t)
            c = c + (1.0 / 3.0) * Point{mesh.vertices[v][0], mesh.vertices[v][1]};
        ASSERT_EQ(size(c), size.by_scan(c));
    }
}

// A random zigzag wall (every vertex a corner of random angle, re-entrant or not, graded for P3)
// and a scaled field: the tree's pruning bound mixes exponents, bases and reaches, and a bound a
// rounding too high would skip the corner that decides the size. Queries crowd the wall, where
// thousands of corners are within reach and the nearest is not always the one that decides.
TEST(SizeField, TreeQueryEqualsTheScanOnARandomZigzagWall) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    constexpr int points = 3000;
    constexpr double height = 2.0, dz = height / points;
    const Contour c =
        slosh::test::zigzag_wall(points, height, [&](long) { return 2.0 * dz * unit(rng); });
    const auto region = clip(c.close(), 1.5);
    MeshOptions o;
    o.element_order = 3;
    o.scale = 0.8;
    const SizeField size(region, o);
    int graded = 0;
    for (const auto& corner : size.contacts())
        graded += corner.exponent > 0.0;
    ASSERT_GT(graded, points / 2);
    std::uniform_real_distribution<double> z(-0.05, 1.55);
    std::exponential_distribution<double> from_wall(100.0); // mean 1 cm inside the wall
    int below_smooth = 0;
    constexpr int queries = 20000;
    for (int k = 0; k < queries; ++k) {
        const Point p{1.0 - from_wall(rng) + 0.01 * unit(rng), z(rng)};
        const double s = size(p);
        ASSERT_EQ(s, size.by_scan(p)) << p.r << " " << p.z;
        below_smooth += s < size({0.0, p.z}); // graded here, not the smooth field alone
    }
    EXPECT_GT(below_smooth, queries / 2);
}

// Without graded points (a cylinder's right-angled corners) the query is the smooth field.
TEST(SizeField, RightAngledCornersAreNotGraded) {
    const auto region = clip(slosh::test::cylinder_loop(1.0, 3.0), 1.0);
    const SizeField size(region, MeshOptions{});
    for (const auto& c : size.contacts())
        EXPECT_EQ(c.exponent, 0.0);
    for (double z : {0.0, 0.5, 1.0})
        EXPECT_EQ(size({1.0, z}), size.by_scan({1.0, z}));
}

// graded_radius inverts the grading: just inside it the contact's grading gives a size below the
// asked one, just outside it no longer does (the seeds' finer levels search only inside).
TEST(SizeField, GradedRadiusBoundsWhereTheGradingIsBelowASize) {
    const auto region = clip(slosh::test::sphere_loop(1.0), 0.5);
    MeshOptions o;
    o.element_order = 2;
    o.scale = 0.7; // the radius must see the field's scale too
    const SizeField size(region, o);
    constexpr double margin = 1e-6; // relative step across the radius
    int checked = 0;
    for (const auto& c : size.contacts()) {
        if (!(c.exponent > 0.0))
            continue;
        // Into the liquid from a contact line on the sphere's wall: down and toward the axis.
        const Point into{-std::sqrt(0.5), -std::sqrt(0.5)};
        // Sizes below the grading's start (base, scaled): reached inside the neighbourhood.
        for (double fraction : {0.3, 0.5, 0.7}) {
            const double t = fraction * o.scale * c.base;
            const double rho = size.graded_radius(c, t);
            ASSERT_GT(rho, 0.0);
            ASSERT_LT(rho, c.reach);
            EXPECT_LT(size.by_scan(c.p + (1.0 - margin) * rho * into), t) << fraction;
            EXPECT_GE(size.by_scan(c.p + (1.0 + margin) * rho * into), t * (1.0 - 1e-12))
                << fraction;
            ++checked;
        }
        // A size no grading reaches below: the whole neighbourhood.
        EXPECT_EQ(size.graded_radius(c, 1e3), c.reach);
    }
    EXPECT_GT(checked, 0);
}
