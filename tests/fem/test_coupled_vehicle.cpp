// Coupled vehicle modes: a rigid beam carrying one tank's analog against the rigid body's
// hand-written dense matrices, energy shares, invariance under the reference station, and FEM
// against analog in pure translation (where the two are the same model).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "../docs_text.hpp"
#include "fem/coupled_vehicle.hpp"
#include "fem/propellant_matrices.hpp"
#include "fem/slosh_problem.hpp"
#include "fem_support.hpp"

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
    return test::uniform_beam(elements, 6.0, mu, EI);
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
    const auto [kappa, psi] = test::solved_modes(p);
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
    const auto [kappa, psi] = test::solved_modes(p);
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

// A short tank on a stiff free-free beam (acceptance item of issue 15): a flat cylinder, R = 1 m,
// h/R = 0.75, 3 slosh modes, its liquid (2.4 t) over 0.75 m of a 6 m beam (2.4 t), bending far
// above slosh. Three representations: FEM matrices, the program's analog (z_n = h - d_n), and the
// analog rebuilt at the FEM's inertial lever arms (m_n = A_qx(t)^2 / A_xx at the height
// l_n = A_qx(r) / A_qx(t), m_0, z_0 and I_0 closing the span's rigid-lid A_qq).
//
// Truncation bound: none is needed between FEM and analog. Both keep the same N modes and both
// hold the missing modes' mass rigidly (FEM: in the rigid-lid A_qq; analog: in m_0 = M - sum m_n),
// so in translation they are one model for every N (FemAndAnalogAgreeInPureTranslation); the
// missing slosh mass fraction (printed) bounds the error of either against the untruncated
// liquid, not their difference. What separates them is the pitch convention: the analog's d_n
// counts the moment of the slosh mass's weight, which this vehicle model does not carry (no B_g),
// so its springs act at z_n instead of the inertial lever arm, which is the pendulum hinge
// z_n + L_n (asserted). With the
// lever arm corrected the only difference left is the beam's flexibility, which perturbs a
// slosh-dominated omega^2 by at most its ratio to the first bending omega^2 (the structure's
// static response to the slosh force; a first-order bound, asserted as is: (omega/omega_b1)^2
// is 4e-7 here while the measured differences are below 1e-7). Measured and printed, not
// asserted: the program's analog differs from FEM by 6.3e-3 (mode 1), 4.6e-5 and 1.9e-5, and
// both analogs' first bending frequency by 5.5 % (the point masses m_0, m_n against the liquid
// distributed over the span's Hermite shapes).
TEST(CoupledVehicle, ShortTankOnAStiffBeamFemAndAnalogAgreeOnceTheLeverArmIsInertial) {
    constexpr double rho = 1000.0, ax = 9.80665, R = 1.0, h = 0.75, offset = 2.6, z_ref = 3.0;
    constexpr int slosh_modes = 3;
    constexpr double hinge_roundoff = 1e-10; // m
    fem::SloshProblem p(test::cylinder_loop(R, 1.5), h, test::m1_settings("coarse", slosh_modes));
    const auto [kappa, psi] = test::solved_modes(p);
    const double zg = p.region().centroid_z();
    const fem::PropellantInput in{rho, ax, h, p.region().volume(), zg, zg};
    const auto analog = p.analog(rho, ax);
    fem::MechanicalAnalog inertial = analog;
    enum Kind { fem_liquid, program_analog, inertial_analog };
    auto run = [&](Kind kind) {
        fem::CoupledVehicle v(beam(12, 400.0, 1e11));
        const int t = v.add_tank("tank");
        if (kind == fem_liquid) {
            const auto span = v.span(0, offset, offset + h, offset);
            const auto P =
                fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, span.shapes, in);
            v.attach_matrices(t, span, P.A_qq, P.A_qx, P.A_xx, P.B_xx);
            // The span's matrices in the rigid translation and rotation about z = 0 (vehicle).
            const Eigen::MatrixXd all = v.structure().rigid_modes(0.0);
            Eigen::MatrixXd rigid(span.dofs.size(), 2);
            for (std::size_t a = 0; a < span.dofs.size(); ++a)
                rigid.row(static_cast<Eigen::Index>(a)) = all.row(span.dofs[a]);
            const Eigen::MatrixXd Aqq = rigid.transpose() * P.A_qq * rigid;
            const Eigen::MatrixXd Aqx = rigid.transpose() * P.A_qx;
            double sum_m = 0, sum_ml = 0, sum_mll = 0;
            for (int n = 0; n < P.x_count(); ++n) {
                auto& m = inertial.modes[n];
                m.mass = Aqx(0, n) * Aqx(0, n) / P.A_xx(n, n);
                const double lever = Aqx(1, n) / Aqx(0, n);
                // Same slosh masses as the analog's (translation: one model).
                EXPECT_LT(relative(m.mass, analog.modes[n].mass), 1e-9) << "mode " << n + 1;
                const double hinge = analog.modes[n].height + offset + 1 / kappa[n];
                // The inertial lever arm is the pendulum hinge h - d_n + L_n: an identity of the
                // discrete modes as well (measured to round-off, 4e-15 m), asserted well above it.
                EXPECT_NEAR(lever, hinge, hinge_roundoff) << "mode " << n + 1;
                std::printf("mode %d: m_n %.6g kg; analog z_n %.6g m, inertial lever %.6g m, "
                            "pendulum hinge z_n + 1/kappa_n %.6g m\n",
                            n + 1, m.mass, analog.modes[n].height + offset, lever,
                            analog.modes[n].height + offset + 1 / kappa[n]);
                m.height = lever - offset;
                m.spring = m.mass * ax * kappa[n];
                sum_m += m.mass, sum_ml += m.mass * lever, sum_mll += m.mass * lever * lever;
            }
            inertial.fixed_mass = Aqq(0, 0) - sum_m;
            const double z0 = (Aqq(0, 1) - sum_ml) / inertial.fixed_mass;
            inertial.fixed_height = z0 - offset;
            inertial.fixed_inertia = Aqq(1, 1) - sum_mll - inertial.fixed_mass * z0 * z0;
            std::printf("fixed mass %.6g kg at %.6g m (analog %.6g m), I_0 %.6g kg m^2 (analog "
                        "%.6g kg m^2)\n",
                        inertial.fixed_mass, z0, analog.fixed_height + offset,
                        inertial.fixed_inertia, analog.fixed_inertia);
        } else {
            v.attach_analog(t, 0, offset, kind == program_analog ? analog : inertial);
        }
        return v.modes(z_ref, slosh_modes + 2);
    };
    const auto f = run(fem_liquid), a = run(program_analog), q = run(inertial_analog);

    std::printf("missing slosh mass fraction (M - m_imp - sum m_n) / M = %.3e (%d modes kept)\n",
                analog.sum_rule_residual / analog.liquid_mass, slosh_modes);
    ASSERT_EQ(f.size(), static_cast<std::size_t>(slosh_modes + 2));
    const double first_bending = f[slosh_modes].omega2;
    EXPECT_GT(f[slosh_modes].structure_share, 0.99); // the slosh modes come first
    for (std::size_t k = 0; k < f.size(); ++k) {
        std::printf("mode %zu: fem %.9g Hz, analog %.9g Hz (%.3e), inertial-lever analog %.9g Hz "
                    "(%.3e), structure share %.4f\n",
                    k + 1, f[k].frequency, a[k].frequency, relative(a[k].frequency, f[k].frequency),
                    q[k].frequency, relative(q[k].frequency, f[k].frequency), f[k].structure_share);
        if (k < static_cast<std::size_t>(slosh_modes)) {
            EXPECT_LT(f[k].structure_share, 1e-3) << "mode " << k + 1; // slosh-dominated
            const double flexibility = f[k].omega2 / first_bending;
            EXPECT_LT(relative(q[k].omega2, f[k].omega2), flexibility) << "mode " << k + 1;
        }
    }
    // The user guide ("slosh vehicle", why the representations differ) quotes these two.
    test::expect_in_guide(
        "Mixing the frames (the FEM in space, the analog at z_n) would move that first slosh "
        "frequency by " +
        test::guide_number("%.2f", 100 * relative(a[0].frequency, f[0].frequency)) + " %.");
    test::expect_in_guide("on that beam the first bending frequency differs by " +
                          test::guide_number("%.1f", 100 * relative(a[slosh_modes].frequency,
                                                                    f[slosh_modes].frequency)) +
                          " %.");
}

