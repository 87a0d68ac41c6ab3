// Meshing cost per triangle from 1e4 to 1e6 triangles (issue 17: flat within 1.5 times), on the
// flat cylinder under a uniform size and on a sphere filled above its centre, whose contact line is
// graded (size queries then visit the graded neighbourhood as well as the smooth field). Google
// Benchmark's own harness; `ns/triangle` is the figure to compare across sizes. The zigzag wall
// of 2e4 to 8e4 points (every vertex a graded corner, the hostile contour file's case) gives the
// time in contour points: `ms` per run is the figure there.
#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>
#include <memory>

#include "mesh/contour.hpp"
#include "mesh/liquid_region.hpp"
#include "mesh/mesher.hpp"
#include "../tests/mesh/zigzag_wall.hpp"

namespace {

using namespace slosh::mesh;

BoundaryLoop cylinder(double radius, double height) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{radius, 0}));
    c.add(std::make_shared<LineSegment>(Point{radius, 0}, Point{radius, height}));
    c.add(std::make_shared<LineSegment>(Point{radius, height}, Point{0, height}));
    return c.close();
}

BoundaryLoop sphere(double radius) {
    Contour c;
    c.add(EllipticalArc::through({0, 0}, radius, radius, {0, -radius}, {0, radius}, true));
    return c.close();
}

// CGAL's triangles per size^2 under a uniform field (mesher.cpp: 6 per size^2 of area); the size
// that gives about `triangles` over `area`.
double size_for(double triangles, double area) {
    constexpr double triangles_per_size_squared = 6.0;
    return std::sqrt(triangles_per_size_squared * area / triangles);
}

void run(benchmark::State& state, const LiquidRegion& region, MeshOptions o) {
    std::size_t triangles = 0;
    for (auto _ : state) {
        try {
            const TriMesh m = triangulate(region, o);
            triangles = m.triangles.size();
            benchmark::DoNotOptimize(m.vertices.data());
        } catch (const std::exception& e) { // the mesher's guard on unknowns, say
            state.SkipWithError(e.what());
            break;
        }
    }
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["ns/triangle"] =
        benchmark::Counter(static_cast<double>(triangles) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Uniform size over the R = 1 m, h = 1 m section (area 1 m^2), P1 so that the mesher's guard on
// unknowns admits 1e6 triangles.
void uniform_cylinder(benchmark::State& state) {
    const LiquidRegion region = clip(cylinder(1.0, 2.0), 1.0);
    MeshOptions o;
    o.element_order = 1;
    o.surface_size = o.global_size = size_for(static_cast<double>(state.range(0)), 1.0);
    o.grading = 0.0;
    run(state, region, o);
}

// Sphere R = 1 m filled to z = 0.5 m: the contact line's interior angle is 120 degrees
// (pi/alpha = 1.5), graded for P2 as size ~ rho^0.25 within a of it, beside the default field
// scaled. P2's guard on unknowns (triangles p^2/2 below 1e6) stops the sequence at 4e5.
void graded_sphere(benchmark::State& state) {
    const LiquidRegion region = clip(sphere(1.0), 0.5);
    MeshOptions o;
    o.element_order = 2;
    // Section area: the half disk below z = 0.5 (circular segment of height 1.5, halved).
    const double d = 1.5,
                 area = 0.5 * (std::acos(1.0 - d) - (1.0 - d) * std::sqrt(2.0 * d - d * d));
    o.surface_size = size_for(static_cast<double>(state.range(0)), area);
    o.global_size = 2.5 * o.surface_size;
    run(state, region, o);
}

// A sphere of radius 1 m as a polyline of 400 chords, filled to z = 0.3 m: every vertex is a wall
// corner graded for P2 (interior angle just below 180 degrees), the case a size query used to
// scan every singular point for.
void polyline_sphere(benchmark::State& state) {
    Contour c;
    constexpr int sides = 400;
    Point prev{0, -1};
    for (int k = 1; k <= sides; ++k) {
        const double t = 3.141592653589793 * k / sides;
        const Point p{k == sides ? 0.0 : std::sin(t), -std::cos(t)};
        c.add(std::make_shared<LineSegment>(prev, p));
        prev = p;
    }
    const LiquidRegion region = clip(c.close(), 0.3);
    MeshOptions o;
    o.element_order = 2;
    const double d = 1.3,
                 area = 0.5 * (std::acos(1.0 - d) - (1.0 - d) * std::sqrt(2.0 * d - d * d));
    o.surface_size = size_for(static_cast<double>(state.range(0)), area);
    o.global_size = 2.5 * o.surface_size;
    run(state, region, o);
}

// A cylinder of radius 1 m and height 2 m whose wall zigzags through `points` vertices (r
// alternating 1 and 1 + dz/2, dz = 2 m / points: interior angles of 127 and 233 degrees, all graded
// for P3, `slosh modes`' order), filled to 1.5 m with the default field: the contour a plain
// contour file of that many lines makes. The mesh grows with the points (the size at the wall
// follows the corners' spacing).
void zigzag_wall(benchmark::State& state) {
    const long points = state.range(0);
    constexpr double height = 2.0, fill = 1.5, amplitude = 0.5; // amplitude in units of dz
    const double dz = height / static_cast<double>(points);
    const Contour c = slosh::test::zigzag_wall(
        points, height, [=](long k) { return k % 2 == 1 ? amplitude * dz : 0.0; });
    const LiquidRegion region = clip(c.close(), fill);
    MeshOptions o;
    o.element_order = 3;
    run(state, region, o);
}

} // namespace

BENCHMARK(zigzag_wall)
    ->Arg(20000)
    ->Arg(40000)
    ->Arg(80000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(uniform_cylinder)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(graded_sphere)->Arg(10000)->Arg(100000)->Arg(400000)->Unit(benchmark::kMillisecond);
BENCHMARK(polyline_sphere)->Arg(10000)->Arg(100000)->Arg(300000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
