#include "fem/quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slosh::fem {

LineRule gauss_legendre(int n) {
    if (n < 1 || n > 64) throw std::invalid_argument("gauss_legendre: n must be in 1..64");
    LineRule rule;
    rule.x.resize(n);
    rule.w.resize(n);
    // Newton on P_n from the Chebyshev-like initial guess; converges to roundoff in a few steps.
    for (int i = 0; i < n; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            if (n == 1) p1 = x, p0 = 1.0;
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        rule.x[i] = 0.5 * (1.0 - x);
        rule.w[i] = 1.0 / ((1.0 - x * x) * dp * dp); // (2 / ((1-x^2) P'^2)) / 2 for [0, 1]
    }
    return rule;
}

TriangleRule collapsed_gauss(int n, int apex) {
    if (apex < 0 || apex > 2) throw std::invalid_argument("collapsed_gauss: apex must be 0, 1, 2");
    const LineRule g = gauss_legendre(n);
    // u runs from the apex to the opposite side; the Jacobian u makes the u-rule exact for one
    // degree more, so n points suffice for degree 2n - 2.
    TriangleRule rule;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double u = g.x[i], v = g.x[j];
            std::array<double, 3> b{};
            b[apex] = 1.0 - u;
            b[(apex + 1) % 3] = u * (1.0 - v);
            b[(apex + 2) % 3] = u * v;
            rule.bary.push_back(b);
            rule.w.push_back(g.w[i] * g.w[j] * u);
        }
    return rule;
}

} // namespace slosh::fem