// A fine stiff beam under a low slosh frequency: the lowest omega^2 (20 (rad/s)^2) is 7e-15 of
// the largest (3e15 (rad/s)^2 at 100 elements of 6 cm), below the old ratio test of the
// mechanism check (1e-13, which refused the 200-element benchmark vehicle). The modes are found
// and equal those of 25 elements (whose own discretization error, against 12 elements, is 5e-9)
// within the dense solver's round-off bound eps omega_max^2 / omega^2 (Weyl's bound for a
// backward-stable solution of the assembled K and M, 3e-2 and 7e-3 here; the former solver of
// K and M measured 1e-5 and 9e-7; the deformation coordinates 8e-11 and 1.2e-10, the 25-element
// discretisation error).
TEST(CoupledVehicle, LowSloshOnAFineStiffBeamIsNotAMechanism) {
    auto all_modes = [](int elements) {
        fem::CoupledVehicle v(beam(elements, 100.0, 1e9));
        const int t = v.add_tank("tank");
        v.attach_analog(t, 0, 1.5, synthetic_analog());
        return v.modes(0.0);
    };
    const auto fine = all_modes(100), coarse = all_modes(25);
    const double largest = fine.back().omega2;
    ASSERT_LT(fine[0].omega2, 1e-13 * largest); // the case the old check refused
    for (int k = 0; k < 2; ++k) {
        const double bound = std::numeric_limits<double>::epsilon() * largest / fine[k].omega2;
        std::printf("mode %d: omega^2 %.12g (rad/s)^2 at 100 elements, %.12g at 25; difference "
                    "%.2e, round-off bound %.2e\n",
                    k + 1, fine[k].omega2, coarse[k].omega2,
                    relative(fine[k].omega2, coarse[k].omega2), bound);
        EXPECT_LT(relative(fine[k].omega2, coarse[k].omega2), bound) << "mode " << k + 1;
    }
}

