// Coupled vehicle modes: a rigid beam carrying one tank's analog against the rigid body's
// hand-written dense matrices, energy shares, invariance under the reference station, and FEM
// against analog in pure translation (where the two are the same model).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../support.hpp"
#include "fem/coupled_vehicle.hpp"
#include "fem/propellant_matrices.hpp"
#include "fem/slosh_problem.hpp"

using namespace slosh;

namespace {

// An analog with arbitrary (test-only, not physical data) masses, heights and springs.
fem::MechanicalAnalog synthetic_analog() {
    fem::MechanicalAnalog a;
    a.fixed_mass = 500.0;
    a.fixed_height = 1.0;
    a.fixed_inertia = 80.0;
    auto mode = [](int n, double mass, double height, double omega) {
        fem::SloshMass s{};
        s.n = n;
        s.mass = mass;
        s.height = height;
        s.omega = omega;
        s.spring = mass * omega * omega;
        return s;
    };
    a.modes = {mode(1, 300.0, 1.6, 4.0), mode(2, 40.0, 2.1, 9.0)};
    return a;
}

// A beam from 0 to 6 m in `elements` elements, uniform.
fem::BeamStructure beam(int elements, double mu, double EI) {
    fem::BeamStructure b;
    constexpr double length = 6.0;
    for (int i = 0; i <= elements; ++i)
        b.add_node(length * i / elements);
    for (int i = 0; i < elements; ++i)
        b.add_element(i, i + 1, mu, EI);
    return b;
}

double relative(double a, double b) {
    return std::abs(a - b) / std::abs(b);
}

} // namespace

// The beam held rigid (its coordinates restricted to the rigid motions y, phi about z_ref) with a
// tank's analog attached at offset 1.5 m: the matrices equal the rigid body's, written by hand
// (beam mass mu L, static moment, pitch inertia; m_0 at z_0 with I_0; slosh masses on springs
// k_n (u_n - y - (z_n - z_ref) phi)^2 / 2), and so do the elastic frequencies. The Hermite cubics
// represent the rigid motions exactly, so the only difference is round-off.
TEST(CoupledVehicle, RigidBeamWithAnAnalogEqualsTheRigidBodyClosedForm) {
    const double mu = 100.0, L = 6.0, offset = 1.5, z_ref = 2.2;
    const auto a = synthetic_analog();
    fem::CoupledVehicle v(beam(3, mu, 1.0)); // EI is irrelevant: the beam is held rigid
    const int t = v.add_tank("tank");
    v.attach_analog(t, 0, offset, a);
    const int nb = v.structure().dof_count(), nx = static_cast<int>(a.modes.size());
    ASSERT_EQ(v.size(), nb + nx);
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(v.size(), 2 + nx);
    T.block(0, 0, nb, 2) = v.structure().rigid_modes(z_ref);
    for (int n = 0; n < nx; ++n)
        T(nb + n, 2 + n) = 1;
    const Eigen::MatrixXd Mr = T.transpose() * v.mass() * T, Kr = T.transpose() * v.stiffness() * T;

    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 + nx, 2 + nx), K = M;
    const double z0 = a.fixed_height + offset - z_ref, zl = -z_ref, zu = L - z_ref;
    M(0, 0) = mu * L + a.fixed_mass;
    M(0, 1) = M(1, 0) = mu * (zu * zu - zl * zl) / 2 + a.fixed_mass * z0;
    M(1, 1) = mu * (zu * zu * zu - zl * zl * zl) / 3 + a.fixed_mass * z0 * z0 + a.fixed_inertia;
    Eigen::MatrixXd rigid = Eigen::MatrixXd::Zero(2 + nx, 2);
    rigid(0, 0) = rigid(1, 1) = 1;
    for (int n = 0; n < nx; ++n) {
        const auto& s = a.modes[n];
        M(2 + n, 2 + n) = s.mass;
        Eigen::VectorXd c = Eigen::VectorXd::Zero(2 + nx);
        c(0) = -1;
        c(1) = -(s.height + offset - z_ref);
        c(2 + n) = 1;
        K += s.spring * c * c.transpose();
        rigid(2 + n, 0) = 1;
        rigid(2 + n, 1) = s.height + offset - z_ref;
    }
    constexpr double roundoff = 1e-12; // sums of a few products of O(1e3) numbers
    EXPECT_LT((Mr - M).norm(), roundoff * M.norm());
    EXPECT_LT((Kr - K).norm(), roundoff * K.norm());
    const auto closed = fem::elastic_modes(M, K, rigid);
    const auto reduced = fem::elastic_modes(Mr, Kr, rigid);
    ASSERT_EQ(closed.omega2.size(), nx);
    for (int n = 0; n < nx; ++n) {
        EXPECT_LT(relative(reduced.omega2(n), closed.omega2(n)), 1e-8) << "mode " << n + 1;
        // Not a trivial check: the body recoils, so the frequencies differ from the slosh
        // masses' own sqrt(k_n / m_n).
        EXPECT_GT(std::abs(std::sqrt(closed.omega2(n)) - a.modes[n].omega), 1e-3);
    }
}

