// The report's Lagrangian method against the FEM's exact potential flow: translation and the
// slosh block agree within the Ritz basis error; rotation differs by the layers' solid inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../fem/fem_support.hpp"
#include "fem/coupled_vehicle.hpp"
#include "fem/propellant_matrices.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/lagrangian_method.hpp"

using namespace slosh;

namespace {
constexpr double rho = 1000.0, ax = 9.80665;

struct Both {
    fem::PropellantMatrices fem;
    verify::LagrangianMethod report;
};

Both both(const mesh::BoundaryLoop& loop, double h, int modes,
          const std::vector<fem::DeflectionShape>& shapes) {
    fem::SloshProblem p(loop, h, test::m1_settings("medium", modes));
    const auto [kappa, psi] = test::solved_modes(p);
    const fem::PropellantInput in{rho, ax, h, p.region().volume(), p.region().centroid_z(), 0.0};
    return {fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, shapes, in),
            verify::lagrangian_method(p.space(), h, p.region().surface_radius(), rho, ax, shapes,
                                      modes)};
}
} // namespace

// Deep flat cylinder: the deep Bessel terms are the exact modes up to exp(-2 e h/R), so the Ritz
// basis error is that of the FEM; translation then agrees entry by entry.
TEST(LagrangianMethod, TranslationAndSloshBlockAgreeWithinTheRitzError) {
    const double R = 1.0;
    for (double h : {0.5, 2.0}) {
        const auto b = both(test::cylinder_loop(R, 3 * h), h, 3, {fem::rigid_translation()});
        EXPECT_NEAR(b.report.A_qq(0, 0), b.fem.A_qq(0, 0), 1e-10 * b.fem.A_qq(0, 0));
        for (int n = 0; n < 3; ++n) {
            const double exact = verify::cylinder_kappa(1, n + 1, R, h);
            const double ritz_error = (b.report.kappa[n] - exact) / exact;
            const double dqx = (b.report.A_qx(0, n) - b.fem.A_qx(0, n)) / b.fem.A_qx(0, n);
            const double dxx = (b.report.A_xx(n, n) - b.fem.A_xx(n, n)) / b.fem.A_xx(n, n);
            const double dbx = (b.report.B_xx(n, n) - b.fem.B_xx(n, n)) / b.fem.B_xx(n, n);
            std::printf("h/R = %.1f, n = %d: Ritz kappa error %.2e; A_qx %.2e, A_xx %.2e, B_xx "
                        "%.2e (relative)\n",
                        h, n + 1, ritz_error, dqx, dxx, dbx);
            // An upper bound (Ritz); its mode error is about the square root of its eigenvalue
            // error; the medium FEM adds its pointwise mode error at the contact line, which sets
            // the normalisation (1e-4 for the third mode).
            EXPECT_GT(ritz_error, -1e-12);
            const double bound = 10 * std::sqrt(std::max(ritz_error, 0.0)) + 1e-4;
            EXPECT_LT(std::abs(dqx), bound);
            EXPECT_LT(std::abs(dxx), bound);
            EXPECT_LT(std::abs(dbx), bound);
        }
    }
}

