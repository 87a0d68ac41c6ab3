// The propellant's mass and stiffness matrices in the vehicle's coordinates (exact potential
// flow) against the analog, the cylinder's closed forms, the sum rule, symmetry and
// definiteness, and changes of coordinates.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem_support.hpp"
#include "fem/propellant_matrices.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/cylinder_analog.hpp"

using namespace slosh;

namespace {
constexpr double rho = 1000.0, ax = 9.80665;

struct Solved {
    fem::PropellantMatrices P;
    fem::MechanicalAnalog analog;
};

Solved solve(const mesh::BoundaryLoop& loop, double h, int modes,
             const std::vector<fem::DeflectionShape>& shapes, fem::ProblemSettings s,
             double weight_reference_z = 0.0) {
    s.orders = {1};
    s.modes = modes;
    fem::SloshProblem p(loop, h, s);
    const auto [kappa, psi] = test::solved_modes(p);
    const fem::PropellantInput in{
        rho, ax, h, p.region().volume(), p.region().centroid_z(), weight_reference_z};
    return {fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, shapes, in),
            p.analog(rho, ax)};
}

fem::ProblemSettings uniform(int order, double size) {
    fem::ProblemSettings s;
    s.element_order = order;
    s.mesh.surface_size = size;
    s.mesh.global_size = size;
    s.mesh.grading = 0.0;
    return s;
}

double relative_asymmetry(const Eigen::MatrixXd& A) {
    return (A - A.transpose()).norm() / A.norm();
}
} // namespace

// Translation: chi = r exactly, so A_qq is the liquid mass; eliminating each slosh coordinate
// leaves the analog's slosh mass, and each slosh coordinate alone oscillates at omega^2 = a_x
// kappa.
TEST(PropellantMatrices, TranslationGivesTheMassTheSloshMassesAndTheFrequencies) {
    const double R = 1.0, h = 1.0;
    const auto S = solve(test::cylinder_loop(R, 3 * h), h, 5, {fem::rigid_translation()},
                         fem::preset("medium"));
    const auto& P = S.P;
    EXPECT_NEAR(P.A_qq(0, 0), S.analog.liquid_mass, 1e-10 * S.analog.liquid_mass);
    for (int n = 0; n < P.x_count(); ++n) {
        const double eliminated = P.A_qx(0, n) * P.A_qx(0, n) / P.A_xx(n, n);
        const double m_n = S.analog.modes[n].mass;
        EXPECT_NEAR(eliminated, m_n, 1e-10 * m_n) << "n=" << n + 1;
        // The closed form, within the medium preset's error of the first two modes.
        const double exact =
            verify::cylinder_slosh_mass_fraction(n + 1, R, h) * S.analog.liquid_mass;
        if (n < 2)
            EXPECT_NEAR(eliminated, exact, 1e-6 * exact) << "n=" << n + 1;
        EXPECT_NEAR(P.B_xx(n, n) / P.A_xx(n, n), ax * P.kappa[n], 1e-12 * ax * P.kappa[n]);
        // A_qx = rho X_n with psi_n = 1 at the contact line, |X_n| = |X| sqrt(s_n) with X of the
        // s-normalised mode and s_n = kappa A_xx / (rho pi).
        const double s_n = P.kappa[n] * P.A_xx(n, n) / (rho * M_PI);
        EXPECT_NEAR(std::abs(P.A_qx(0, n)), rho * std::abs(S.analog.modes[n].X) * std::sqrt(s_n),
                    1e-10 * std::abs(P.A_qx(0, n)));
    }
    // Translation does no work against the weight.
    EXPECT_EQ(P.B_g(0, 0), 0.0);
}

