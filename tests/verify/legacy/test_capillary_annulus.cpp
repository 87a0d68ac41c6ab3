// The annular cylinder's capillary-gravity modes without finite elements
// (verify/legacy/capillary_annulus): the cross-product roots against bounds and limits that do
// not use them, and the two-multiplier series of the pinned lines against the one-multiplier
// series of the full cylinder where the inner line stops mattering.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verify/legacy/bessel.hpp"
#include "verify/legacy/capillary_annulus.hpp"
#include "verify/legacy/capillary_cylinder.hpp"

using namespace slosh;

// The lowest root of m >= 1 minimises the Rayleigh quotient
//     k^2 = int (u'^2 + m^2 u^2 / r^2) r dr / int u^2 r dr
// of the Neumann problem on [b, a]: u = 1 bounds it above by m^2 ln(a/b) / ((a^2 - b^2) / 2), and
// 1 / r^2 >= 1 / a^2 bounds it below by m^2 / a^2.
TEST(CapillaryAnnulus, LowestRootLiesWithinItsRayleighBounds) {
    for (double b : {0.1, 0.5, 0.9, 0.99})
        for (int m : {1, 2, 3}) {
            const double a = 1.0, k = verify::annulus_wavenumber(m, 1, b, a);
            EXPECT_GT(k, m / a) << "b=" << b << " m=" << m;
            EXPECT_LT(k, m * std::sqrt(2 * std::log(a / b) / (a * a - b * b)))
                << "b=" << b << " m=" << m;
        }
}

// A small inner column hardly changes a Neumann problem: as b -> 0 the roots tend to the disc's
// j'_{m,n} / a (for m = 0 the roots of J_1). The shift is of order (b/a)^2 (the column's area
// fraction) times the mode's square at the axis over its mean over the disc, which grows like
// k a (the Bessel amplitude falls like (k r)^(-1/2)); for m >= 1 it is smaller still, the mode
// vanishing like r^m there. Asserted below 2 (b/a)^2 k a (measured: 1.05e-5 at m = 0, n = 4,
// k a = 13.3, where the bound is 2.7e-5).
TEST(CapillaryAnnulus, RootsTendToTheCylindersAsTheColumnVanishes) {
    const double a = 2.0, b = 2e-3;
    for (int m : {0, 1, 2})
        for (int n = 1; n <= 4; ++n) {
            const double disc = verify::bessel_derivative_root(m, n) / a;
            EXPECT_NEAR(verify::annulus_wavenumber(m, n, b, a) / disc, 1.0,
                        2 * (b / a) * (b / a) * disc * a)
                << "m=" << m << " n=" << n;
        }
}

// The radial shape at each root has zero slope at both walls (checked by a central difference,
// independent of the recurrence the roots use: truncation of order (k dr)^2 = 1e-10) and n - 1
// sign changes for m >= 1 (n for m = 0, whose constant is not counted): no root was missed.
TEST(CapillaryAnnulus, ShapesHaveZeroSlopeAtBothWallsAndTheirNodes) {
    const double b = 0.4, a = 1.0;
    for (int m : {0, 1, 2})
        for (int n = 1; n <= 6; ++n) {
            const double k = verify::annulus_wavenumber(m, n, b, a), dr = 1e-5 / k;
            auto u = [&](double r) { return verify::annulus_mode(m, k, b, r); };
            const double scale = std::abs(u(b)) * k;
            for (double r : {b, a})
                EXPECT_LT(std::abs(u(r + dr) - u(r - dr)) / (2 * dr), 1e-8 * scale)
                    << "m=" << m << " n=" << n << " r=" << r;
            int changes = 0;
            constexpr int samples = 4000;
            for (int i = 0; i < samples; ++i) {
                const double r0 = b + (a - b) * i / samples, r1 = b + (a - b) * (i + 1) / samples;
                changes += (u(r0) < 0) != (u(r1) < 0) ? 1 : 0;
            }
            EXPECT_EQ(changes, m == 0 ? n : n - 1) << "m=" << m << " n=" << n;
        }
}

// Pinned at both lines: for m >= 1 the disc's modes already vanish like r^m at the axis, so a
// tiny pinned column changes them by about (b/a)^(2m): m = 2 at b/a = 1e-3 by 1e-12, below the
// two series' own accuracy. The annulus's two-multiplier series is asserted to 1e-7 of the
// cylinder's one-multiplier series (verify/legacy/capillary_cylinder); and it lies within two
// ranks of the free values (two constraints).
TEST(CapillaryAnnulus, PinnedSeriesTendsToThePinnedCylinder) {
    for (double bond : {0.0, 1.0, 100.0}) {
        const double a = 1.0, sigma = 1.0, rho = 1000, ax = bond * sigma / (rho * a * a);
        const verify::CapillaryAnnulus ring{1e-3, a, 1.0, rho, ax, sigma};
        const verify::CapillaryCylinder disc{a, 1.0, rho, ax, sigma};
        for (int n = 1; n <= 3; ++n) {
            const double w2 = verify::annulus_pinned_omega2(ring, 2, n);
            const double w2c = verify::pinned_edge_omega2(disc, 2, n);
            std::printf("Bo = %g, m = 2, n = %d: annulus b/a = 1e-3 pinned %.12g, cylinder pinned "
                        "%.12g (relative %.2e)\n",
                        bond, n, w2, w2c, w2 / w2c - 1);
            EXPECT_NEAR(w2 / w2c, 1.0, 1e-7) << "Bo=" << bond << " n=" << n;
            EXPECT_GT(w2, verify::annulus_free_omega2(ring, 2, n));
            EXPECT_LT(w2, verify::annulus_free_omega2(ring, 2, n + 2));
        }
    }
}

// The series is summed far enough: doubling the terms changes the pinned values by less than
// 1e-9 (the rest of the diagonal by its integral, of the off-diagonal by half the next term).
TEST(CapillaryAnnulus, PinnedSeriesHasConverged) {
    const verify::CapillaryAnnulus ring{0.5, 1.0, 1.0, 1000, 1e-3, 1.0};
    for (int m : {0, 1})
        for (int n = 1; n <= 3; ++n) {
            const double w = verify::annulus_pinned_omega2(ring, m, n, 10000),
                         w2 = verify::annulus_pinned_omega2(ring, m, n, 20000);
            EXPECT_NEAR(w / w2, 1.0, 1e-9) << "m=" << m << " n=" << n;
        }
}