// The same short tank with the acceleration turning with the vehicle (the free surface restores
// to the plane normal to the beam, fem::in_vehicle_frame): the program's own analog (slosh masses
// at z_n = h - d_n on springs, m_0 at z_0 with I_0 from the whole series) is then the same model
// as the FEM up to the truncation: the FEM keeps N modes and carries the rest with a lid fixed in
// space, the analog's m_0, z_0 and I_0 count every mode. So the difference must fall below the
// missing slosh-mass fraction for every N and vanish faster than it (fitted exponent > 1;
// measured: 1e-4 to 1e-6 in omega_1^2 for N = 1..8, exponent 1.59). The space-frame FEM of the
// test above fails the first claim (1.3e-2 in omega_1^2 at N = 3, missing fraction 4.3e-3); in
// the space frame the program's analog with its springs moved to the pendulum hinges
// z_n + 1/kappa_n (and its own m_0, z_0, I_0) meets it below the missing fraction too.
TEST(CoupledVehicle, InEitherFrameTheProgramsAnalogMeetsTheFemWithinItsTruncation) {
    constexpr double rho = 1000.0, ax = 9.80665, R = 1.0, h = 0.75, offset = 2.6, z_ref = 3.0;
    std::vector<double> missing_fraction, first_difference;
    double last = INFINITY;
    for (int N : {1, 2, 3, 4, 6, 8}) {
        fem::SloshProblem p(test::cylinder_loop(R, 1.5), h, test::m1_settings("coarse", N));
        const auto [kappa, psi] = test::solved_modes(p);
        const double zg = p.region().centroid_z();
        const fem::PropellantInput in{rho, ax, h, p.region().volume(), zg, zg};
        const auto analog = p.analog(rho, ax);
        fem::CoupledVehicle liquid(beam(12, 400.0, 1e11)), springs(beam(12, 400.0, 1e11));
        fem::CoupledVehicle space_liquid(beam(12, 400.0, 1e11)), hinges(beam(12, 400.0, 1e11));
        const auto span = liquid.span(0, offset, offset + h, offset);
        const auto P =
            fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, span.shapes, in);
        const auto V = fem::in_vehicle_frame(P, h);
        liquid.attach_matrices(liquid.add_tank("tank"), span, V.A_qq, V.A_qx, V.A_xx, V.B_xx);
        springs.attach_analog(springs.add_tank("tank"), 0, offset, analog);
        // In space (slosh vehicle --frame space): the same analog with its springs at the
        // pendulum hinges, against the FEM's elevations from the horizontal.
        space_liquid.attach_matrices(space_liquid.add_tank("tank"), span, P.A_qq, P.A_qx, P.A_xx,
                                     P.B_xx);
        fem::MechanicalAnalog at_hinges = analog;
        for (auto& m : at_hinges.modes)
            m.height += m.pendulum_length;
        hinges.attach_analog(hinges.add_tank("tank"), 0, offset, at_hinges);
        const auto f = liquid.modes(z_ref, N), a = springs.modes(z_ref, N);
        const auto fs = space_liquid.modes(z_ref, N), as = hinges.modes(z_ref, N);
        const double missing = analog.sum_rule_residual / analog.liquid_mass;
        std::printf("N = %d, missing slosh-mass fraction %.3e; relative omega^2 differences, "
                    "vehicle frame (space frame):",
                    N, missing);
        for (int k = 0; k < N; ++k) {
            const double d = relative(a[k].omega2, f[k].omega2);
            const double ds = relative(as[k].omega2, fs[k].omega2);
            std::printf(" %.3e (%.3e)", d, ds);
            EXPECT_LT(d, missing) << "N = " << N << ", mode " << k + 1;
            EXPECT_LT(ds, missing) << "space frame, N = " << N << ", mode " << k + 1;
            EXPECT_LT(f[k].structure_share, 1e-3) << "slosh-dominated mode " << k + 1;
        }
        std::printf("\n");
        const double d1 = relative(a[0].omega2, f[0].omega2);
        EXPECT_LT(d1, last) << "N = " << N;
        last = d1;
        missing_fraction.push_back(missing);
        first_difference.push_back(d1);
    }
    // The user guide quotes N = 3 and N = 8 (the third and last of the counts above).
    constexpr std::size_t three = 2, eight = 5;
    test::expect_in_guide("their slosh frequencies (omega^2) differ by " +
                          test::guide_number("%.1e", first_difference[three]) +
                          " with three modes kept and " +
                          test::guide_number("%.1e", first_difference[eight]) +
                          " with eight, below the missing slosh-mass fraction (" +
                          test::guide_number("%.1e", missing_fraction[three]) + ", " +
                          test::guide_number("%.1e", missing_fraction[eight]) + ")");
    const double exponent = test::fitted_rate(missing_fraction, first_difference);
    std::printf("first mode: difference ~ (missing fraction)^%.3f\n", exponent);
    EXPECT_GT(exponent, 1.0);
}

