#pragma once
// Quadrature rules: Gauss-Legendre on [0, 1] and the collapsed (Duffy) tensor rule on the
// reference triangle {xi, eta >= 0, xi + eta <= 1}.
#include <array>
#include <vector>

namespace slosh::fem {

struct LineRule {
    std::vector<double> x, w; // on [0, 1], weights sum to 1
};

/// n-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree 2n - 1.
LineRule gauss_legendre(int n);

struct TriangleRule {
    std::vector<std::array<double, 3>> bary; // barycentric coordinates (l0, l1, l2)
    std::vector<double> w;                   // weights sum to 1/2 (reference area)
};

/// n x n collapsed Gauss rule with the collapsed side at vertex `apex`: exact for polynomials of
/// degree 2n - 2 on the triangle. Collapsing at a vertex on the axis turns the integrand
/// Psi v / r of the harmonic term into one that is polynomial along the collapsed direction.
TriangleRule collapsed_gauss(int n, int apex = 0);

} // namespace slosh::fem
