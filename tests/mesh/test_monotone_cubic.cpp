#include <gtest/gtest.h>

#include <cmath>

#include "mesh/monotone_cubic.hpp"

using slosh::mesh::MonotoneCubic;

TEST(MonotoneCubic, InterpolatesTheData) {
    MonotoneCubic f({0, 1, 2, 4}, {0, 1, 1.5, 5});
    EXPECT_DOUBLE_EQ(f.value(0), 0);
    EXPECT_DOUBLE_EQ(f.value(1), 1);
    EXPECT_DOUBLE_EQ(f.value(2), 1.5);
    EXPECT_DOUBLE_EQ(f.value(4), 5);
}

TEST(MonotoneCubic, ReproducesStraightLinesExactly) {
    MonotoneCubic f({0, 0.3, 1, 2.5}, {1, 1.6, 3, 6});
    for (double x = 0; x <= 2.5; x += 0.01) {
        EXPECT_NEAR(f.value(x), 1 + 2 * x, 1e-13);
        EXPECT_NEAR(f.derivative(x), 2, 1e-12);
    }
}

TEST(MonotoneCubic, NoOvershootOnMonotoneData) {
    // A step-like profile where an ordinary cubic spline overshoots.
    MonotoneCubic f({0, 1, 2, 3, 4}, {0, 0, 1, 1, 1});
    double prev = -1;
    for (double x = 0; x <= 4; x += 0.001) {
        const double v = f.value(x);
        EXPECT_GE(v, prev - 1e-15);
        EXPECT_GE(v, -1e-15);
        EXPECT_LE(v, 1 + 1e-15);
        prev = v;
    }
}

TEST(MonotoneCubic, RejectsBadAbscissae) {
    EXPECT_THROW(MonotoneCubic({0, 1, 1}, {0, 1, 2}), std::invalid_argument);
    EXPECT_THROW(MonotoneCubic({0}, {0}), std::invalid_argument);
    EXPECT_THROW(MonotoneCubic({0, NAN}, {0, 1}), std::invalid_argument);
}