// The rigid-lid value is the impulsive value plus the modes' share, sum A_qx^2 / A_xx, over all
// modes (exact for the discrete problem with every mode): the truncated residual falls.
TEST(PropellantMatrices, RigidLidIsImpulsivePlusTheModesShare) {
    const double R = 1.0, h = 1.0;
    const std::vector<fem::DeflectionShape> shapes{fem::rigid_translation(),
                                                   fem::rigid_rotation(h / 2)};
    double previous[2] = {1e300, 1e300};
    for (int kept : {2, 5, 20}) {
        const auto S = solve(test::cylinder_loop(R, 3 * h), h, kept, shapes, fem::preset("medium"));
        const auto& P = S.P;
        for (int a = 0; a < 2; ++a) {
            double modal = 0;
            for (int n = 0; n < kept; ++n)
                modal += P.A_qx(a, n) * P.A_qx(a, n) / P.A_xx(n, n);
            const double residual = (P.A_qq(a, a) - P.A_qq_impulsive(a, a) - modal) / P.A_qq(a, a);
            std::printf(
                "%s, %2d modes: rigid lid %.10g, impulsive %.10g, modes %.10g, residual %.3e\n",
                P.shapes[a].name.c_str(), kept, P.A_qq(a, a), P.A_qq_impulsive(a, a), modal,
                residual);
            EXPECT_GT(residual, 0.0); // every missing mode adds a positive share
            EXPECT_LT(residual, previous[a]);
            previous[a] = residual;
            if (kept == 20)
                EXPECT_LT(residual, 1e-3);
        }
        // The impulsive pitch inertia about z_G is the analog's.
        EXPECT_NEAR(P.A_qq_impulsive(1, 1), S.analog.impulsive_pitch_inertia,
                    1e-10 * P.A_qq_impulsive(1, 1));
        EXPECT_NEAR(P.A_qq_impulsive(0, 0), S.analog.impulsive_mass,
                    1e-10 * P.A_qq_impulsive(0, 0));
    }
}

// The inertial lever arm of a slosh coordinate, A_qx(rotation about z_ref) / A_qx(translation),
// is the height of the pendulum hinge above z_ref, not the slosh-mass height: d_n counts the
// moment of the slosh mass's weight, the hinge sits L_n = 1/kappa_n above z_n (docs/theory.md).
TEST(PropellantMatrices, InertialLeverArmIsTheHingeHeight) {
    const double R = 1.0;
    for (double h : {0.5, 2.0}) {
        const double z_ref = 0.3 * h;
        const auto S =
            solve(test::cylinder_loop(R, 3 * h), h, 3,
                  {fem::rigid_translation(), fem::rigid_rotation(z_ref)}, fem::preset("medium"));
        for (int n = 0; n < 3; ++n) {
            const auto& m = S.analog.modes[n];
            const double arm = S.P.A_qx(1, n) / S.P.A_qx(0, n);
            EXPECT_NEAR(arm, (h - m.hinge_depth) - z_ref, 1e-8 * R) << "h=" << h << " n=" << n + 1;
            std::printf(
                "h/R = %.1f, n = %d: lever arm %.8f R, z_n - z_ref %.8f R, hinge - z_ref %.8f R\n",
                h, n + 1, arm, m.height - z_ref, h - m.hinge_depth - z_ref);
        }
    }
}

// Rigid-lid pitch inertia about the centre of mass against the closed form, at the element's
// rate: the energy converges like size^(2p) (the lid-wall corners, where the wall data's mixed
// derivatives disagree, add only a logarithm at p = 2).
TEST(PropellantMatrices, RigidLidPitchInertiaConvergesAtTheElementsRate) {
    const double R = 1.0;
    for (double depth : {0.5, 1.0, 2.0, 3.0}) {
        const double h = depth * R;
        const double exact = verify::cylinder_rigid_lid_pitch_inertia(R, h) * rho;
        for (int p : {1, 2}) {
            // Least-squares slope of log error against log size over three uniform meshes.
            const std::vector<double> sizes = {0.2, 0.1, 0.05};
            std::vector<double> err(3);
            for (int k = 0; k < 3; ++k) {
                const auto S = solve(test::cylinder_loop(R, 3 * h), h, 1,
                                     {fem::rigid_rotation(h / 2)}, uniform(p, sizes[k]));
                err[k] = std::abs(S.P.A_qq(0, 0) - exact) / exact;
            }
            const double order = test::fitted_rate(sizes, err);
            std::printf("h/R = %.1f, p = %d: rigid-lid I = %.10g kg m^2, errors %.2e %.2e %.2e, "
                        "fitted order %.2f\n",
                        depth, p, exact, err[0], err[1], err[2], order);
            // Within 0.6 of 2p: the corners where the wall data's mixed derivatives disagree add
            // a logarithm, and the meshes are unstructured.
            EXPECT_GT(order, 2 * p - 0.6) << "h/R=" << depth << " p=" << p;
            EXPECT_LT(err[2], p == 1 ? 2e-3 : 1e-6);
        }
    }
}

