// Property tests of the assembled matrices: symmetry, null space, exact integrals, scaling, and
// patch tests (harmonic polynomials in the space give K u = boundary flux to roundoff).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "fem/eigen_solver.hpp"
#include "fem_support.hpp"

using namespace slosh;
using namespace slosh::fem;

namespace {
double asymmetry(const SparseMatrix& A) {
    const SparseMatrix d = A - SparseMatrix(A.transpose());
    return d.norm() / A.norm();
}
} // namespace

class AssemblyByOrder : public ::testing::TestWithParam<int> {};

TEST_P(AssemblyByOrder, StiffnessIsSymmetricForEveryM) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.2);
    const FunctionSpace V(mesh, GetParam());
    for (int m = 0; m <= 3; ++m)
        EXPECT_LT(asymmetry(stiffness(V, m)), 1e-15) << m;
    EXPECT_LT(asymmetry(surface_mass(V)), 1e-15);
}

TEST_P(AssemblyByOrder, ConstantsSpanTheNullSpaceOfM0Stiffness) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.2);
    const FunctionSpace V(mesh, GetParam());
    const SparseMatrix K = stiffness(V, 0);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(V.size());
    EXPECT_LT((K * one).norm(), 1e-13 * K.norm());
    // and nothing else: K is positive on a non-constant vector.
    const Eigen::VectorXd z = test::interpolate(V, [](double, double zz) { return zz; });
    EXPECT_GT(z.dot(K * z), 1e-3);
    // For m >= 1 constants are not in the null space.
    EXPECT_GT(one.dot(stiffness(V, 1) * one), 1e-3);
}

// sum_ij S_ij = int_F r dr = a^2 / 2 exactly; with u = r^2: int_F r^3 dr = a^4 / 4.
TEST_P(AssemblyByOrder, SurfaceMassIntegratesExactly) {
    const double R = 1.7, h = 0.4;
    const auto mesh = test::mesh_of(test::sphere_loop(R), h, 0.2);
    const FunctionSpace V(mesh, GetParam());
    const double a2 = R * R - h * h;
    const SparseMatrix S = surface_mass(V);
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(V.size());
    EXPECT_NEAR(one.dot(S * one), a2 / 2, 1e-13);
    if (GetParam() >= 2) {
        const Eigen::VectorXd r = test::interpolate(V, [](double rr, double) { return rr; });
        EXPECT_NEAR(r.dot(S * r), a2 * a2 / 4, 1e-13);
    }
}

TEST_P(AssemblyByOrder, MatricesScaleWithTheTank) {
    const int p = GetParam();
    auto mesh = test::mesh_of(test::cone45_loop(1.0), 0.8, 0.15);
    const FunctionSpace V(mesh, p);
    for (double s : {1e-3, 1e3}) {
        auto scaled = mesh;
        for (auto& v : scaled.vertices)
            v = {v[0] * s, v[1] * s};
        for (auto& e : scaled.boundary)
            e.mid = {e.mid[0] * s, e.mid[1] * s};
        const FunctionSpace Vs(scaled, p);
        for (int m : {0, 1, 2}) {
            const SparseMatrix K = stiffness(V, m), Ks = stiffness(Vs, m);
            EXPECT_LT((Ks - s * K).norm(), 1e-13 * s * K.norm()) << "m=" << m << " s=" << s;
        }
        const SparseMatrix S = surface_mass(V), Ss = surface_mass(Vs);
        EXPECT_LT((Ss - s * s * S).norm(), 1e-13 * s * s * S.norm());
    }
}

INSTANTIATE_TEST_SUITE_P(Orders, AssemblyByOrder, ::testing::Values(1, 2, 3, 4));

struct Patch {
    int m, degree;
    std::function<double(double, double)> u;
    std::function<std::array<double, 2>(double, double)> grad;
    const char* name;
};

