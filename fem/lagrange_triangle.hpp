#pragma once
// Lagrange triangles of order p = 1..6 on the equispaced lattice of the reference triangle, in
// barycentric coordinates (l0, l1, l2) = (1 - xi - eta, xi, eta). Local node order: the three
// vertices; then the p - 1 interior nodes of edges (0 1), (1 2), (2 0), each from its first vertex
// to its second; then the interior nodes.
#include <array>
#include <vector>

namespace slosh::fem {

// Solutions use orders 1..5 (max_element_order); order 6 exists for the error estimate of a P5
// solution, which compares it with P4 and P6 on the same mesh (docs/theory.md, "Error estimates").
inline constexpr int max_element_order = 5;
inline constexpr int max_order = max_element_order + 1;
inline constexpr int max_nodes = (max_order + 1) * (max_order + 2) / 2;

constexpr int node_count(int order) { return (order + 1) * (order + 2) / 2; }

struct ShapeValues {
    int n = 0;
    std::array<double, max_nodes> N{};
    std::array<double, max_nodes> dxi{};  // d N / d xi   (xi = l1)
    std::array<double, max_nodes> deta{}; // d N / d eta  (eta = l2)
};

class LagrangeTriangle {
public:
    explicit LagrangeTriangle(int order);
    int order() const { return m_p; }
    int size() const { return static_cast<int>(m_index.size()); }
    /// Lattice multi-index (i, j, k), i + j + k = p, of each local node: barycentrics (i, j, k)/p.
    const std::vector<std::array<int, 3>>& lattice() const { return m_index; }
    ShapeValues shape(const std::array<double, 3>& b) const;

private:
    int m_p;
    std::vector<std::array<int, 3>> m_index;
};

/// The element of order p (shared instances for p = 1..max_order).
const LagrangeTriangle& lagrange(int order);

/// 1-D Lagrange basis of order p on [0, 1] with nodes ordered 0, 1, 1/p, ..., (p-1)/p: the trace
/// of the triangle on an edge. Fills N and dN/ds (p + 1 values each).
void lagrange_edge(int order, double s, double* N, double* dN);

} // namespace slosh::fem
