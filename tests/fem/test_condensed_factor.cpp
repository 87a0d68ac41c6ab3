// The surface-last factor of A = K - sigma S: its whole, interior and surface solves against
// the matrices they claim to invert, and the impulsive problems through it against their own
// factorization.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/condensed_factor.hpp"
#include "fem/wall_problem.hpp"
#include "fem_support.hpp"

using namespace slosh;
using namespace slosh::fem;

namespace {

// Cholesky solves are backward stable: the normwise backward error |A x - b| / (|A| |x| + |b|)
// is a modest multiple of the machine epsilon (2.2e-16); 1e-14 leaves room for the growth with
// the column counts of the factor (a few hundred here).
constexpr double backward_error = 1e-14;
// Two factorizations of one matrix in other orders: their solutions differ by the condition
// number (about 1e4 here) times the rounding of each.
constexpr double two_factors = 1e-10;

// The order-m eigenproblem's shifted matrix on a sphere filled to z = 0.3 R, the axis removed.
struct Problem {
    explicit Problem(int order, int m = 1)
        : mesh(test::mesh_of(test::sphere_loop(1.0), 0.3, 0.1)), V(mesh, order) {
        const SparseMatrix K = stiffness(V, m), S = surface_mass(V);
        free_of.assign(static_cast<std::size_t>(V.size()), 0);
        for (int i : V.axis_dofs())
            free_of[static_cast<std::size_t>(i)] = -1;
        for (int& f : free_of)
            f = f == 0 ? n++ : -1;
        Sf = restrict_to(S, free_of, n);
        constexpr double sigma = -0.1;
        A = restrict_to(K, free_of, n) - sigma * Sf;
        for (int s : V.surface_dofs())
            if (free_of[static_cast<std::size_t>(s)] >= 0)
                surface.push_back(free_of[static_cast<std::size_t>(s)]);
    }
    mesh::TriMesh mesh;
    FunctionSpace V;
    SparseMatrix A, Sf;
    std::vector<int> free_of; // dof -> row of A (-1 on the axis)
    std::vector<int> surface; // rows of A on the free surface
    int n = 0;
};

Eigen::VectorXd pattern(int n, double phase) {
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i)
        b[i] = std::sin(0.37 * i + phase) + 0.5;
    return b;
}

} // namespace

TEST(CondensedFactor, SolvesTheWholeMatrix) {
    const Problem p(3);
    const CondensedFactor F(p.A, p.surface);
    ASSERT_EQ(F.outcome(), FactorOutcome::success);
    EXPECT_EQ(F.size(), p.n);
    EXPECT_EQ(F.surface_size(), static_cast<int>(p.surface.size()));
    const Eigen::VectorXd b = pattern(p.n, 0.0);
    const Eigen::VectorXd x = F.solve(b);
    EXPECT_LT((p.A * x - b).norm() / (p.A.norm() * x.norm() + b.norm()), backward_error);
}

TEST(CondensedFactor, ItsLeadingBlockSolvesTheInteriorWithTheSurfaceHeldAtZero) {
    const Problem p(3);
    const CondensedFactor F(p.A, p.surface);
    ASSERT_EQ(F.outcome(), FactorOutcome::success);
    std::vector<bool> on_surface(static_cast<std::size_t>(p.n), false);
    for (int s : p.surface)
        on_surface[static_cast<std::size_t>(s)] = true;
    const Eigen::VectorXd b = pattern(p.n, 1.0);
    const Eigen::VectorXd x = F.solve_interior(b);
    const Eigen::VectorXd r = p.A * x - b;
    double residual = 0, scale = 0;
    for (int i = 0; i < p.n; ++i) {
        if (on_surface[static_cast<std::size_t>(i)]) {
            EXPECT_EQ(x[i], 0.0) << i;
            continue;
        }
        residual += r[i] * r[i];
        scale += b[i] * b[i];
    }
    // A x restricted to the interior rows is A_II x_I (x is zero on the surface).
    EXPECT_LT(std::sqrt(residual) / (p.A.norm() * x.norm() + std::sqrt(scale)), backward_error);
}