// u(r, z) cos(m theta) harmonic in 3-D: k(u, v) = int_boundary r du/dn v ds for every v.
TEST(PatchTest, HarmonicPolynomialsGiveTheirBoundaryFlux) {
    const std::vector<Patch> patches = {
        {0, 1, [](double, double z) { return z; },
         [](double, double) {
             return std::array<double, 2>{0, 1};
         },
         "z"},
        {0, 2, [](double r, double z) { return z * z - r * r / 2; },
         [](double r, double z) {
             return std::array<double, 2>{-r, 2 * z};
         },
         "z^2 - r^2/2"},
        {1, 1, [](double r, double) { return r; },
         [](double, double) {
             return std::array<double, 2>{1, 0};
         },
         "x"},
        {1, 2, [](double r, double z) { return r * z; },
         [](double r, double z) {
             return std::array<double, 2>{z, r};
         },
         "x z"},
        {2, 2, [](double r, double) { return r * r; },
         [](double r, double) {
             return std::array<double, 2>{2 * r, 0};
         },
         "x^2 - y^2"},
        {1, 3, [](double r, double z) { return r * (4 * z * z - r * r); },
         [](double r, double z) {
             return std::array<double, 2>{4 * z * z - 3 * r * r, 8 * r * z};
         },
         "x (4 z^2 - r^2)"},
    };
    const std::vector<std::pair<const char*, mesh::TriMesh>> meshes = {
        {"cylinder", test::mesh_of(test::cylinder_loop(1.0, 2.0), 1.3, 0.15)},
        {"cone", test::mesh_of(test::cone45_loop(1.0), 0.9, 0.15)}};
    for (const auto& [name, mesh] : meshes)
        for (int p = 1; p <= max_order; ++p) {
            const FunctionSpace V(mesh, p);
            for (const auto& patch : patches) {
                if (patch.degree > p)
                    continue;
                const SparseMatrix K = stiffness(V, patch.m);
                const Eigen::VectorXd u = test::interpolate(V, patch.u);
                Eigen::VectorXd d = K * u - test::boundary_flux(V, patch.grad);
                // Axis dofs carry Psi = 0 for m >= 1: their equations are not part of the problem.
                if (patch.m > 0)
                    for (int i : V.axis_dofs())
                        d[i] = 0;
                // Relative to the sizes of the terms summed, |K| |u| (the componentwise scale of
                // round-off in K u): P6's equispaced basis sums larger terms of both signs than
                // P1-P5 (its residual was 1.1e-12 of |K u|, 2.4e-14 absolute).
                const Eigen::VectorXd scale = SparseMatrix(K.cwiseAbs()) * u.cwiseAbs();
                EXPECT_LT(d.lpNorm<Eigen::Infinity>(), 1e-12 * scale.lpNorm<Eigen::Infinity>())
                    << name << " P" << p << " u = " << patch.name;
            }
        }
}

// The assembly into the space's coupling pattern, with and without threads, against the
// straightforward one: element matrices from element_points into triplets, summed by Eigen.
TEST(AssemblyPaths, PatternAndThreadedAssemblyMatchTheTripletReference) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.08);
    for (int p : {1, 3}) {
        const FunctionSpace V(mesh, p);
        ASSERT_GT(V.element_count(), 400u); // enough elements for two threads
        for (int m : {0, 2}) {
            std::vector<Eigen::Triplet<double>> t;
            const int nn = V.nodes_per_element();
            for (std::size_t e = 0; e < V.element_count(); ++e) {
                const auto en = V.element(e);
                Eigen::MatrixXd Ke = Eigen::MatrixXd::Zero(nn, nn);
                for (const auto& ep : element_points(V, e, m))
                    for (int a = 0; a < nn; ++a)
                        for (int b = 0; b < nn; ++b)
                            Ke(a, b) +=
                                ep.weight * ep.r * (ep.dNr[a] * ep.dNr[b] + ep.dNz[a] * ep.dNz[b]) +
                                (m == 0 ? 0.0 : ep.weight * m * m / ep.r * ep.N[a] * ep.N[b]);
                for (int a = 0; a < nn; ++a)
                    for (int b = 0; b < nn; ++b)
                        t.emplace_back(en[a], en[b], Ke(a, b));
            }
            SparseMatrix reference(V.size(), V.size());
            reference.setFromTriplets(t.begin(), t.end());
            const SparseMatrix one = stiffness(V, m, 1), two = stiffness(V, m, 2);
            // Same sums in another association order: roundoff of the entries only.
            EXPECT_LT((one - reference).norm(), 1e-12 * reference.norm()) << "P" << p << " m=" << m;
            EXPECT_EQ(one.nonZeros(), reference.nonZeros());
            // Threads change nothing, bit for bit.
            ASSERT_EQ(one.nonZeros(), two.nonZeros());
            for (Eigen::Index k = 0; k < one.nonZeros(); ++k) {
                ASSERT_EQ(one.valuePtr()[k], two.valuePtr()[k]);
                ASSERT_EQ(one.innerIndexPtr()[k], two.innerIndexPtr()[k]);
            }
        }
    }
}

