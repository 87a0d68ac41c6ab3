// Observed order of convergence of kappa under uniform refinement: 2p for Lagrange elements of
// order p on the smooth flat-bottom cylinder solution (energy-norm error h^p, eigenvalue error
// its square).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_support.hpp"
#include "fem/eigen_solver.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;


TEST(Convergence, ObservedOrderIsTwiceTheElementOrder) {
    const double R = 1.0, depth = 1.0;
    const auto loop = test::cylinder_loop(R, 2.0);
    struct Case {
        int p;
        std::vector<double> sizes;
        double lo, hi;
        std::vector<int> modes = {1, 2};
    };
    // Expected rates 2p; the bands allow for the irregularity of unstructured meshes. P5 is near
    // round-off on mode (1,1) from the first mesh on (3.6e-12): modes (1,2) and (1,3) carry it.
    const std::vector<Case> cases = {{1, {0.2, 0.14, 0.1, 0.07}, 1.7, 2.4},
                                     {2, {0.4, 0.28, 0.2, 0.14}, 3.5, 4.6},
                                     {3, {0.5, 0.35, 0.25}, 5.2, 7.0},
                                     {4, {0.5, 0.35, 0.25}, 7.0, 9.2},
                                     {5, {0.5, 0.35, 0.25}, 8.5, 11.5, {2, 3}}};
    for (const auto& c : cases)
        for (int n : c.modes) {
            std::vector<double> h, err;
            for (double s : c.sizes) {
                const auto mesh = test::mesh_of(loop, depth, s);
                const fem::FunctionSpace V(mesh, c.p);
                fem::EigenOptions o;
                o.modes = c.modes.back();
                const auto r = fem::lowest_modes(fem::stiffness(V, 1), fem::surface_mass(V), V.axis_dofs(),
                                                 V.surface_dofs(), 1.0, o);
                ASSERT_EQ(r.status, fem::EigenStatus::converged);
                h.push_back(std::sqrt(1.0 / mesh.triangles.size())); // mean element size, area 1
                err.push_back(r.kappa[n - 1] / verify::cylinder_kappa(1, n, R, depth) - 1.0);
                ASSERT_GT(err.back(), 0.0) << "upper bound";
            }
            const double rate = test::fitted_rate(h, err);
            std::printf("P%d, mode (1,%d): errors", c.p, n);
            for (double e : err) std::printf(" %.2e", e);
            std::printf("; observed order %.2f (expected %d)\n", rate, 2 * c.p);
            EXPECT_GT(rate, c.lo) << "P" << c.p << " n=" << n;
            EXPECT_LT(rate, c.hi) << "P" << c.p << " n=" << n;
        }
}