// Energy shares sum to 1 per mode (potential energy is additive over structure and tanks), lie
// in [0, 1], and the frequencies do not depend on the reference station of the rigid rotation.
TEST(CoupledVehicle, EnergySharesSumToOneAndTheReferenceStationDoesNotMatter) {
    fem::CoupledVehicle v(beam(12, 100.0, 5e4)); // first bending near the second slosh modes
    const int t1 = v.add_tank("lower"), t2 = v.add_tank("upper");
    v.attach_analog(t1, 0, 0.5, synthetic_analog());
    v.attach_analog(t2, 0, 3.0, synthetic_analog());
    v.attach_rigid(0, 5.5, 200.0, 10.0);
    const auto a = v.modes(0.0, 8), b = v.modes(4.7, 8);
    ASSERT_EQ(a.size(), 8u);
    constexpr double roundoff = 1e-10; // dense eigensolver, relative
    bool mixed = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        double sum = a[k].structure_share;
        for (double s : a[k].tank_shares) {
            sum += s;
            EXPECT_GE(s, -roundoff);
            EXPECT_LE(s, 1 + roundoff);
        }
        EXPECT_NEAR(sum, 1.0, roundoff) << "mode " << k + 1;
        EXPECT_LT(relative(b[k].omega2, a[k].omega2), roundoff) << "mode " << k + 1;
        EXPECT_LT(relative(b[k].generalized_mass, a[k].generalized_mass), 1e-8);
        mixed = mixed || (a[k].structure_share > 0.1 && a[k].structure_share < 0.9);
        std::printf("mode %zu: %.6g rad/s, structure share %.4f\n", k + 1, std::sqrt(a[k].omega2),
                    a[k].structure_share);
    }
    EXPECT_TRUE(mixed) << "the vehicle was meant to mix slosh and bending";
}

// In pure translation the FEM matrices (inertial coupling A_qx) and the analog (spring coupling)
// are the same model: u_n = y + (A_xx/A_qx) xi_n turns one into the other exactly when
// m_n = A_qx^2 / A_xx and m_0 = M - sum m_n. So a tank on a body that can only translate has the
// same coupled frequencies in both representations, to the agreement of m_n from the two
// formulas (the propellant-matrix tests hold it to 1e-9 relative: same modes, same integrals).
TEST(CoupledVehicle, FemAndAnalogAgreeInPureTranslation) {
    constexpr double rho = 1000.0, ax = 9.80665, h = 1.0, body = 2000.0;
    fem::ProblemSettings s = fem::preset("coarse");
    s.orders = {1};
    s.modes = 3;
    fem::SloshProblem p(test::cylinder_loop(1.0, 2.0), h, s);
    p.setup();
    p.solve();
    std::vector<double> kappa;
    std::vector<const Eigen::VectorXd*> psi;
    for (const auto& m : p.modes())
        kappa.push_back(m.kappa), psi.push_back(&m.psi);
    const fem::PropellantInput in{rho, ax, h, p.region().volume(), p.region().centroid_z(), 0.0};
    const auto P = fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi,
                                            {fem::rigid_translation()}, in);
    const auto analog = p.analog(rho, ax);
    // Body (structure) translation y, then the slosh coordinates.
    auto frequencies = [&](bool fem_liquid) {
        const int n = 1 + P.x_count();
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = M, R = Eigen::MatrixXd::Zero(n, 1);
        M(0, 0) = body;
        R(0, 0) = 1;
        if (fem_liquid) {
            M(0, 0) += P.A_qq(0, 0);
            M.block(0, 1, 1, P.x_count()) = P.A_qx;
            M.block(1, 0, P.x_count(), 1) = P.A_qx.transpose();
            M.bottomRightCorner(P.x_count(), P.x_count()) = P.A_xx;
            K.bottomRightCorner(P.x_count(), P.x_count()) = P.B_xx;
        } else {
            M(0, 0) += analog.fixed_mass;
            for (int k = 0; k < P.x_count(); ++k) {
                M(1 + k, 1 + k) = analog.modes[k].mass;
                Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
                c(0) = -1;
                c(1 + k) = 1;
                K += analog.modes[k].spring * c * c.transpose();
                R(1 + k, 0) = 1;
            }
        }
        return fem::elastic_modes(M, K, R).omega2;
    };
    const Eigen::VectorXd f = frequencies(true), g = frequencies(false);
    for (int k = 0; k < P.x_count(); ++k) {
        EXPECT_LT(relative(f(k), g(k)), 1e-8) << "mode " << k + 1;
        // The body recoils: above the tank-fixed slosh frequency a_x kappa_n.
        EXPECT_GT(f(k), ax * kappa[k]);
    }
}

