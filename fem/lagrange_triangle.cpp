#include "fem/lagrange_triangle.hpp"

#include <stdexcept>

namespace slosh::fem {

namespace {
// P_i(l) = prod_{q<i} (p l - q) / (q + 1): one at l = i/p, zero at l = 0, 1/p, ..., (i-1)/p.
void factor(int p, int i, double l, double& value, double& derivative) {
    value = 1.0;
    derivative = 0.0;
    for (int q = 0; q < i; ++q) {
        const double f = (p * l - q) / (q + 1.0), df = p / (q + 1.0);
        derivative = derivative * f + value * df;
        value *= f;
    }
}
} // namespace

LagrangeTriangle::LagrangeTriangle(int order) : m_p(order) {
    if (order < 1 || order > max_order)
        throw std::invalid_argument("element order must be 1.." + std::to_string(max_order));
    const int p = order;
    m_index = {{p, 0, 0}, {0, p, 0}, {0, 0, p}};
    for (int e = 0; e < 3; ++e) {
        const int a = e, b = (e + 1) % 3;
        for (int q = 1; q < p; ++q) {
            std::array<int, 3> idx{0, 0, 0};
            idx[a] = p - q;
            idx[b] = q;
            m_index.push_back(idx);
        }
    }
    for (int j = 1; j < p; ++j)
        for (int k = 1; j + k < p; ++k) m_index.push_back({p - j - k, j, k});
}

ShapeValues LagrangeTriangle::shape(const std::array<double, 3>& b) const {
    ShapeValues s;
    s.n = size();
    for (int a = 0; a < s.n; ++a) {
        const auto& id = m_index[a];
        double v0, d0, v1, d1, v2, d2;
        factor(m_p, id[0], b[0], v0, d0);
        factor(m_p, id[1], b[1], v1, d1);
        factor(m_p, id[2], b[2], v2, d2);
        s.N[a] = v0 * v1 * v2;
        s.dxi[a] = -d0 * v1 * v2 + v0 * d1 * v2;
        s.deta[a] = -d0 * v1 * v2 + v0 * v1 * d2;
    }
    return s;
}

const LagrangeTriangle& lagrange(int order) {
    static const LagrangeTriangle elements[max_order] = {LagrangeTriangle(1), LagrangeTriangle(2),
                                                         LagrangeTriangle(3), LagrangeTriangle(4),
                                                         LagrangeTriangle(5), LagrangeTriangle(6)};
    if (order < 1 || order > max_order)
        throw std::invalid_argument("element order must be 1.." + std::to_string(max_order));
    return elements[order - 1];
}

void lagrange_edge(int order, double s, double* N, double* dN) {
    double x[max_order + 1];
    x[0] = 0.0;
    x[1] = 1.0;
    for (int q = 1; q < order; ++q) x[q + 1] = static_cast<double>(q) / order;
    const int n = order + 1;
    for (int a = 0; a < n; ++a) {
        double v = 1.0, d = 0.0;
        for (int b = 0; b < n; ++b) {
            if (b == a) continue;
            const double f = (s - x[b]) / (x[a] - x[b]), df = 1.0 / (x[a] - x[b]);
            d = d * f + v * df;
            v *= f;
        }
        N[a] = v;
        dN[a] = d;
    }
}

} // namespace slosh::fem