// Refinement does not cost accuracy (issue: the review's 1e-4 at 400 elements, a false
// mechanism at 700, 8 % at 2 x 1000): one beam (10 m, a vehicle's mass and bending stiffness)
// with one tank's analog, its first mode (slosh, the beam barely bending, so the beam's own
// discretisation error on it is far below 1e-8 from 50 elements on) the same to 1e-8 relative
// from 50 to 1000 elements, its structure share never negative. The assembled stiffness in nodal
// coordinates loses that accuracy as machine epsilon times the element count to the fourth power.
TEST(CoupledVehicle, FirstModeOfAFinelyDividedBeamIsConstantUnderRefinement) {
    constexpr double length = 10.0, mu = 3000.0, EI = 1.6e11, offset = 3.0;
    constexpr double constant = 1e-8; // the acceptance tolerance of the issue
    double first = 0;
    for (int elements : {50, 200, 400, 700, 1000}) {
        fem::CoupledVehicle v(test::uniform_beam(elements, length, mu, EI));
        v.attach_analog(v.add_tank("tank"), 0, offset, synthetic_analog());
        const auto m = v.modes(0.0, 2);
        ASSERT_EQ(m.size(), 2u);
        if (elements == 50)
            first = m[0].omega2;
        EXPECT_LT(relative(m[0].omega2, first), constant) << elements << " elements";
        EXPECT_GE(m[0].structure_share, 0.0) << elements << " elements";
        std::printf("%4d elements: omega^2 %.15g (rad/s)^2, structure share %.3g\n", elements,
                    m[0].omega2, m[0].structure_share);
    }
    // The user guide ("slosh vehicle", elements) states this test's claim.
    test::expect_in_guide("keeps its first mode to " + test::guide_number("%.0e", constant) +
                          " from 50 to 1000 elements");
}