// The same through the vehicle assembly: a cylinder tank spanning two elements of a beam,
// attached as FEM matrices (the global Hermite shapes of the span) and as its analog, the beam
// held to rigid translation. The w shapes of the span sum to 1 over the liquid (partition of
// unity), so both reduce to the translation model above and agree to 1e-8.
TEST(CoupledVehicle, SpanShapesInTranslationGiveTheAnalogFrequencies) {
    constexpr double rho = 1000.0, ax = 9.80665, h = 2.0, offset = 1.0;
    fem::ProblemSettings s = fem::preset("coarse");
    s.orders = {1};
    s.modes = 3;
    fem::SloshProblem p(test::cylinder_loop(1.0, 3.0), h, s);
    p.setup();
    p.solve();
    std::vector<double> kappa;
    std::vector<const Eigen::VectorXd*> psi;
    for (const auto& m : p.modes())
        kappa.push_back(m.kappa), psi.push_back(&m.psi);
    const fem::PropellantInput in{rho, ax, h, p.region().volume(), p.region().centroid_z(), 0.0};
    auto translation_frequencies = [&](bool fem_liquid) {
        fem::CoupledVehicle v(beam(6, 50.0, 1.0)); // 1 m elements; EI irrelevant (held rigid)
        const int t = v.add_tank("tank");
        if (fem_liquid) {
            const auto span = v.span(0, offset, offset + h, offset);
            EXPECT_EQ(span.dofs.size(),
                      6u); // nodes 1..3: the liquid (z 1 m to 3 m) spans two elements
            const auto P =
                fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, span.shapes, in);
            v.attach_matrices(t, span, P.A_qq, P.A_qx, P.A_xx, P.B_xx);
        } else {
            v.attach_analog(t, 0, offset, p.analog(rho, ax));
        }
        const int nb = v.structure().dof_count(), nx = v.size() - nb;
        Eigen::MatrixXd T = Eigen::MatrixXd::Zero(v.size(), 1 + nx);
        T.block(0, 0, nb, 1) = v.structure().rigid_modes(0).col(0);
        for (int n = 0; n < nx; ++n)
            T(nb + n, 1 + n) = 1;
        Eigen::MatrixXd R = v.rigid_modes(0).col(0);
        Eigen::MatrixXd Rr = T.transpose() * R; // the reduced rigid translation
        Rr(0, 0) = 1;
        return fem::elastic_modes(T.transpose() * v.mass() * T, T.transpose() * v.stiffness() * T,
                                  Rr)
            .omega2;
    };
    const Eigen::VectorXd f = translation_frequencies(true), g = translation_frequencies(false);
    ASSERT_EQ(f.size(), 3);
    ASSERT_EQ(g.size(), 3);
    for (int k = 0; k < 3; ++k)
        EXPECT_LT(relative(f(k), g(k)), 1e-8) << "mode " << k + 1;
}
