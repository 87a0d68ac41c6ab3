#include "verify/legacy/bessel.hpp"

#include <boost/math/special_functions/bessel.hpp>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace slosh::verify {

namespace {
// Double arithmetic throughout: Boost's default promotes double to long double, which costs
// a factor of about three and buys nothing at the accuracy the callers use.
using DoublePolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;

// Below this |x| the quotient J_1(x)/x loses digits; its Taylor series 1/2 - x^2/16 is exact
// to rounding there (next term x^4/384).
constexpr double small_argument = 1e-5;

double dJ(int m, double x) {
    if (m == 0)
        return -bessel_j1(x);
    if (m == 1)
        return bessel_j1_with_derivative(x).derivative;
    return 0.5 * (std::cyl_bessel_j(m - 1.0, x) - std::cyl_bessel_j(m + 1.0, x));
}

double find_derivative_root(int m, int n) {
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
                    if (flo * fm <= 0.0)
                        hi = mid;
                    else
                        lo = mid, flo = fm;
                }
                return 0.5 * (lo + hi);
            }
        }
        a = b;
        fa = fb;
    }
}
} // namespace

double bessel_j0(double x) {
    return boost::math::cyl_bessel_j(0, x, DoublePolicy());
}

double bessel_j1(double x) {
    return boost::math::cyl_bessel_j(1, x, DoublePolicy());
}

BesselJ1 bessel_j1_with_derivative(double x) {
    const double j1 = bessel_j1(x);
    if (std::abs(x) < small_argument)
        return {j1, 0.5 - x * x / 16.0};
    return {j1, bessel_j0(x) - j1 / x};
}

double bessel_derivative_root(int m, int n) {
    if (m < 0 || n < 1)
        throw std::invalid_argument("bessel_derivative_root: m >= 0, n >= 1");
    // Callers ask for the same few roots again and again (every basis evaluation of the Bessel
    // series, every term of the cylinder series); each search costs hundreds of evaluations.
    static std::mutex lock;
    static std::map<std::pair<int, int>, double> roots;
    {
        const std::lock_guard<std::mutex> g(lock);
        const auto it = roots.find({m, n});
        if (it != roots.end())
            return it->second;
    }
    const double x = find_derivative_root(m, n);
    const std::lock_guard<std::mutex> g(lock);
    roots.emplace(std::pair{m, n}, x);
    return x;
}

double cylinder_kappa(int m, int n, double radius, double depth) {
    const double e = bessel_derivative_root(m, n);
    return e / radius * std::tanh(e * depth / radius);
}

} // namespace slosh::verify