// Whatever rides on a shear-deformable beam between its nodes moves with the section there: a
// static Timoshenko field (shear strain gamma constant, EI theta'' = -kGA gamma, uniform EI and
// kGA), which every element represents exactly, is reproduced at any height by interpolation()
// (w and the section rotation theta) and by the span's deflection shapes (W, Theta), on uneven
// elements with phi from 0.3 to 30. The Hermite slope W' is not the rotation there: it misses
// theta by the order of gamma at any element length (asserted below as a test that can fail).
TEST(CoupledVehicle, AttachmentsBetweenNodesMoveWithTheShearedSection) {
    const double EI = 2.0, kGA = 50.0, gamma = 0.3, a0 = 0.2, a1 = -0.4;
    auto theta = [&](double z) { return a0 + a1 * z - kGA * gamma / (2 * EI) * z * z; };
    auto w = [&](double z) {
        return 0.1 + (a0 + gamma) * z + a1 * z * z / 2 - kGA * gamma / (6 * EI) * z * z * z;
    };
    const std::vector<double> z = {0.0, 0.05, 0.3, 0.4, 1.0, 1.1};
    fem::BeamStructure b;
    for (double h : z)
        b.add_node(h);
    for (std::size_t i = 0; i + 1 < z.size(); ++i)
        b.add_element(static_cast<int>(i), static_cast<int>(i + 1), 1.0, EI, 0.0, kGA);
    Eigen::VectorXd q(b.dof_count());
    for (int i = 0; i < b.node_count(); ++i) {
        q(fem::BeamStructure::w_dof(i)) = w(z[i]);
        q(fem::BeamStructure::theta_dof(i)) = theta(z[i]);
    }
    const fem::CoupledVehicle v(b);
    const double offset = 0.25; // tank heights: vehicle heights minus the offset
    const fem::BeamSpan span = v.span(0, 0.02, 1.05, offset);
    constexpr double roundoff = 1e-13; // of the field's values (order one), sums of a few terms
    double hermite_miss = 0;
    for (int k = 0; k <= 110; ++k) {
        const double h = 0.01 * k;
        Eigen::RowVectorXd N, dN;
        v.interpolation(0, h, N, dN);
        EXPECT_NEAR(N.dot(q), w(h), roundoff) << "w at z " << h;
        EXPECT_NEAR(dN.dot(q), theta(h), roundoff) << "theta at z " << h;
        if (h > 0.02 && h < 1.05) {
            double W = 0, Theta = 0;
            for (std::size_t a = 0; a < span.dofs.size(); ++a) {
                W += span.shapes[a].W(h - offset) * q(span.dofs[a]);
                Theta += span.shapes[a].Theta(h - offset) * q(span.dofs[a]);
            }
            EXPECT_NEAR(W, w(h), roundoff) << "span W at z " << h;
            EXPECT_NEAR(Theta, theta(h), roundoff) << "span Theta at z " << h;
        }
        // The Hermite cubic's slope through the same nodal values, for contrast.
        const auto e = std::upper_bound(z.begin(), z.end() - 1, h) - z.begin() - 1;
        const auto c = static_cast<std::size_t>(std::max<std::ptrdiff_t>(e, 0));
        const double L = z[c + 1] - z[c], s = (h - z[c]) / L;
        const double slope = (6 * s * s - 6 * s) / L * (w(z[c]) - w(z[c + 1])) +
                             (3 * s * s - 4 * s + 1) * theta(z[c]) +
                             (3 * s * s - 2 * s) * theta(z[c + 1]);
        hermite_miss = std::max(hermite_miss, std::abs(slope - theta(h)));
    }
    EXPECT_GT(hermite_miss, 0.5 * gamma) << "the Hermite slope is the section rotation";
}