// Symmetric, A positive definite, B (without the weight) positive semi-definite, on a tank with
// a curved wall and every kind of shape.
TEST(PropellantMatrices, SymmetricAndDefinite) {
    const double R = 1.0, h = 0.6;
    std::vector<fem::DeflectionShape> shapes{fem::rigid_translation(), fem::rigid_rotation(0.0),
                                             fem::beam_end(false, -1.5, 4.0, "u_l"),
                                             fem::beam_end(true, -1.5, 4.0, "u_r")};
    for (auto& s : fem::hermite_element(-1.2, 1.2, "e1_"))
        shapes.push_back(s);
    shapes.push_back(
        fem::tabulated_shape("zeta_1", {-1.2, -0.4, 0.4, 1.2}, {0.0, 0.3, 0.8, 1.0}, {}));
    const auto S = solve(test::sphere_loop(R), h, 4, shapes, fem::preset("coarse"));
    const Eigen::MatrixXd A = S.P.A(), B = S.P.B(false);
    EXPECT_LT(relative_asymmetry(A), 1e-10);
    EXPECT_LT(relative_asymmetry(S.P.B_g), 1e-14);
    // The rigid-lid energy of any wall motion is positive; the Hermite shapes and the beam ends
    // span translation and rotation too, so A has null vectors up to round-off only in those
    // dependent combinations: check the independent rigid-body, Hermite and slosh block.
    std::vector<int> keep{4, 5, 6, 7, 8, 9, 10, 11, 12};
    Eigen::MatrixXd Ak(keep.size(), keep.size());
    for (std::size_t i = 0; i < keep.size(); ++i)
        for (std::size_t j = 0; j < keep.size(); ++j)
            Ak(i, j) = A(keep[i], keep[j]);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ea(Ak), eb(B);
    EXPECT_GT(ea.eigenvalues().minCoeff(), 0.0);
    EXPECT_GE(eb.eigenvalues().minCoeff(), -1e-12 * eb.eigenvalues().maxCoeff());
    // The full A is semi-definite (dependent shapes give zero, never negative, energy).
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ef(A);
    EXPECT_GE(ef.eigenvalues().minCoeff(), -1e-10 * ef.eigenvalues().maxCoeff());
}

// The physics does not depend on the rotation centre: rotation about z_2 is rotation about z_1
// plus (z_1 - z_2) translation, and the matrices transform as A' = T^T A T.
TEST(PropellantMatrices, InvariantUnderTheChoiceOfRotationCentre) {
    const double R = 1.0, h = 0.6, z1 = 0.1, z2 = -0.7;
    const auto a =
        solve(test::sphere_loop(R), h, 3, {fem::rigid_translation(), fem::rigid_rotation(z1)},
              fem::preset("coarse"), -0.5);
    const auto b =
        solve(test::sphere_loop(R), h, 3, {fem::rigid_translation(), fem::rigid_rotation(z2)},
              fem::preset("coarse"), -0.5);
    Eigen::Matrix2d T;
    T << 1, z1 - z2, 0, 1;
    const Eigen::MatrixXd Aq = T.transpose() * a.P.A_qq * T, Ax = T.transpose() * a.P.A_qx,
                          Bg = T.transpose() * a.P.B_g * T;
    EXPECT_LT((Aq - b.P.A_qq).norm(), 1e-10 * b.P.A_qq.norm());
    EXPECT_LT((Ax - b.P.A_qx).norm(), 1e-10 * b.P.A_qx.norm());
    EXPECT_LT((Bg - b.P.B_g).norm(), 1e-10 * b.P.B_g.norm());
}

