#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "verify/legacy/bessel.hpp"

using slosh::verify::bessel_derivative_root;

// Published digits (physics.md section 2; Abramowitz and Stegun table 9.5), 10 significant.
TEST(Bessel, DerivativeRootsMatchPublishedValues) {
    EXPECT_NEAR(bessel_derivative_root(1, 1), 1.841183781, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(1, 2), 5.331442774, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(0, 1), 3.831705970, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(2, 1), 3.054236928, 1e-9);
}

// Abramowitz and Stegun table 9.1 (15 decimals).
TEST(Bessel, J0AndJ1MatchPublishedValues) {
    using namespace slosh::verify;
    EXPECT_NEAR(bessel_j0(1.0), 0.765197686557967, 1e-15);
    EXPECT_NEAR(bessel_j1(1.0), 0.440050585744934, 1e-15);
    EXPECT_NEAR(bessel_j0(5.0), -0.177596771314338, 1e-15);
    EXPECT_NEAR(bessel_j1(5.0), -0.327579137591465, 1e-15);
    EXPECT_EQ(bessel_j0(0.0), 1.0);
    EXPECT_EQ(bessel_j1(0.0), 0.0);
}

// Against libstdc++'s generic routine, an independent implementation, over the arguments the
// legacy methods use (up to e_1,20 = 63.6): both are accurate to a few ulp of the function's
// scale, so they agree within 1e-14 absolute; the derivative against (J_0 - J_2)/2.
TEST(Bessel, J0J1AndDerivativeAgreeWithTheGenericRoutine) {
    using namespace slosh::verify;
    double worst = 0;
    for (double x = 0.0; x <= 70.0; x += 0.0137) {
        const BesselJ1 j = bessel_j1_with_derivative(x);
        worst = std::max({worst, std::abs(bessel_j0(x) - std::cyl_bessel_j(0.0, x)),
                          std::abs(j.value - std::cyl_bessel_j(1.0, x)),
                          std::abs(j.derivative -
                                   0.5 * (std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(2.0, x)))});
    }
    EXPECT_LT(worst, 1e-14);
    EXPECT_NEAR(bessel_j1_with_derivative(1e-7).derivative, 0.5, 1e-15);
}