// A uniform free-free Timoshenko beam (r/L = 0.05, k = 5/6, nu = 0.3, as the BeamStructure test)
// in the vehicle's own solver (deformation coordinates) from 2 to 256 elements, its mass either
// on the elements or carried by 1,024 attached points (four Gauss points on each of 256 equal
// slices, each a mass mu dz with pitch inertia j dz), against the roots of its frequency
// equation (test::timoshenko_root). The points hold the element's consistent mass exactly when
// they move with the element's shapes (the products are of degree 6, the rule exact to 7, and
// each slice lies within one element at every refinement), so the two agree to the solver's
// round-off (1e-10 allowed: the dense solve's eps times the spread of its eigenvalues, measured
// 8e-14). Both converge from above (Rayleigh-Ritz, consistent mass), monotonically at order 2
// (phi grows like 1/h^2, the fine element is the linear shear element; asserted within 0.05 on
// the pairs from 16 to 256 elements, measured 1.99 to 2.00), and the Richardson extrapolation of
// 128 and 256 elements at that order meets the exact root to 1e-7 (its remainder is of order
// h^4, measured 3e-11 to 4e-9). With the Hermite slope as the points' rotation (before the
// fix) their pitch inertia saw the shear strain at any element count: the first mode stalled
// 7.35e-3 below the root from 64 elements on, and points and elements differed by up to 28 %
// in omega^2.
TEST(CoupledVehicle, TimoshenkoBeamWithItsMassOnPointsConvergesToItsFrequencyEquation) {
    const double L = 1.0, mu = 1.0, EI = 1.0, r = 0.05;
    const double j = mu * r * r, kGA = EI * (5.0 / 6.0) / (2.6 * r * r);
    constexpr int modes = 3, slices = 256;
    constexpr double agreement = 1e-10, theoretical_order = 2, order_tolerance = 0.05;
    constexpr double extrapolation_tolerance = 1e-7;
    const fem::LineRule g = fem::gauss_legendre(4);
    std::vector<fem::CoupledVehicle::PointMass> points;
    for (int i = 0; i < slices; ++i)
        for (std::size_t k = 0; k < g.x.size(); ++k) {
            const double dz = g.w[k] * L / slices;
            points.push_back({L * (i + g.x[k]) / slices, mu * dz, j * dz});
        }
    const std::vector<int> refinements = {2, 4, 8, 16, 32, 64, 128, 256};
    std::vector<Eigen::VectorXd> omega;
    double largest_difference = 0;
    for (int n : refinements) {
        const fem::CoupledVehicle on_elements(test::uniform_timoshenko(n, L, mu, EI, j, kGA));
        fem::CoupledVehicle on_points(test::uniform_timoshenko(n, L, 0.0, EI, 0.0, kGA));
        on_points.attach_masses(0, points);
        const auto a = on_elements.modes(0.0, modes), b = on_points.modes(0.0, modes);
        ASSERT_EQ(a.size(), static_cast<std::size_t>(modes));
        ASSERT_EQ(b.size(), static_cast<std::size_t>(modes));
        Eigen::VectorXd w(modes);
        for (int k = 0; k < modes; ++k) {
            const double difference = relative(b[k].omega2, a[k].omega2);
            EXPECT_LT(difference, agreement) << n << " elements, mode " << k + 1;
            largest_difference = std::max(largest_difference, difference);
            w(k) = std::sqrt(b[k].omega2);
        }
        omega.push_back(w);
    }
    std::printf("mass on points against mass on elements: omega^2 within %.1e\n",
                largest_difference);
    for (int k = 0; k < modes; ++k) {
        const double fine = omega.back()(k);
        const double exact = test::timoshenko_root(0.98 * fine, 1.02 * fine, L, EI, kGA, mu, j);
        ASSERT_TRUE(std::isfinite(exact)) << "mode " << k + 1;
        std::printf("mode %d: omega exact %.12f rad/s; relative errors (observed orders):", k + 1,
                    exact);
        std::vector<double> e;
        for (std::size_t i = 0; i < refinements.size(); ++i) {
            e.push_back((omega[i](k) - exact) / exact);
            std::printf(" %.2e", e.back());
            if (i > 0)
                std::printf(" (%.3f)", std::log2(e[i - 1] / e[i]));
            EXPECT_GT(e[i], 0.0) << "from above: " << refinements[i] << " elements";
            if (i > 0)
                EXPECT_LT(e[i], e[i - 1]) << "monotone: " << refinements[i] << " elements";
        }
        const double extrapolated =
            omega.back()(k) + (omega.back()(k) - omega[refinements.size() - 2](k)) /
                                  (std::pow(2.0, theoretical_order) - 1);
        std::printf("; extrapolated %.3e\n", relative(extrapolated, exact));
        for (std::size_t i = 4; i < refinements.size(); ++i) // the pairs from 16 elements on
            EXPECT_NEAR(std::log2(e[i - 1] / e[i]), theoretical_order, order_tolerance)
                << "mode " << k + 1 << ", " << refinements[i] << " elements";
        EXPECT_LT(relative(extrapolated, exact), extrapolation_tolerance) << "mode " << k + 1;
    }
}