// A triangle that repeats a vertex would give its columns a repeated row: refused when the
// space is built, before any matrix has the pattern.
TEST(AssemblyPaths, ElementRepeatingANodeIsRefused) {
    mesh::TriMesh mesh;
    mesh.vertices = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
    mesh.triangles = {{0, 1, 2}};
    for (int p : {1, 2, 3})
        EXPECT_NO_THROW(FunctionSpace(mesh, p)) << "P" << p;
    mesh.triangles.push_back({0, 1, 1});
    for (int p : {1, 2, 3})
        EXPECT_THROW(FunctionSpace(mesh, p), std::invalid_argument) << "P" << p;
}

// Several orders in one pass (K_m = G + m^2 R, G and R assembled once for all of them): each
// matrix bit for bit that order's own assembly, in the caller's positions, on straight and curved
// elements, with one and two threads.
TEST(AssemblyPaths, OrdersAssembledTogetherMatchTheirOwnAssemblyBitForBit) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.2);
    for (int p : {1, 3}) {
        const FunctionSpace V(mesh, p);
        const std::vector<int> orders = {2, 0, 1, 5, 1};
        for (int threads : {1, 2}) {
            const std::vector<SparseMatrix> together = stiffness(V, orders, threads);
            ASSERT_EQ(together.size(), orders.size());
            for (std::size_t i = 0; i < orders.size(); ++i) {
                const SparseMatrix alone = stiffness(V, orders[i], 1);
                ASSERT_EQ(together[i].nonZeros(), alone.nonZeros());
                for (Eigen::Index k = 0; k < alone.nonZeros(); ++k) {
                    ASSERT_EQ(together[i].valuePtr()[k], alone.valuePtr()[k])
                        << "P" << p << " m=" << orders[i] << " threads " << threads;
                    ASSERT_EQ(together[i].innerIndexPtr()[k], alone.innerIndexPtr()[k]);
                }
            }
        }
    }
    EXPECT_THROW(stiffness(FunctionSpace(mesh, 2), std::vector<int>{1, -1}), std::invalid_argument);
}

// The stiffness is affine in m^2 (K_m = G + m^2 R): the second difference in m^2 vanishes, and
// R = (K_2 - K_1) / 3 is symmetric and positive semi-definite with a positive diagonal (its form
// int Psi v / r dr dz, R_aa = int N_a^2 / r).
TEST(AssemblyPaths, StiffnessIsAffineInMSquared) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.3);
    for (int p : {1, 3}) {
        const FunctionSpace V(mesh, p);
        const std::vector<SparseMatrix> K = stiffness(V, std::vector<int>{0, 1, 2, 3});
        const SparseMatrix R = (K[2] - K[1]) / 3.0;
        const Eigen::MatrixXd second = Eigen::MatrixXd(K[3] - K[0] - 9.0 * (K[1] - K[0]));
        // Differences of sums of the same terms: round-off of the largest entry.
        const double scale = Eigen::MatrixXd(K[3]).cwiseAbs().maxCoeff();
        EXPECT_LT(second.cwiseAbs().maxCoeff(), 1e-12 * scale) << "P" << p;
        const Eigen::MatrixXd Rd(R);
        EXPECT_LT((Rd - Rd.transpose()).cwiseAbs().maxCoeff(), 1e-14 * Rd.cwiseAbs().maxCoeff());
        const Eigen::VectorXd lambda =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Rd).eigenvalues();
        EXPECT_GT(lambda.minCoeff(), -1e-12 * lambda.maxCoeff()) << "P" << p;
        EXPECT_GT(Rd.diagonal().minCoeff(), 0.0) << "P" << p;
    }
}

