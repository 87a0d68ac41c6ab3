#include "verify/legacy/capillary_annulus.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace slosh::verify {

namespace {

// J_m'(x) and Y_m'(x) from the recurrences (Abramowitz and Stegun 9.1.27).
double jp(int m, double x) {
    return m == 0 ? -std::cyl_bessel_j(1, x)
                  : 0.5 * (std::cyl_bessel_j(m - 1, x) - std::cyl_bessel_j(m + 1, x));
}
double yp(int m, double x) {
    return m == 0 ? -std::cyl_neumann(1, x)
                  : 0.5 * (std::cyl_neumann(m - 1, x) - std::cyl_neumann(m + 1, x));
}

double cross(int m, double k, double b, double a) {
    return jp(m, k * b) * yp(m, k * a) - jp(m, k * a) * yp(m, k * b);
}

// Bisection of a sign change of cross(k) in [lo, hi] to the last bit.
double bisect(int m, double b, double a, double lo, double hi) {
    const bool rising = cross(m, lo, b, a) < 0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        ((cross(m, mid, b, a) < 0) == rising ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The Illinois variant of regula falsi on a bracket with a sign change: superlinear, and it keeps
// the bracket (the secant alone may leave it).
double illinois(int m, double b, double a, double lo, double hi) {
    double flo = cross(m, lo, b, a), fhi = cross(m, hi, b, a);
    int side = 0;
    for (int it = 0; it < 100 && hi - lo > 4e-16 * hi; ++it) {
        const double k = (lo * fhi - hi * flo) / (fhi - flo);
        const double fk = cross(m, k, b, a);
        if (fk == 0)
            return k;
        if ((fk < 0) == (flo < 0)) {
            lo = k, flo = fk;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        } else {
            hi = k, fhi = fk;
            if (side == 1)
                flo *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (lo + hi);
}

// Scan steps per asymptotic root spacing: the roots of the Neumann problem are at least about
// that spacing apart (a Sturm-Liouville problem's), so no pair of roots falls in one step.
constexpr int scan_steps = 64;
// Roots found by the scan; the rest from the spacing (they are then close to uniform).
constexpr int scanned = 32;

// The first `n` roots for (m, b, a), scanned (kept: the tests ask for the same few many times).
std::vector<double> first_roots(int m, int n, double b, double a) {
    static std::mutex lock;
    static std::map<std::tuple<int, double, double>, std::vector<double>> kept;
    std::lock_guard<std::mutex> g(lock);
    auto& roots = kept[{m, b, a}];
    if (static_cast<int>(roots.size()) >= n)
        return {roots.begin(), roots.begin() + n};
    const double step = std::numbers::pi / (a - b) / scan_steps;
    double k = roots.empty() ? 1e-3 * std::min(step, 1.0 / a) : roots.back() + 0.5 * step;
    double f = cross(m, k, b, a);
    while (static_cast<int>(roots.size()) < n) {
        const double k1 = k + step, f1 = cross(m, k1, b, a);
        if ((f < 0) != (f1 < 0))
            roots.push_back(bisect(m, b, a, k, k1));
        k = k1, f = f1;
    }
    return {roots.begin(), roots.begin() + n};
}

void check(const CapillaryAnnulus& c) {
    if (!(c.inner_radius > 0 && c.outer_radius > c.inner_radius && c.depth > 0 && c.density > 0 &&
          c.axial_acceleration >= 0 && c.surface_tension >= 0))
        throw std::invalid_argument("capillary annulus: needs 0 < b < a, h > 0, rho > 0, a_x >= 0 "
                                    "and sigma >= 0");
}

} // namespace

double annulus_wavenumber(int m, int n, double b, double a) {
    if (m < 0 || n < 1 || !(b > 0 && a > b))
        throw std::invalid_argument("annulus_wavenumber: m >= 0, n >= 1 and 0 < b < a");
    return first_roots(m, n, b, a).back();
}

double annulus_mode(int m, double k, double b, double r) {
    return std::cyl_bessel_j(m, k * r) * yp(m, k * b) - std::cyl_neumann(m, k * r) * jp(m, k * b);
}

double annulus_free_omega2(const CapillaryAnnulus& c, int m, int n) {
    check(c);
    const double k = annulus_wavenumber(m, n, c.inner_radius, c.outer_radius);
    return (c.axial_acceleration * k + c.surface_tension * k * k * k / c.density) *
           std::tanh(k * c.depth);
}

double annulus_pinned_omega2(const CapillaryAnnulus& c, int m, int n, int terms) {
    check(c);
    if (!(c.surface_tension > 0))
        throw std::invalid_argument("annulus_pinned_omega2: needs a surface tension > 0");
    if (m < 0 || n < 1 || terms < std::max(n + 3, scanned))
        throw std::invalid_argument("annulus_pinned_omega2: m >= 0, n >= 1, terms >= n + 3 and "
                                    ">= 32");
    const double b = c.inner_radius, a = c.outer_radius, sigma = c.surface_tension;
    const double rho_g = c.density * c.axial_acceleration;
    std::vector<double> k = first_roots(m, scanned, b, a);
    const double spacing = std::numbers::pi / (a - b);
    while (static_cast<int>(k.size()) < terms) {
        const double guess = 2 * k[k.size() - 1] - k[k.size() - 2];
        const double lo = guess - 0.25 * spacing, hi = guess + 0.25 * spacing;
        if ((cross(m, lo, b, a) < 0) == (cross(m, hi, b, a) < 0))
            throw std::logic_error("annulus_pinned_omega2: root " + std::to_string(k.size() + 1) +
                                   " is not within a quarter spacing of its extrapolation");
        k.push_back(illinois(m, b, a, lo, hi));
    }
    // u_j(p) u_j(q) / N_j with N_j = [r^2/2 (1 - m^2/(k r)^2) u^2]_b^a (the Lommel integral; the
    // slope term vanishes at both walls), the stiffness and the inertia of each free mode.
    const std::size_t nt = k.size();
    std::vector<double> cbb(nt), caa(nt), cab(nt), stiff(nt), inertia(nt), free(nt);
    const double m2 = static_cast<double>(m) * m;
    for (std::size_t j = 0; j < nt; ++j) {
        const double ub = annulus_mode(m, k[j], b, b), ua = annulus_mode(m, k[j], b, a);
        const double N = 0.5 * a * a * (1 - m2 / (k[j] * a * k[j] * a)) * ua * ua -
                         0.5 * b * b * (1 - m2 / (k[j] * b * k[j] * b)) * ub * ub;
        cbb[j] = ub * ub / N, caa[j] = ua * ua / N, cab[j] = ub * ua / N;
        stiff[j] = sigma * k[j] * k[j] + rho_g;
        inertia[j] = 1.0 / (k[j] * std::tanh(k[j] * c.depth));
        free[j] = stiff[j] / inertia[j];
    }
    // The rest, j > terms: the diagonal's terms c / (sigma k_j^2) with k_j spaced by pi / (a - b),
    // summed by the integral from half a spacing on (neglected: relative (rho a_x + lambda / k) /
    // (sigma k^2) and the change of c, of order 1 / k^2); the off-diagonal's alternate in sign
    // (u_j(a) / u_j(b) has the sign of (-1)^j), so their rest is half the next term.
    const double kl = k.back(), kt = spacing * (kl / spacing + 0.5);
    const double tail = 1.0 / (sigma * spacing * kt);
    const double tbb = cbb.back() * tail, taa = caa.back() * tail,
                 tab = -0.5 * cab.back() / (sigma * kl * kl);
    // The number of pinned values below lambda: free ones less G's negative eigenvalues.
    auto count = [&](double lambda) {
        double gbb = tbb, gaa = taa, gab = tab;
        int below = 0;
        for (std::size_t j = nt; j-- > 0;) { // small terms first
            const double d = stiff[j] - lambda * inertia[j];
            gbb += cbb[j] / d, gaa += caa[j] / d, gab += cab[j] / d;
            below += free[j] < lambda ? 1 : 0;
        }
        const double det = gbb * gaa - gab * gab;
        const int negative = det < 0 ? 1 : (gbb + gaa < 0 ? 2 : 0);
        return below - negative;
    };
    const auto nn = static_cast<std::size_t>(n);
    double lo = free[nn - 1], hi = free[nn + 1]; // two constraints: two ranks of interlacing
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        (count(mid) >= n ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi) / c.density;
}

} // namespace slosh::verify
