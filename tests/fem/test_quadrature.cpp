#include <gtest/gtest.h>

#include <cmath>

#include "fem/quadrature.hpp"

using namespace slosh::fem;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
} // namespace

TEST(Quadrature, GaussLegendreIsExactToDegree2nMinus1) {
    for (int n = 1; n <= 12; ++n) {
        const auto g = gauss_legendre(n);
        for (int d = 0; d <= 2 * n - 1; ++d) {
            double s = 0;
            for (int i = 0; i < n; ++i) s += g.w[i] * std::pow(g.x[i], d);
            EXPECT_NEAR(s, 1.0 / (d + 1), 1e-14) << "n=" << n << " degree " << d;
        }
        // and not beyond: for x^(2n) the error is the Gauss remainder (n!)^4 / ((2n+1) ((2n)!)^2).
        if (n <= 8) {
            double s = 0;
            for (int i = 0; i < n; ++i) s += g.w[i] * std::pow(g.x[i], 2 * n);
            const double remainder = std::pow(factorial(n), 4) / ((2 * n + 1) * std::pow(factorial(2 * n), 2));
            EXPECT_NEAR((1.0 / (2 * n + 1) - s) / remainder, 1.0, 1e-4) << n;
        }
    }
}

// int over the reference triangle of xi^a eta^b = a! b! / (a + b + 2)!
TEST(Quadrature, CollapsedRuleIsExactToDegree2nMinus2AtEveryApex) {
    for (int n = 2; n <= 8; ++n)
        for (int apex = 0; apex < 3; ++apex) {
            const auto rule = collapsed_gauss(n, apex);
            for (int a = 0; a <= 2 * n - 2; ++a)
                for (int b = 0; a + b <= 2 * n - 2; ++b) {
                    double s = 0;
                    for (std::size_t q = 0; q < rule.w.size(); ++q)
                        s += rule.w[q] * std::pow(rule.bary[q][1], a) * std::pow(rule.bary[q][2], b);
                    EXPECT_NEAR(s, factorial(a) * factorial(b) / factorial(a + b + 2), 1e-15)
                        << n << " " << apex << " " << a << " " << b;
                }
        }
}

TEST(Quadrature, RejectsBadArguments) {
    EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
    EXPECT_THROW(collapsed_gauss(3, 3), std::invalid_argument);
}
