// The flat cylinder's capillary-gravity modes without finite elements
// (verify/legacy/capillary_cylinder).
#include <gtest/gtest.h>

#include <cmath>

#include "verify/legacy/bessel.hpp"
#include "verify/legacy/capillary_cylinder.hpp"

using namespace slosh::verify;

// The free edge is the closed form: at sigma = 0 the gravity modes a_x kappa_mn, at a_x = 0 the
// capillary ones sigma k^3 tanh(k h) / rho.
TEST(CapillaryCylinder, FreeEdgeClosedForm) {
    const CapillaryCylinder g{0.5, 0.4, 800, 2.0, 0.0};
    EXPECT_NEAR(free_edge_omega2(g, 1, 2), 2.0 * cylinder_kappa(1, 2, 0.5, 0.4), 1e-12);
    const CapillaryCylinder c{0.5, 0.4, 800, 0.0, 0.03};
    const double k = bessel_derivative_root(0, 1) / 0.5;
    EXPECT_NEAR(free_edge_omega2(c, 0, 1), 0.03 * k * k * k * std::tanh(k * 0.4) / 800, 1e-14);
}

// The pinned series: its n-th root lies strictly between the n-th and (n+1)-th free-edge values
// (F's poles); its truncation is under control (10,000 against 100,000 terms, the rest by its
// integral: within 1e-9); as Bo grows it tends to the free edge (the pinned layer's width
// l_c = R / sqrt(Bo) shrinks), slowly.
TEST(CapillaryCylinder, PinnedSeriesInterlacesConvergesAndTendsToTheFreeEdge) {
    for (double bond : {0.0, 1.0, 100.0}) {
        const CapillaryCylinder c{1.0, 1.0, 1000, bond / 1000, 1.0};
        for (int m : {0, 1, 3})
            for (int n : {1, 2}) {
                const double pinned = pinned_edge_omega2(c, m, n);
                EXPECT_GT(pinned, free_edge_omega2(c, m, n));
                EXPECT_LT(pinned, free_edge_omega2(c, m, n + 1));
                EXPECT_NEAR(pinned_edge_omega2(c, m, n, 10000) / pinned, 1.0, 1e-9)
                    << "Bo=" << bond << " m=" << m << " n=" << n;
            }
    }
    double last = 1e300;
    for (double bond : {1e2, 1e3, 1e4, 1e5}) {
        const CapillaryCylinder c{1.0, 1.0, 1000, bond / 1000, 1.0};
        const double excess = pinned_edge_omega2(c, 1, 1) / free_edge_omega2(c, 1, 1) - 1.0;
        EXPECT_LT(excess, last) << bond;
        last = excess;
    }
    EXPECT_LT(last, 0.02);
    EXPECT_THROW(pinned_edge_omega2(CapillaryCylinder{1, 1, 1000, 9.8, 0.0}, 1, 1),
                 std::invalid_argument);
}
