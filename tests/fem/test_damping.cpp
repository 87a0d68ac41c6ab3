// Stokes-layer and ring-baffle damping (fem/damping) against the flat-bottom cylinder's closed
// forms (verify/legacy/cylinder_damping) and the published correlations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/damping.hpp"
#include "fem/slosh_problem.hpp"
#include "fem_support.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/cylinder_damping.hpp"
#include "verify/legacy/damping_correlations.hpp"

using namespace slosh;

namespace {

// The exact cylinder mode J_m(k r) cosh(k z) / cosh(k h), bottom at z = 0, with its gradient.
fem::ModeField bessel_mode(int m, int n, double R, double h) {
    const double k = verify::bessel_derivative_root(m, n) / R;
    return [=](double r, double z) {
        const double c = std::cosh(k * z) / std::cosh(k * h),
                     s = std::sinh(k * z) / std::cosh(k * h);
        const double J = std::cyl_bessel_j(m, k * r);
        const double dJ =
            m == 0 ? -std::cyl_bessel_j(1, k * r)
                   : 0.5 * (std::cyl_bessel_j(m - 1, k * r) - std::cyl_bessel_j(m + 1, k * r));
        return fem::ModeSample{J * c, k * dJ * c, k * J * s};
    };
}

constexpr double water_viscosity = 1.0e-6; // m^2/s, water near 20 C: only scales the ratios
constexpr double g = 9.80665;

} // namespace

TEST(Damping, WallFactorOfTheBesselModeIsTheClosedForm) {
    // The same integral on the (straight-edged) cylinder mesh with the exact mode: only the
    // edge quadrature of smooth functions stands between them.
    const double R = 1.0;
    for (double h : {0.3, 1.0, 2.5}) {
        const fem::FunctionSpace V(test::mesh_of(test::cylinder_loop(R, 3.0), h, 0.1), 3);
        for (int m : {0, 1, 2})
            for (int n : {1, 2}) {
                const double kappa = verify::cylinder_kappa(m, n, R, h);
                const double G = fem::wall_dissipation_factor(V, m, kappa, bessel_mode(m, n, R, h));
                EXPECT_NEAR(G, verify::cylinder_wall_factor(m, n, R, h), 1e-8 * G)
                    << "m " << m << " n " << n << " h " << h;
            }
    }
}

TEST(Damping, WallFactorOfTheFemModeConverges) {
    // The FEM tangential derivative on the wall converges like h^p: the fine preset is within
    // 1e-5 of the closed form for the first modes.
    const double R = 1.0, h = 1.0;
    auto s = fem::preset("fine");
    s.orders = {0, 1, 2};
    s.modes = 2;
    fem::SloshProblem p(test::cylinder_loop(R, 2.0), h, s);
    p.solve();
    for (const auto& md : p.modes()) {
        const double G = fem::wall_dissipation_factor(p.space(), md.m, md.kappa, md.psi);
        const double exact = verify::cylinder_wall_factor(md.m, md.n, R, h);
        EXPECT_NEAR(G, exact, 1e-5 * exact) << "m " << md.m << " n " << md.n;
    }
}

TEST(Damping, CylinderAgainstStephensAndMikishev) {
    // Deep liquid: only the side wall counts, G R -> (e^2 + 1)/(e^2 - 1) for m = 1, so
    // delta = 2 pi (1/2) sqrt(nu/(2 omega)) G with omega = sqrt(g e/R) tends to
    // pi/sqrt(2) e^(-1/4) (e^2+1)/(e^2-1) sqrt(nu) R^(-3/4) g^(-1/4) = 3.50 sqrt(nu) R^(-3/4)
    // g^(-1/4). Stephens's fit has the depth dependence of this laminar theory (the ratio is
    // constant to 1e-3 over h/R 0.2 .. 3) with a coefficient 5.23 / 3.50 = 1.49 times larger;
    // Mikishev's has a different depth dependence. The fits include losses the Stokes layer leaves
    // out.
    const double R = 1.0, e = verify::bessel_derivative_root(1, 1);
    const double limit =
        std::numbers::pi / std::sqrt(2.0) * std::pow(e, -0.25) * (e * e + 1) / (e * e - 1);
    EXPECT_NEAR(limit, 3.50, 0.005);
    const double scale = std::sqrt(water_viscosity) * std::pow(R, -0.75) * std::pow(g, -0.25);
    std::printf("   h/R  delta_fem/(sqrt(nu) R^-3/4 g^-1/4)  ratio_stephens  ratio_mikishev\n");
    for (double x : {0.2, 0.5, 1.0, 1.5, 2.0, 3.0}) {
        const double h = x * R, kappa = verify::cylinder_kappa(1, 1, R, h);
        const double zeta = fem::boundary_layer_damping_ratio(
            verify::cylinder_wall_factor(1, 1, R, h), water_viscosity, std::sqrt(kappa * g));
        const double delta = 2 * std::numbers::pi * zeta;
        const double st = verify::stephens_cylinder_decrement(water_viscosity, R, g, h);
        const double mk = verify::mikishev_cylinder_decrement(water_viscosity, R, g, h);
        std::printf("%6.2f  %34.4f  %14.4f  %14.4f\n", x, delta / scale, delta / st, delta / mk);
        EXPECT_NEAR(delta / st, limit / 5.23, 1e-3 * limit / 5.23) << "h/R " << x;
        if (x >= 3.0)
            EXPECT_NEAR(delta / scale, limit, 2e-4 * limit);
    }
}

