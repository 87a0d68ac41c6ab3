#include "mesh/monotone_cubic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slosh::mesh {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y)
    : m_x(std::move(x)), m_y(std::move(y)) {
    const std::size_t n = m_x.size();
    if (m_y.size() != n)
        throw std::invalid_argument("monotone cubic: " + std::to_string(n) + " abscissae but " +
                                    std::to_string(m_y.size()) + " values");
    if (n < 2)
        throw std::invalid_argument("monotone cubic needs at least two (x, y) pairs");
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(m_x[i]) || !std::isfinite(m_y[i]))
            throw std::invalid_argument("monotone cubic: non-finite value at row " +
                                        std::to_string(i + 1));
    for (std::size_t i = 1; i < n; ++i)
        if (!(m_x[i] > m_x[i - 1]))
            throw std::invalid_argument("monotone cubic: abscissae not strictly increasing at row " +
                                        std::to_string(i + 1));
    std::vector<double> slope(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        slope[i] = (m_y[i + 1] - m_y[i]) / (m_x[i + 1] - m_x[i]);
    m_d.assign(n, 0.0);
    m_d[0] = slope[0];
    m_d[n - 1] = slope[n - 2];
    // Interior: weighted harmonic mean of the neighbouring slopes (zero at extrema), which
    // satisfies the Fritsch-Carlson monotonicity region.
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double s0 = slope[i - 1], s1 = slope[i];
        if (s0 * s1 <= 0.0) continue;
        const double h0 = m_x[i] - m_x[i - 1], h1 = m_x[i + 1] - m_x[i];
        const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
        m_d[i] = (w0 + w1) / (w0 / s0 + w1 / s1);
    }
    // End slopes must not exceed three times the secant (monotonicity region).
    for (std::size_t e : {std::size_t{0}, n - 1}) {
        const double s = slope[e == 0 ? 0 : n - 2];
        if (m_d[e] * s <= 0.0) m_d[e] = 0.0;
        else if (std::abs(m_d[e]) > 3.0 * std::abs(s)) m_d[e] = 3.0 * s;
    }
}

std::size_t MonotoneCubic::interval(double x) const {
    auto it = std::upper_bound(m_x.begin(), m_x.end(), x);
    std::size_t i = it == m_x.begin() ? 0 : static_cast<std::size_t>(it - m_x.begin()) - 1;
    return std::min(i, m_x.size() - 2);
}

double MonotoneCubic::value(double x) const {
    const std::size_t i = interval(x);
    const double h = m_x[i + 1] - m_x[i];
    const double s = (x - m_x[i]) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    return h00 * m_y[i] + h10 * h * m_d[i] + h01 * m_y[i + 1] + h11 * h * m_d[i + 1];
}

double MonotoneCubic::derivative(double x) const {
    const std::size_t i = interval(x);
    const double h = m_x[i + 1] - m_x[i];
    const double s = (x - m_x[i]) / h;
    const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1;
    const double d01 = -d00, d11 = 3 * s * s - 2 * s;
    return (d00 * m_y[i] + d01 * m_y[i + 1]) / h + d10 * m_d[i] + d11 * m_d[i + 1];
}

} // namespace slosh::mesh
