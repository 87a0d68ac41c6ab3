#include "fem/lagrange_triangle.hpp"

#include <stdexcept>

namespace slosh::fem {

namespace {
// P_i(l) = prod_{q<i} (p l - q) / (q + 1): one at l = i/p, zero at l = 0, 1/p, ..., (i-1)/p.
// All of P_0..P_p and their derivatives at once: the product after q factors is P_q, so each
// node's three factors are looked up instead of built again (at P5, three runs of the loop a
// point instead of 63).
void factors(int p, double l, double* value, double* derivative) {
    value[0] = 1.0;
    derivative[0] = 0.0;
    for (int q = 0; q < p; ++q) {
        const double f = (p * l - q) / (q + 1.0), df = p / (q + 1.0);
        derivative[q + 1] = derivative[q] * f + value[q] * df;
        value[q + 1] = value[q] * f;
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
    double value[3][max_order + 1], derivative[3][max_order + 1];
    for (int k = 0; k < 3; ++k)
        factors(m_p, b[k], value[k], derivative[k]);
    for (int a = 0; a < s.n; ++a) {
        const auto& id = m_index[a];
        const double v0 = value[0][id[0]], d0 = derivative[0][id[0]];
        const double v1 = value[1][id[1]], d1 = derivative[1][id[1]];
        const double v2 = value[2][id[2]], d2 = derivative[2][id[2]];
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