// Rotation: the report's layers rotate like a solid (rotational flow, curl v = 2 theta-dot), so its
// pitch inertia is the solid's; the FEM's potential flow under a lid that does not move (no flux
// through F) differs from it both ways (docs/theory.md). The slosh coupling differs by exactly
// the free-surface term -rho X_n / kappa_n for the same psi_n (the report's xi_n is the
// elevation relative to the rotating tank), up to the Ritz modes' error.
TEST(LagrangianMethod, RotationCarriesTheSolidInertiaOfTheLayers) {
    const double R = 1.0;
    for (double h : {0.5, 2.0}) {
        const double zg = h / 2;
        const auto b = both(test::cylinder_loop(R, 3 * h), h, 3,
                            {fem::rigid_translation(), fem::rigid_rotation(zg)});
        const double M = b.fem.A_qq(0, 0);
        const double solid = M * (R * R / 4 + h * h / 12); // a solid cylinder about its centre
        EXPECT_NEAR(b.report.A_qq(1, 1), solid, 1e-9 * solid);
        EXPECT_NEAR(b.report.A_qq(0, 1), 0.0, 1e-9 * solid); // about the centre of mass
        for (int n = 0; n < 3; ++n) {
            // X_n = A_qx(translation) / rho with psi_n = 1 at the contact line.
            const double shift = b.fem.A_qx(0, n) / b.fem.kappa[n];
            const double d = b.report.A_qx(1, n) - b.fem.A_qx(1, n);
            std::printf(
                "h/R = %.1f, n = %d: A_qx(rotation) report %.8g, FEM %.8g kg, difference %.8g, "
                "-rho X_n / kappa_n %.8g kg\n",
                h, n + 1, b.report.A_qx(1, n), b.fem.A_qx(1, n), d, -shift);
            // Mode errors are about the square root of the Ritz eigenvalue error; 2e-4 is the
            // medium FEM's error of the third mode's coupling.
            const double exact = verify::cylinder_kappa(1, n + 1, R, h);
            const double ritz_error = std::max((b.report.kappa[n] - exact) / exact, 0.0);
            EXPECT_NEAR(d, -shift, (std::sqrt(ritz_error) + 2e-4) * std::abs(shift));
        }
        std::printf(
            "h/R = %.1f: rigid-lid pitch inertia, report %.8g, FEM %.8g kg m^2 (solid %.8g)\n", h,
            b.report.A_qq(1, 1), b.fem.A_qq(1, 1), solid);
    }
}

// The report's method as a vehicle's liquid (slosh vehicle --liquid lagrangian) on a stiff beam,
// in the vehicle frame (its slosh coordinates are relative to the tank). On a heavy vehicle the
// slosh-dominated modes hardly move the tank, so each coupled omega_n^2 differs from the FEM
// liquid's by the Ritz modes' own kappa_n difference, up to a coupling effect of the order of the
// liquid-to-vehicle mass ratio (asserted; measured within 5.5e-4 of it at ratios 1.7e-3 to 7e-3).
// On a light vehicle the layers' solid pitch inertia enters too (printed: 5e-2 at h/R = 1).
TEST(LagrangianMethod, OnAHeavyVehicleTheCoupledSloshMeetsTheFemWithinTheRitzError) {
    constexpr double R = 1.0, offset = 1.0, z_ref = 3.0, length = 9.0, EI = 1e11;
    constexpr int elements = 12, modes = 3;
    for (double h : {0.5, 1.0, 2.0})
        for (double mu : {400.0, 1e5}) {
            fem::SloshProblem p(test::cylinder_loop(R, 3 * h), h, test::m1_settings("coarse", modes));
            const auto [kappa, psi] = test::solved_modes(p);
            const double zg = p.region().centroid_z();
            const fem::PropellantInput in{rho, ax, h, p.region().volume(), zg, zg};
            auto beam = [mu] { return test::uniform_beam(elements, length, mu, EI); };
            fem::CoupledVehicle exact(beam()), report(beam());
            const auto span = exact.span(0, offset, offset + h, offset);
            const auto P = fem::in_vehicle_frame(
                fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, span.shapes, in),
                h);
            exact.attach_matrices(exact.add_tank("t"), span, P.A_qq, P.A_qx, P.A_xx, P.B_xx);
            const auto L = verify::lagrangian_method(p.space(), h, p.region().surface_radius(), rho,
                                                     ax, span.shapes, modes);
            report.attach_matrices(report.add_tank("t"), span, L.A_qq, L.A_qx, L.A_xx, L.B_xx);
            const auto fe = exact.modes(z_ref, modes), fr = report.modes(z_ref, modes);
            const double mass_ratio = P.liquid_mass / (mu * length);
            for (int n = 0; n < modes; ++n) {
                const double ritz = L.kappa[n] / kappa[n] - 1;
                const double coupled = fr[n].omega2 / fe[n].omega2 - 1;
                std::printf("h/R = %.1f, beam %.0f kg/m (liquid/vehicle %.2e), mode %d: Ritz "
                            "kappa %+.3e, coupled omega^2 %+.3e (relative to the FEM liquid's)\n",
                            h, mu, mass_ratio, n + 1, ritz, coupled);
                if (mass_ratio < 1e-2)
                    EXPECT_LT(std::abs(coupled - ritz), mass_ratio) << "h/R " << h << " mode " << n + 1;
            }
        }
}