// The rule of the inverse-radius term (10 points a direction within a few diameters of the axis,
// p + 4 beyond) against 16 points a direction on every element: on the flat cylinder (P5),
// the sphere (P4, curved wall) and the 45-degree cone (P3), the first five kappa of m = 1 and 2
// agree to 1e-12 relative, four digits below the 1e-8 that `--tol` runs reach, so the rule's
// error is never part of a reported error. (Its element entries are off by up to 1e-8 relative
// near the axis, where the modes, like r^m, carry little of the energy.)
TEST(InverseRadiusRule, EigenvaluesAreThoseOfASixteenPointRule) {
    struct Case {
        const char* name;
        mesh::BoundaryLoop loop;
        double fill, size;
        int order;
    };
    const Case cases[] = {{"cylinder", test::cylinder_loop(1.0, 2.0), 1.0, 0.12, 5},
                          {"sphere", test::sphere_loop(1.0), 0.4, 0.15, 4},
                          {"cone", test::cone45_loop(2.0), 1.0, 0.1, 3}};
    constexpr double rule_error = 1e-12;
    for (const Case& c : cases) {
        const FunctionSpace V(test::mesh_of(c.loop, c.fill, c.size), c.order);
        const SparseMatrix G = stiffness(V, 0), S = surface_mass(V);
        const SparseMatrix R16 = inverse_radius_mass(V, 16);
        EigenOptions eo;
        eo.modes = 5;
        double worst = 0;
        for (int m : {1, 2}) {
            const SparseMatrix fine = G + double(m * m) * R16;
            const EigenResult a =
                lowest_modes(stiffness(V, m), S, V.axis_dofs(), V.surface_dofs(), 1.0, eo);
            const EigenResult b = lowest_modes(fine, S, V.axis_dofs(), V.surface_dofs(), 1.0, eo);
            ASSERT_EQ(a.status, EigenStatus::converged) << a.message;
            ASSERT_EQ(b.status, EigenStatus::converged) << b.message;
            for (int k = 0; k < eo.modes; ++k)
                worst = std::max(worst, std::abs(a.kappa[k] - b.kappa[k]) / b.kappa[k]);
        }
        std::printf("%s P%d: largest kappa difference from the 16-point rule %.2e\n", c.name,
                    c.order, worst);
        EXPECT_LT(worst, rule_error) << c.name;
    }
    EXPECT_THROW(
        inverse_radius_mass(FunctionSpace(test::mesh_of(test::sphere_loop(1.0), 0.3, 0.3), 1), 17),
        std::invalid_argument);
}

// The column-by-column copy (order kept) against the general path (a permutation).
TEST(AssemblyPaths, RestrictionKeepingTheOrderMatchesTheGeneralOne) {
    const auto mesh = test::mesh_of(test::sphere_loop(1.0), 0.3, 0.2);
    const FunctionSpace V(mesh, 2);
    const SparseMatrix K = stiffness(V, 1);
    const int n = V.size();
    std::vector<int> kept(n, -1), reversed(n, -1);
    int count = 0;
    for (int i = 0; i < n; i += 3)
        kept[i] = count++; // every third dof, in order
    for (int i = 0; i < n; ++i)
        if (kept[i] >= 0)
            reversed[i] = count - 1 - kept[i];
    const SparseMatrix A = restrict_to(K, kept, count), B = restrict_to(K, reversed, count);
    ASSERT_EQ(A.nonZeros(), B.nonZeros());
    for (int i = 0; i < n; i += 3)
        for (int j = 0; j < n; j += 3) {
            const double expected = K.coeff(i, j);
            EXPECT_EQ(A.coeff(kept[i], kept[j]), expected);
            EXPECT_EQ(B.coeff(reversed[i], reversed[j]), expected);
        }
}
