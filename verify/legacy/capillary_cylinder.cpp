#include "verify/legacy/capillary_cylinder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "verify/legacy/bessel.hpp"

namespace slosh::verify {

namespace {

// McMahon's expansion of the s-th zero of J_m' (Abramowitz and Stegun 9.5.13, which counts
// x = 0 as the first zero of J_0'), beta = (s + m/2 - 3/4) pi: relative error of order beta^-9.
double mcmahon_derivative_root(int m, int s) {
    const double beta = (s + 0.5 * m - 0.75) * std::numbers::pi, mu = 4.0 * m * m;
    const double b8 = 8 * beta;
    return beta - (mu + 3) / b8 - 4 * (7 * mu * mu + 82 * mu - 9) / (3 * b8 * b8 * b8) -
           32 * (83 * mu * mu * mu + 2075 * mu * mu - 3039 * mu + 3537) / (15 * std::pow(b8, 5));
}

// J_m'(x) and J_m''(x) = -J_m'(x) / x - (1 - m^2 / x^2) J_m(x) (Bessel's equation).
void derivatives(int m, double x, double& d1, double& d2) {
    const double jm = std::cyl_bessel_j(m, x);
    d1 = m == 0 ? -std::cyl_bessel_j(1, x)
                : 0.5 * (std::cyl_bessel_j(m - 1, x) - std::cyl_bessel_j(m + 1, x));
    d2 = -d1 / x - (1.0 - static_cast<double>(m) * m / (x * x)) * jm;
}

// k_j R for j = 1..terms: the project's roots for the first few, Newton from McMahon's value up
// to where McMahon alone is exact to rounding (beta^-9 < 1e-20 from j ~ 2000 on), then McMahon.
std::vector<double> roots(int m, int terms) {
    constexpr int tabulated = 5, refined = 2000;
    std::vector<double> x(static_cast<std::size_t>(terms));
    for (int j = 1; j <= terms; ++j) {
        const int s = m == 0 ? j + 1 : j;
        double r;
        if (j <= tabulated) {
            r = bessel_derivative_root(m, j);
        } else {
            r = mcmahon_derivative_root(m, s);
            for (int it = 0; it < 8 && j <= refined; ++it) {
                double d1, d2;
                derivatives(m, r, d1, d2);
                const double step = d1 / d2;
                r -= step;
                if (std::abs(step) < 1e-15 * r)
                    break;
            }
        }
        x[static_cast<std::size_t>(j - 1)] = r;
    }
    return x;
}

} // namespace

double free_edge_omega2(const CapillaryCylinder& c, int m, int n) {
    const double k = bessel_derivative_root(m, n) / c.radius;
    return (c.axial_acceleration * k + c.surface_tension * k * k * k / c.density) *
           std::tanh(k * c.depth);
}

double pinned_edge_omega2(const CapillaryCylinder& c, int m, int n, int terms) {
    if (!(c.surface_tension > 0))
        throw std::invalid_argument("pinned_edge_omega2: needs a surface tension > 0");
    if (m < 0 || n < 1 || terms < n + 2)
        throw std::invalid_argument("pinned_edge_omega2: m >= 0, n >= 1, terms >= n + 2");
    const double R = c.radius, sigma = c.surface_tension, rho_g = c.density * c.axial_acceleration;
    const std::vector<double> kR = roots(m, terms);
    std::vector<double> k(kR.size()), cj(kR.size()), stiff(kR.size()), inertia(kR.size());
    for (std::size_t j = 0; j < kR.size(); ++j) {
        k[j] = kR[j] / R;
        cj[j] = 2.0 / (R * R * (1.0 - m * m / (kR[j] * kR[j])));
        stiff[j] = sigma * k[j] * k[j] + rho_g;
        inertia[j] = 1.0 / (k[j] * std::tanh(k[j] * c.depth));
    }
    // The rest of the series, j > terms: c_j -> 2 / R^2 and the denominator -> sigma k_j^2 with
    // k_j R -> (j + m/2 - 3/4 + [m = 0]) pi; by the midpoint rule its sum is the integral from
    // terms + 1/2 (neglected: relative (rho a_x R^2 / sigma) / (k R)^2 and m^2 / (k R)^2).
    const double shift = 0.5 * m - 0.75 + (m == 0 ? 1.0 : 0.0);
    const double tail = 2.0 / (sigma * std::numbers::pi * std::numbers::pi * (terms + 0.5 + shift));
    auto F = [&](double lambda) {
        double f = tail;
        for (std::size_t j = kR.size(); j-- > 0;) // small terms first
            f += cj[j] / (stiff[j] - lambda * inertia[j]);
        return f;
    };
    const auto nn = static_cast<std::size_t>(n);
    double lo = stiff[nn - 1] / inertia[nn - 1], hi = stiff[nn] / inertia[nn]; // the poles
    // F rises from -inf just above lo to +inf just below hi: bisection to the last bit.
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        (F(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi) / c.density;
}

} // namespace slosh::verify