TEST(Damping, RingBaffleInACylinderIsMilesWithinTheNarrowBaffleApproximation) {
    // Deep cylinder (h = 3 R), baffle of width w = 0.1 R at depths 0.05 R .. R. The FEM drag
    // functional reduces to Miles's relation for w << R in deep liquid (docs/theory.md); what
    // is left: the annulus area (1 - w/2R)^(-1/2) ~ w/4R, the mode's radial variation across the
    // baffle ~ (k w)^2/3, Miles's 4.6 against 2.5 e_11 = 4.603 in the exponent, and the FEM's
    // gradient error (1e-3 with the medium preset).
    const double R = 1.0, h = 3.0, w = 0.1 * R, e = verify::bessel_derivative_root(1, 1);
    auto s = fem::preset("medium");
    s.modes = 1;
    fem::SloshProblem p(test::cylinder_loop(R, 3.5), h, s);
    p.solve();
    const auto& md = p.modes()[0];
    for (double d : {0.05, 0.1, 0.2, 0.5, 1.0}) {
        const fem::RingBaffle b{h - d * R, R - w, "test"};
        const double zeta = fem::baffle_damping_ratio(p.space(), 1, md.kappa, md.psi, b, h, 0.0);
        const double miles =
            verify::damping_ratio_of_decrement(verify::miles_ring_baffle_decrement(d * R, w, R));
        const double bound = w / (4 * R) + std::pow(e * w / R, 2) / 3 +
                             std::abs(std::expm1((4.6 - 2.5 * e) * d)) + 1e-3;
        EXPECT_NEAR(zeta / miles, 1.0, bound) << "d = " << d << " R";
        std::printf(
            "baffle at d = %.2f R: zeta_fem = %.6e, zeta_miles = %.6e, ratio %.4f (bound %.4f)\n",
            d, zeta, miles, zeta / miles, bound);
        // The original, amplitude-dependent form scales as (eta/R)^(1/2).
        const double eta = 0.05 * R;
        EXPECT_NEAR(fem::baffle_damping_ratio(p.space(), 1, md.kappa, md.psi, b, h, eta) / zeta,
                    std::sqrt(eta / R), 1e-12);
    }
    // Above the surface a baffle does not damp; one beyond the wall is an error.
    EXPECT_EQ(
        fem::baffle_damping_ratio(p.space(), 1, md.kappa, md.psi, {h + 0.1, R - w, ""}, h, 0.0),
        0.0);
    EXPECT_THROW(
        fem::baffle_damping_ratio(p.space(), 1, md.kappa, md.psi, {h - 0.5, 1.2 * R, "x"}, h, 0.0),
        std::invalid_argument);
}

TEST(Damping, SphereAtTheFiveStandardFillsPrintsTheRatioToMikishev) {
    // Mikishev's sphere fit scales as nu^0.359, the Stokes layer as nu^0.5: the ratio is for
    // water (1e-6 m^2/s) in a 1 m sphere at 1 g. The FEM value is mesh-converged: the coarse
    // and medium presets agree to 1e-3.
    const double R = 1.0;
    std::printf("  h/R (depth)  zeta_fem      zeta_mikishev  ratio\n");
    for (double z : {-0.8, -0.4, 0.0, 0.4, 0.8}) {
        double zeta[2];
        int k = 0;
        for (const char* preset : {"coarse", "medium"}) {
            auto s = fem::preset(preset);
            s.modes = 1;
            fem::SloshProblem p(test::sphere_loop(R), z, s);
            p.solve();
            const auto& md = p.modes()[0];
            const double G = fem::wall_dissipation_factor(p.space(), 1, md.kappa, md.psi);
            zeta[k++] =
                fem::boundary_layer_damping_ratio(G, water_viscosity, std::sqrt(md.kappa * g));
        }
        EXPECT_NEAR(zeta[0], zeta[1], 1e-3 * zeta[1]) << "fill " << z;
        const double depth = z + R;
        const double mk = verify::damping_ratio_of_decrement(
            verify::mikishev_sphere_decrement(water_viscosity, R, g, depth));
        std::printf("  %11.2f  %.6e  %.6e  %.4f\n", depth / R, zeta[1], mk, zeta[1] / mk);
    }
}