// Hermite beam shapes on one element spanning the tank combine to translation (w1 = w2 = 1) and
// to rotation about z_ref (w_i = z_i - z_ref, theta_i = 1): the matrices follow exactly.
TEST(PropellantMatrices, HermiteShapesReproduceTranslationAndRotation) {
    const double R = 1.0, h = 0.6, z_ref = 0.2, zl = -1.5, zu = 1.3;
    std::vector<fem::DeflectionShape> shapes{fem::rigid_translation(), fem::rigid_rotation(z_ref)};
    for (auto& s : fem::hermite_element(zl, zu, "e_"))
        shapes.push_back(s);
    const auto S = solve(test::sphere_loop(R), h, 3, shapes, fem::preset("coarse"), -1.0);
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(4, 2);
    T.col(0) << 1, 0, 1, 0;
    T.col(1) << zl - z_ref, 1, zu - z_ref, 1;
    const Eigen::MatrixXd H = S.P.A_qq.block(2, 2, 4, 4), Hx = S.P.A_qx.block(2, 0, 4, 3);
    const Eigen::MatrixXd Hg = S.P.B_g.block(2, 2, 4, 4);
    EXPECT_LT((T.transpose() * H * T - S.P.A_qq.block(0, 0, 2, 2)).norm(), 1e-10 * H.norm());
    EXPECT_LT((T.transpose() * Hx - S.P.A_qx.block(0, 0, 2, 3)).norm(), 1e-10 * Hx.norm());
    EXPECT_LT((T.transpose() * Hg * T - S.P.B_g.block(0, 0, 2, 2)).norm(), 1e-10 * Hg.norm());
}

// The weight terms of a rigid rotation: the frozen liquid's weight about the axial reference,
// and the free-surface effect rho int_F x^2 dA (docs/theory.md).
TEST(PropellantMatrices, WeightTermsOfARigidRotation) {
    const double R = 1.0, h = 1.0, z0 = 0.2;
    const auto S =
        solve(test::cylinder_loop(R, 3 * h), h, 2,
              {fem::rigid_translation(), fem::rigid_rotation(0.7)}, fem::preset("coarse"), z0);
    const double M = rho * M_PI * R * R * h;
    const double expected = -ax * (M * (h / 2 - z0) + rho * M_PI * std::pow(R, 4) / 4);
    EXPECT_NEAR(S.P.B_g(1, 1), expected, 1e-10 * std::abs(expected));
    EXPECT_EQ(S.P.B_g(0, 1), 0.0);
}

// The tilt projections of fem::in_vehicle_frame, c_n = X_n / N_n: X_n c_n = X_n^2 / N_n is the
// slosh mass over rho kappa_n (the analog's m_n computed apart, to 1e-8), and over all modes the
// projections of the tilted plane eta = -x rebuild it (completeness of the surface modes):
// sum_n X_n^2 / N_n = int_F x^2 dA = pi R^4 / 4 for the flat cylinder, whose tail after N modes is
// the closed form sum_{n > N} 2 pi R^4 / (e_n^2 (e_n^2 - 1)) (e_n the roots of J_1'; the series
// sums to pi R^4 / 4). The partial sum's shortfall must equal that tail within the FEM's and
// the Bessel root's accuracy.
TEST(PropellantMatrices, TiltProjectionsRebuildTheTiltedSurface) {
    const double R = 1.0, h = 1.0;
    constexpr int modes = 6;
    const auto S = solve(test::cylinder_loop(R, 3 * h), h, modes, {fem::rigid_translation()},
                         fem::preset("medium"));
    const auto& P = S.P;
    ASSERT_EQ(P.tilt_projection.size(), static_cast<std::size_t>(modes));
    const double surface = std::numbers::pi * std::pow(R, 4) / 4;
    EXPECT_NEAR(P.surface_area_moment, surface, 1e-10 * surface);
    double partial = 0;
    for (int n = 0; n < modes; ++n) {
        const double share = P.surface_moment[n] * P.tilt_projection[n];
        EXPECT_NEAR(share * rho * P.kappa[n], S.analog.modes[n].mass, 1e-8 * S.analog.modes[n].mass)
            << "mode " << n + 1;
        partial += share;
    }
    // After tail_terms terms the rest is below 2 / (3 pi^3 tail_terms^3) R^4 = 3e-9 m^4 (the
    // terms fall like 2 pi / (pi n)^4), 3e-5 of the tail: inside the tolerance below.
    constexpr int tail_terms = 200;
    double tail = 0;
    for (int n = modes + 1; n <= tail_terms; ++n) {
        const double e = verify::bessel_derivative_root(1, n);
        tail += 2 * std::numbers::pi * std::pow(R, 4) / (e * e * (e * e - 1));
    }
    std::printf("sum of %d projections %.12g m^4, pi R^4/4 %.12g m^4: shortfall %.6e, closed-form "
                "tail %.6e m^4\n",
                modes, partial, surface, surface - partial, tail);
    // The medium-preset modes carry about 1e-7 relative error in their surface moments, 1e-3 of
    // the tail here (measured: 5e-5 of it).
    EXPECT_NEAR(surface - partial, tail, 1e-3 * tail);
}
