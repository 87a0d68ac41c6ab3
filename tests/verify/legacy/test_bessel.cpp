#include <gtest/gtest.h>

#include "verify/legacy/bessel.hpp"

using slosh::verify::bessel_derivative_root;

// Published digits (physics.md section 2; Abramowitz and Stegun table 9.5), 10 significant.
TEST(Bessel, DerivativeRootsMatchPublishedValues) {
    EXPECT_NEAR(bessel_derivative_root(1, 1), 1.841183781, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(1, 2), 5.331442774, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(0, 1), 3.831705970, 1e-9);
    EXPECT_NEAR(bessel_derivative_root(2, 1), 3.054236928, 1e-9);
}