// [A^-1]_FF y from the trailing block equals the surface part of a whole solve of (0, y).
TEST(CondensedFactor, ItsTrailingBlockIsTheSchurComplementOnTheSurface) {
    const Problem p(3);
    const CondensedFactor F(p.A, p.surface);
    ASSERT_EQ(F.outcome(), FactorOutcome::success);
    const int nf = F.surface_size();
    const Eigen::VectorXd y = pattern(nf, 2.0);
    Eigen::VectorXd padded = Eigen::VectorXd::Zero(p.n);
    for (int i = 0; i < nf; ++i)
        padded[p.surface[static_cast<std::size_t>(i)]] = y[i];
    const Eigen::VectorXd whole = F.solve(padded);
    const Eigen::VectorXd x = F.solve_surface(y);
    double d = 0;
    for (int i = 0; i < nf; ++i)
        d = std::max(d, std::abs(x[i] - whole[p.surface[static_cast<std::size_t>(i)]]));
    // Both are the same triangular solves in another grouping: rounding only.
    EXPECT_LT(d / x.cwiseAbs().maxCoeff(), two_factors);
}

// The analog's impulsive problems (zero on the surface and the axis) through the factor of the
// m = 1 eigenproblem against the factorization they had of their own.
TEST(CondensedFactor, ImpulsiveProblemsNeedNoFactorizationOfTheirOwn) {
    const Problem p(3);
    auto F = std::make_shared<const CondensedFactor>(p.A, p.surface);
    ASSERT_EQ(F->outcome(), FactorOutcome::success);
    const std::vector<int> fixed = surface_and_axis_dofs(p.V);
    const ConstrainedSolver own(stiffness(p.V, 1), fixed, "impulsive problem");
    const ConstrainedSolver shared(F, p.free_of, "impulsive problem");
    const Eigen::VectorXd b =
        wall_load(p.V, [](double r, double, double, double dz) { return r * dz; });
    const Eigen::VectorXd a = own.solve(b), c = shared.solve(b);
    EXPECT_LT((a - c).norm() / a.norm(), two_factors);
    for (int i : fixed)
        EXPECT_EQ(c[i], 0.0) << i;
}

// The orders m = 1 and 2 of one mesh have one pattern: one analysis serves both, and each factor
// is the one its own analysis gives (the ordering is structural), to the last bit. Another
// element order (another pattern) gets an analysis of its own.
TEST(CondensedFactor, OrdersOfOneMeshShareOneAnalysisAndKeepTheirOwnFactor) {
    const Problem p1(3, 1), p2(3, 2), q(2, 1);
    ASSERT_EQ(p1.surface, p2.surface);
    CondensedAnalyses shared;
    const CondensedFactor F1(p1.A, p1.surface, &shared), F2(p2.A, p2.surface, &shared);
    ASSERT_EQ(F1.outcome(), FactorOutcome::success);
    ASSERT_EQ(F2.outcome(), FactorOutcome::success);
    EXPECT_EQ(shared.size(), 1u);
    const CondensedFactor own(p2.A, p2.surface);
    EXPECT_EQ(F2.factor_entries(), own.factor_entries());
    const Eigen::VectorXd b = pattern(p2.n, 3.0);
    const Eigen::VectorXd x = F2.solve(b), y = own.solve(b);
    for (int i = 0; i < p2.n; ++i)
        ASSERT_EQ(x[i], y[i]) << i;
    const CondensedFactor G(q.A, q.surface, &shared);
    ASSERT_EQ(G.outcome(), FactorOutcome::success);
    EXPECT_EQ(shared.size(), 2u);
    const Eigen::VectorXd c = pattern(q.n, 4.0), z = G.solve(c);
    EXPECT_LT((q.A * z - c).norm() / (q.A.norm() * z.norm() + c.norm()), backward_error);
}

TEST(CondensedFactor, ReportsAMatrixThatIsNotPositiveDefinite) {
    const Problem p(2);
    // A large positive shift makes K - sigma S indefinite on the surface.
    const SparseMatrix indefinite = p.A - 1e3 * p.Sf;
    const CondensedFactor F(indefinite, p.surface);
    EXPECT_EQ(F.outcome(), FactorOutcome::failed);
}
