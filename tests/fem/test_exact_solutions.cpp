// Exact solutions: the flat-bottom cylinder (Bessel roots) and the 45-degree cone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../support.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;

class CylinderDepth : public ::testing::TestWithParam<double> {};

// kappa_mn R = e_mn tanh(e_mn h / R); the "fine" preset must reach 1e-8 relative for
// m = 0..3, n = 1..5 (issue 2 acceptance). FEM eigenvalues are upper bounds: error >= 0.
TEST_P(CylinderDepth, FinePresetMatchesBesselRootsTo1e8) {
    const double R = 1.0, h = GetParam() * R;
    auto s = fem::preset("fine");
    s.orders = {0, 1, 2, 3};
    s.modes = 5;
    fem::SloshProblem p(test::cylinder_loop(R, std::max(4.0, 1.5 * h)), h, s);
    p.setup();
    p.solve();
    ASSERT_EQ(p.modes().size(), 20u);
    double worst = 0;
    for (const auto& md : p.modes()) {
        const double exact = verify::cylinder_kappa(md.m, md.n, R, h);
        const double rel = md.kappa / exact - 1.0;
        worst = std::max(worst, std::abs(rel));
        EXPECT_LT(std::abs(rel), 1e-8) << "m=" << md.m << " n=" << md.n;
        EXPECT_GT(rel, -1e-11) << "upper bound violated, m=" << md.m << " n=" << md.n;
    }
    std::printf("h/R = %g: %d unknowns, worst relative error %.2e\n", GetParam(), p.space().size(), worst);
}

INSTANTIATE_TEST_SUITE_P(Depths, CylinderDepth, ::testing::Values(0.25, 1.0, 3.0));

// phi = x z is an exact mode of the 45-degree cone: kappa_11 a = 1. It is a quadratic, so every
// element of order >= 2 reproduces it up to roundoff.
TEST(Cone45, FirstLateralModeIsExact) {
    for (int p : {2, 3, 4}) {
        auto s = fem::preset("coarse");
        s.element_order = p;
        s.orders = {1};
        s.modes = 3;
        const double h = 0.7;
        fem::SloshProblem prob(test::cone45_loop(1.0), h, s);
        prob.setup();
        prob.solve();
        EXPECT_NEAR(prob.modes()[0].kappa * prob.region().surface_radius(), 1.0, 1e-8) << "P" << p;
        // The mode shape is r z on the nodes (up to normalisation).
        const auto& nodes = prob.space().nodes();
        const auto& psi = prob.modes()[0].psi;
        int ref = prob.space().surface_dofs().back();
        for (int i = 0; i < prob.space().size(); ++i)
            EXPECT_NEAR(psi[i] * nodes[ref][0] * nodes[ref][1], psi[ref] * nodes[i][0] * nodes[i][1], 1e-9);
    }
}

// Seeded meshes (mesher.cpp: interior rows before CGAL's refinement, automatic above 20,000
// triangles) are as accurate as refined ones: on the cylinder, the first five kappa of m = 0..2
// on a P2 mesh of each kind against the Bessel roots, the seeded mesh's worst error within 1.5
// times the refined one's (the two are meshes of one size field, about as many triangles; errors
// 1.1e-4 measured, seeded 0.94 of refined), and every FEM eigenvalue above the exact one.
TEST(CylinderSeeded, SeededMeshIsAsAccurateAsTheRefinedOne) {
    const double R = 1.0, h = 1.0;
    double worst[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        auto s = fem::preset("coarse");
        s.mesh.surface_size = 0.03;
        s.mesh.seeding =
            k == 0 ? mesh::MeshOptions::Seeding::never : mesh::MeshOptions::Seeding::always;
        s.orders = {0, 1, 2};
        s.modes = 5;
        fem::SloshProblem p(test::cylinder_loop(R, 2.0), h, s);
        p.setup();
        p.solve();
        ASSERT_EQ(p.modes().size(), 15u);
        for (const auto& md : p.modes()) {
            const double rel = md.kappa / verify::cylinder_kappa(md.m, md.n, R, h) - 1.0;
            EXPECT_GT(rel, -1e-12) << "m=" << md.m << " n=" << md.n;
            worst[k] = std::max(worst[k], std::abs(rel));
        }
    }
    std::printf("P2 cylinder: worst kappa error %.3g refined, %.3g seeded (%.2f)\n", worst[0],
                worst[1], worst[1] / worst[0]);
    EXPECT_LT(worst[1], 1.5 * worst[0]);
}
