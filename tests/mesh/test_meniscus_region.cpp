#include <gtest/gtest.h>

#include <cmath>

#include "../support.hpp"
#include "mesh/meniscus_region.hpp"
#include "mesh/mesher.hpp"

using namespace slosh::mesh;

namespace {

constexpr double deg = pi / 180.0;

Meniscus solve(const BoundaryLoop& loop, double volume, double bond, double angle) {
    MeniscusInput in;
    in.volume = volume;
    in.bond_number = bond;
    in.contact_angle = angle;
    return solve_meniscus(loop, in);
}

// pi int r^2 dz along the mesh's boundary, each edge the quadratic through its ends and its mid
// node (the isoparametric P2 mesh's boundary; interior edges are straight and cancel), or the
// chord (the P1 mesh). Three Gauss points integrate the quadratic edge's degree-5 integrand.
double mesh_volume(const TriMesh& mesh, bool quadratic) {
    constexpr double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    constexpr double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double v = 0;
    for (const auto& e : mesh.boundary) {
        const auto& a = mesh.vertices[e.v0];
        const auto& b = mesh.vertices[e.v1];
        const std::array<double, 2> m =
            quadratic ? e.mid : std::array<double, 2>{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
        for (int q = 0; q < 3; ++q) {
            const double x = gx[q];
            // Lagrange basis on [-1, 1] at -1, 0, 1 and its derivative.
            const double la = 0.5 * x * (x - 1), lm = 1 - x * x, lb = 0.5 * x * (x + 1);
            const double da = x - 0.5, dm = -2 * x, db = x + 0.5;
            const double r = la * a[0] + lm * m[0] + lb * b[0];
            const double dz = da * a[1] + dm * m[1] + db * b[1];
            v += gw[q] * r * r * dz;
        }
    }
    return pi * v;
}

} // namespace

// The region under the meniscus holds the solved volume (its exact boundary integral), and
// the meshed region converges to it: the P2 mesh's boundary follows the meniscus and the wall
// to the third order and its volume faster (the fourth, by the symmetry of the quadratic's
// error on each edge), the P1 chords' to the second.
TEST(MeniscusRegion, MeshedVolumeConvergesToTheTargetAtTheElementsOrder) {
    const auto loop = slosh::test::cylinder_loop(1.0, 2.0);
    const double V = 0.9 * pi;
    for (double bond : {0.0, 20.0}) {
        const Meniscus m = solve(loop, V, bond, 35 * deg);
        ASSERT_TRUE(m.converged()) << m.message;
        const LiquidRegion g = meniscus_region(loop, m);
        EXPECT_NEAR(g.volume(), V, 1e-9 * V) << bond;
        std::vector<double> h, e1, e2;
        for (double scale : {2.0, 1.0, 0.5, 0.25}) {
            MeshOptions o;
            o.scale = scale;
            o.global_size = 0.2;
            o.surface_size = 0.1;
            const TriMesh mesh = triangulate(g, o);
            h.push_back(scale);
            e1.push_back(std::abs(mesh_volume(mesh, false) - V) / V);
            e2.push_back(std::abs(mesh_volume(mesh, true) - V) / V);
        }
        // The rate between the two finest meshes (the coarsest are before the asymptotic
        // range: measured 2.1 and 2.3 for P1, 4.1 and 4.3 for P2 at Bo = 0 and 20).
        const std::vector<double> fine_h(h.end() - 2, h.end());
        EXPECT_GT(slosh::test::fitted_rate(fine_h, {e1.end() - 2, e1.end()}), 1.8) << bond;
        EXPECT_GT(slosh::test::fitted_rate(fine_h, {e2.end() - 2, e2.end()}), 3.5) << bond;
        EXPECT_LT(e2.back(), 1e-6) << bond;
    }
}

// At zero gravity the meniscus is a sphere: every vertex and mid node of the free-surface edges
// lies on it (the mesher's points on the solved curve), the edges run from the axis to the
// contact point, and no free-surface vertex was flattened onto the fill height.
TEST(MeniscusRegion, FreeSurfaceEdgesLieOnTheMeniscus) {
    const double R = 1.0;
    const auto loop = slosh::test::cylinder_loop(R, 2.0);
    const double theta = 50 * deg;
    const Meniscus m = solve(loop, 1.1 * pi, 0.0, theta);
    ASSERT_TRUE(m.converged()) << m.message;
    const double rho = R / std::cos(theta), zc = m.apex_height + rho;
    const TriMesh mesh = triangulate(meniscus_region(loop, m), MeshOptions{});
    double r_min = HUGE_VAL, r_max = 0;
    int edges = 0;
    for (const auto& e : mesh.boundary) {
        if (e.tag != BoundaryTag::free_surface)
            continue;
        ++edges;
        for (const auto& p : {mesh.vertices[e.v0], mesh.vertices[e.v1], e.mid}) {
            EXPECT_NEAR(std::hypot(p[0], p[1] - zc), rho, 1e-9);
            r_min = std::min(r_min, p[0]);
            r_max = std::max(r_max, p[0]);
        }
    }
    EXPECT_GT(edges, 10);
    EXPECT_EQ(r_min, 0.0);
    EXPECT_NEAR(r_max, R, 1e-12);
    // The meniscus rises 0.19 m from the apex to the wall: not the flat surface.
    EXPECT_GT(m.contact.p.z - m.apex_height, 0.1);
}

TEST(MeniscusRegion, NeedsAConvergedMeniscus) {
    const auto loop = slosh::test::sphere_loop(1.0);
    const Meniscus bubble = solve(loop, 2 * pi / 3, 0.0, 0.0);
    ASSERT_FALSE(bubble.converged());
    EXPECT_THROW(meniscus_region(loop, bubble), ContourError);
}
