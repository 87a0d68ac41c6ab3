#include <gtest/gtest.h>

#include <cmath>

#include "fem/eigen_solver.hpp"
#include "fem_support.hpp"

using namespace slosh;
using namespace slosh::fem;

TEST(EigenSolver, M0NeverReturnsTheConstant) {
    const auto mesh = test::mesh_of(test::cylinder_loop(1.0, 2.0), 1.0, 0.1);
    const FunctionSpace V(mesh, 2);
    const SparseMatrix K = stiffness(V, 0), S = surface_mass(V);
    EigenOptions o;
    o.modes = 6;
    o.deflate_constant = true;
    const auto r = lowest_modes(K, S, {}, V.surface_dofs(), 1.0, o);
    ASSERT_EQ(r.status, EigenStatus::converged) << r.message;
    // The lowest m = 0 slosh mode of this cylinder has kappa = 3.83 tanh(3.83) per metre.
    EXPECT_GT(r.kappa.front(), 3.0);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(V.size());
    for (int k = 0; k < o.modes; ++k) {
        // int_F Psi r dr = 0: orthogonal to the constant in s.
        EXPECT_LT(std::abs(one.dot(S * r.vectors.col(k))), 1e-10) << k;
        EXPECT_LT(r.residuals[k], 1e-10);
    }
}

TEST(EigenSolver, ModesAreSOrthonormalAndAscending) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.2, 0.1);
    const FunctionSpace V(mesh, 3);
    const SparseMatrix K = stiffness(V, 1), S = surface_mass(V);
    EigenOptions o;
    o.modes = 5;
    const auto r = lowest_modes(K, S, V.axis_dofs(), V.surface_dofs(), 1.0, o);
    ASSERT_EQ(r.status, EigenStatus::converged);
    const Eigen::MatrixXd G = r.vectors.transpose() * S * r.vectors;
    EXPECT_LT((G - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-9);
    for (int k = 1; k < 5; ++k)
        EXPECT_GT(r.kappa[k], r.kappa[k - 1] * (1 + 1e-6));
    // Psi = 0 on the axis.
    for (int i : V.axis_dofs())
        EXPECT_EQ(r.vectors(i, 0), 0.0);
}

TEST(EigenSolver, ReportsTooFewSurfaceUnknowns) {
    const auto mesh = test::mesh_of(test::cylinder_loop(1.0, 2.0), 1.0, 0.5);
    const FunctionSpace V(mesh, 1);
    EigenOptions o;
    o.modes = 50;
    const auto r =
        lowest_modes(stiffness(V, 1), surface_mass(V), V.axis_dofs(), V.surface_dofs(), 1.0, o);
    EXPECT_EQ(r.status, EigenStatus::too_few_dofs);
    EXPECT_FALSE(r.message.empty());
}

// Another ordering or factor kind changes only the rounding of the factor: the eigenvalues, whose
// residuals are below 1e-12 (the Lanczos tolerance), agree to that level.
TEST(EigenSolver, OrderingsAndFactorKindsAgree) {
    constexpr double mode_tolerance = 1e-10;
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.2, 0.08);
    const FunctionSpace V(mesh, 3);
    const SparseMatrix K = stiffness(V, 1), S = surface_mass(V);
    EigenOptions o;
    o.modes = 5;
    const auto base = lowest_modes(K, S, V.axis_dofs(), V.surface_dofs(), 1.0, o);
    ASSERT_EQ(base.status, EigenStatus::converged) << base.message;
    for (Ordering ordering : {Ordering::surface_last, Ordering::amd, Ordering::metis,
                              Ordering::nested_dissection, Ordering::automatic})
        for (Factorization f : {Factorization::simplicial, Factorization::supernodal}) {
            o.ordering = ordering;
            o.factorization = f;
            const auto r = lowest_modes(K, S, V.axis_dofs(), V.surface_dofs(), 1.0, o);
            ASSERT_EQ(r.status, EigenStatus::converged)
                << to_string(ordering) << " " << to_string(f);
            for (int k = 0; k < o.modes; ++k) {
                EXPECT_NEAR(r.kappa[k] / base.kappa[k], 1.0, 1e-12)
                    << to_string(ordering) << " " << to_string(f);
                // The modes too (the simplicial AMD base solves its Lanczos products on the rows
                // the surface reaches only and lifts all modes in one solve; the supernodal
                // factors solve with the whole factor, one vector at a time): the Lanczos
                // tolerance 1e-12 over the modes' relative gaps (at least 0.1 here) bounds the
                // difference.
                const double peak = base.vectors.col(k).cwiseAbs().maxCoeff();
                EXPECT_LT((r.vectors.col(k) - base.vectors.col(k)).cwiseAbs().maxCoeff(),
                          mode_tolerance * peak)
                    << to_string(ordering) << " " << to_string(f) << " mode " << k + 1;
            }
        }
}
