#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (Fritsch and Carlson, SIAM J. Numer.
// Anal. 17 (1980) 238-246): no overshoot between monotone data, so a tabulated wall never bulges
// past its tabulated radii.
#include <vector>

namespace slosh::mesh {

class MonotoneCubic {
public:
    /// x strictly increasing, at least two points; throws std::invalid_argument otherwise.
    MonotoneCubic(std::vector<double> x, std::vector<double> y);
    double value(double x) const;
    double derivative(double x) const;
    const std::vector<double>& x() const { return m_x; }
    const std::vector<double>& y() const { return m_y; }

private:
    std::size_t interval(double x) const;
    std::vector<double> m_x, m_y, m_d;
};

} // namespace slosh::mesh
