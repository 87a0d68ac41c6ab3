// Layer force distribution against the cylinder's closed form: with Psi = J1(e r/R) cosh(e z/R)
// and J1(e)/J2(e) = e at J1'(e) = 0, C_n(z) = pi R J1 (R/e) sinh(e z/R) / (pi R^3 J2 / e)
// / cosh(e h/R) = (e/R) sinh(e z/R) / cosh(e h/R).
#include <gtest/gtest.h>

#include <cmath>

#include "../support.hpp"
#include "fem/force_distribution.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/bessel_series.hpp"

using namespace slosh;

TEST(ForceDistribution, CylinderMatchesTheClosedForm) {
    const double R = 1.0, h = 2.0;
    auto s = fem::preset("fine");
    s.modes = 3;
    fem::SloshProblem p(test::cylinder_loop(R, 3.0), h, s);
    p.setup();
    p.solve();
    const std::vector<double> tops = {0.3, 0.8, 1.2, 1.7, 2.0};
    verify::BesselSeriesOptions bo;
    const auto ritz = verify::bessel_series(p.space(), h, R, 1000.0, bo);
    for (int n = 1; n <= 3; ++n) {
        const double e = verify::bessel_derivative_root(1, n);
        const auto c = fem::lateral_force_below(p.space(), p.modes()[n - 1].psi, tops);
        const Eigen::VectorXd coef = ritz.modes[n - 1].coefficients;
        const auto cr = fem::lateral_force_below(
            p.space(), [&](double r, double z) { return verify::bessel_series_mode(coef, bo, h, R, r, z); }, tops);
        for (std::size_t k = 0; k < tops.size(); ++k) {
            const double exact = e / R * std::sinh(e * tops[k] / R) / std::cosh(e * h / R);
            EXPECT_NEAR(c[k], exact, 1e-6 * e) << "FEM mode " << n << " below " << tops[k];
            // The Ritz mode is exact up to exp(-2 e h/R) for the deep terms; near the bottom,
            // where the force is smallest, that difference shows most: 2e-2 of the total.
            EXPECT_NEAR(cr[k], exact, 2e-2 * e) << "Ritz mode " << n << " below " << tops[k];
        }
    }
}

TEST(ForceDistribution, FullDepthCoefficientIsTheWallIntegral) {
    // Below the surface the coefficient is the whole wall's: independent of the sign and the
    // normalisation of the mode, and equal for the sphere to X-independent geometry checks.
    const double R = 1.0, h = 0.3;
    auto s = fem::preset("medium");
    s.modes = 1;
    fem::SloshProblem p(test::sphere_loop(R), h, s);
    p.setup();
    p.solve();
    Eigen::VectorXd psi = p.modes()[0].psi;
    const auto a = fem::lateral_force_below(p.space(), psi, {h});
    psi *= -3.7;
    const auto b = fem::lateral_force_below(p.space(), psi, {h});
    EXPECT_NEAR(a[0], b[0], 1e-12 * std::abs(a[0]));
    EXPECT_GT(a[0], 0.0);
    // Nothing below the lowest point.
    EXPECT_EQ(fem::lateral_force_below(p.space(), psi, {-R - 0.1})[0], 0.0);
}
