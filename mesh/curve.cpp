#include "mesh/curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace slosh::mesh {

double norm(Point a) { return std::hypot(a.r, a.z); }
double distance(Point a, Point b) { return norm(a - b); }

namespace {
// 8-point Gauss-Legendre on [0, 1] per sub-interval; the length is used for scales and sizes.
constexpr std::array<double, 4> gl8_x = {0.1834346424956498, 0.5255324099163290,
                                         0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> gl8_w = {0.3626837833783620, 0.3137066458778873,
                                         0.2223810344533745, 0.1012285362903763};

std::vector<double> unique_sorted(std::vector<double> t) {
    std::sort(t.begin(), t.end());
    constexpr double same_parameter = 1e-13;
    t.erase(std::unique(t.begin(), t.end(),
                        [](double a, double b) { return std::abs(a - b) < same_parameter; }),
            t.end());
    return t;
}
} // namespace

double Curve::length() const {
    const int pieces = std::max(4, sampling_hint());
    double total = 0.0;
    for (int k = 0; k < pieces; ++k) {
        const double a = static_cast<double>(k) / pieces, h = 1.0 / pieces;
        for (std::size_t q = 0; q < gl8_x.size(); ++q)
            for (double sign : {-1.0, 1.0}) {
                const double t = a + 0.5 * h * (1.0 + sign * gl8_x[q]);
                total += 0.5 * h * gl8_w[q] * norm(derivative(t));
            }
    }
    return total;
}

std::vector<double> LineSegment::level_crossings(double h) const {
    const double dz = m_b.z - m_a.z;
    if (dz == 0.0) return {};
    const double t = (h - m_a.z) / dz;
    if (t < 0.0 || t > 1.0) return {};
    return {t};
}

EllipticalArc::EllipticalArc(Point centre, double semi_r, double semi_z, double theta0,
                             double theta1)
    : m_c(centre), m_a(semi_r), m_b(semi_z), m_th0(theta0), m_th1(theta1) {
    if (!(semi_r > 0.0) || !(semi_z > 0.0) || !std::isfinite(semi_r) || !std::isfinite(semi_z))
        throw std::invalid_argument("arc: semi-axes must be positive and finite");
    if (!(theta1 != theta0)) throw std::invalid_argument("arc: zero sweep angle");
}

Point EllipticalArc::point(double t) const {
    const double th = m_th0 + t * (m_th1 - m_th0);
    return {m_c.r + m_a * std::cos(th), m_c.z + m_b * std::sin(th)};
}

Point EllipticalArc::derivative(double t) const {
    const double th = m_th0 + t * (m_th1 - m_th0), dth = m_th1 - m_th0;
    return {-m_a * std::sin(th) * dth, m_b * std::cos(th) * dth};
}

std::vector<double> EllipticalArc::level_crossings(double h) const {
    const double s = (h - m_c.z) / m_b;
    if (s < -1.0 || s > 1.0) return {};
    const double base[2] = {std::asin(s), pi - std::asin(s)};
    const double lo = std::min(m_th0, m_th1), hi = std::max(m_th0, m_th1);
    std::vector<double> t;
    for (double b : base) {
        double th = b + two_pi * std::ceil((lo - b) / two_pi);
        for (; th <= hi; th += two_pi) t.push_back((th - m_th0) / (m_th1 - m_th0));
    }
    for (double& v : t) v = std::clamp(v, 0.0, 1.0);
    return unique_sorted(t);
}

std::shared_ptr<EllipticalArc> EllipticalArc::through(Point c, double a, double b, Point from,
                                                      Point to, bool ccw) {
    if (!(a > 0.0) || !(b > 0.0)) throw std::invalid_argument("semi-axes must be positive");
    auto on_ellipse = [&](Point p) {
        const double u = (p.r - c.r) / a, v = (p.z - c.z) / b;
        return std::abs(std::hypot(u, v) - 1.0);
    };
    constexpr double on_curve_tolerance = 1e-6;
    if (on_ellipse(from) > on_curve_tolerance)
        throw std::invalid_argument("start point is not on the circle/ellipse");
    if (on_ellipse(to) > on_curve_tolerance)
        throw std::invalid_argument("end point is not on the circle/ellipse");
    const double th0 = std::atan2((from.z - c.z) / b, (from.r - c.r) / a);
    double th1 = std::atan2((to.z - c.z) / b, (to.r - c.r) / a);
    if (ccw) {
        while (th1 <= th0) th1 += two_pi;
    } else {
        while (th1 >= th0) th1 -= two_pi;
    }
    return std::make_shared<EllipticalArc>(c, a, b, th0, th1);
}

namespace {
MonotoneCubic make_table(std::vector<double> z, std::vector<double> r) {
    if (z.size() != r.size())
        throw std::invalid_argument("table contour: 'z' has " + std::to_string(z.size()) +
                                    " values and 'r' has " + std::to_string(r.size()) +
                                    "; they must pair up row by row");
    if (z.size() < 2)
        throw std::invalid_argument("table contour needs at least two (z, r) rows");
    if (z.front() > z.back()) {
        std::reverse(z.begin(), z.end());
        std::reverse(r.begin(), r.end());
    }
    return MonotoneCubic(std::move(z), std::move(r));
}
} // namespace

TabulatedCurve::TabulatedCurve(std::vector<double> z, std::vector<double> r)
    : m_r_of_z(make_table(z, r)), m_z0(z.front()), m_z1(z.back()), m_rows(z.size()) {
    for (std::size_t k = 1; k + 1 < z.size(); ++k)
        m_row_t.push_back((z[k] - m_z0) / (m_z1 - m_z0));
}

Point TabulatedCurve::point(double t) const {
    const double z = z_of(t);
    return {m_r_of_z.value(z), z};
}

Point TabulatedCurve::derivative(double t) const {
    const double dz = m_z1 - m_z0;
    return {m_r_of_z.derivative(z_of(t)) * dz, dz};
}

std::vector<double> TabulatedCurve::level_crossings(double h) const {
    const double t = (h - m_z0) / (m_z1 - m_z0);
    if (t < 0.0 || t > 1.0) return {};
    return {t};
}

std::vector<double> ReversedCurve::level_crossings(double h) const {
    auto t = m_c->level_crossings(h);
    for (double& v : t) v = 1.0 - v;
    return unique_sorted(t);
}

std::vector<double> ReversedCurve::breakpoints() const {
    auto t = m_c->breakpoints();
    for (double& v : t)
        v = 1.0 - v;
    return unique_sorted(t);
}

std::vector<double> SubCurve::breakpoints() const {
    std::vector<double> s;
    const double lo = std::min(m_t0, m_t1), hi = std::max(m_t0, m_t1);
    for (double t : m_c->breakpoints())
        if (t > lo && t < hi)
            s.push_back((t - m_t0) / (m_t1 - m_t0));
    return unique_sorted(s);
}

std::vector<double> SubCurve::level_crossings(double h) const {
    std::vector<double> s;
    const double lo = std::min(m_t0, m_t1), hi = std::max(m_t0, m_t1);
    for (double t : m_c->level_crossings(h))
        if (t >= lo && t <= hi) s.push_back((t - m_t0) / (m_t1 - m_t0));
    return unique_sorted(s);
}

} // namespace slosh::mesh
