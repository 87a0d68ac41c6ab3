#include "verify/legacy/bessel.hpp"

#include <cmath>
#include <stdexcept>

namespace slosh::verify {

namespace {
double dJ(int m, double x) {
    if (m == 0) return -std::cyl_bessel_j(1.0, x);
    return 0.5 * (std::cyl_bessel_j(m - 1.0, x) - std::cyl_bessel_j(m + 1.0, x));
}
} // namespace

double bessel_derivative_root(int m, int n) {
    if (m < 0 || n < 1) throw std::invalid_argument("bessel_derivative_root: m >= 0, n >= 1");
    // Roots of J_m' are spaced by about pi; a step of 0.05 cannot jump over two of them, and
    // for m >= 2 the root at x = 0 is skipped by starting at 0.5.
    constexpr double step = 0.05;
    double a = 0.5, fa = dJ(m, a);
    int found = 0;
    for (;;) {
        const double b = a + step, fb = dJ(m, b);
        if (fa * fb < 0.0) {
            if (++found == n) {
                double lo = a, hi = b, flo = fa;
                for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
                    const double mid = 0.5 * (lo + hi), fm = dJ(m, mid);
                    if (flo * fm <= 0.0) hi = mid;
                    else lo = mid, flo = fm;
                }
                return 0.5 * (lo + hi);
            }
        }
        a = b;
        fa = fb;
    }
}

double cylinder_kappa(int m, int n, double radius, double depth) {
    const double e = bessel_derivative_root(m, n);
    return e / radius * std::tanh(e * depth / radius);
}

} // namespace slosh::verify
