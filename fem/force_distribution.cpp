#include "fem/force_distribution.hpp"

#include <cmath>
#include <numbers>

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

namespace {

// Position and tangent of a boundary edge at parameter t.
void at(const FunctionSpace& V, const SurfaceEdge& e, double t, double& r, double& z, double& dr, double& dz) {
    const EdgePoint p = V.edge_point(e, t);
    r = p.r, z = p.z, dr = p.dr, dz = p.dz;
}

using Psi = std::function<double(const SurfaceEdge&, double, double, double)>; // edge, t, r, z

double free_surface_moment(const FunctionSpace& V, const Psi& psi) {
    const LineRule g = gauss_legendre(V.order() + 6);
    double X = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::free_surface) continue;
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            double r, z, dr, dz;
            at(V, e, g.x[q], r, z, dr, dz);
            X += g.w[q] * r * r * psi(e, g.x[q], r, z) * std::abs(dr);
        }
    }
    return std::numbers::pi * X;
}

std::vector<double> below(const FunctionSpace& V, const Psi& psi, const std::vector<double>& heights) {
    const double X = free_surface_moment(V, psi);
    auto out = wall_integral_below(
        V, [&](const SurfaceEdge& e, double t, const EdgePoint& p) { return p.r * psi(e, t, p.r, p.z) * p.dz; },
        heights);
    for (double& v : out) v *= std::numbers::pi / X;
    return out;
}

} // namespace

std::vector<double> wall_integral_below(const FunctionSpace& V, const WallIntegrand& f,
                                        const std::vector<double>& heights) {
    const LineRule g = gauss_legendre(V.order() + 6);
    std::vector<double> out(heights.size(), 0.0);
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::wall) continue;
        double r0, z0, r1, z1, d;
        at(V, e, 0.0, r0, z0, d, d);
        at(V, e, 1.0, r1, z1, d, d);
        for (std::size_t k = 0; k < heights.size(); ++k) {
            const double zc = heights[k];
            if (std::min(z0, z1) >= zc) continue;
            // The part of the edge below zc: z is monotone along a short wall edge, so the crossing
            // is found by bisection.
            double a = 0, b = 1;
            if (std::max(z0, z1) > zc) {
                double lo = 0, hi = 1;
                const bool rising = z1 > z0;
                for (int it = 0; it < 60; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    double r, z, dr, dz;
                    at(V, e, mid, r, z, dr, dz);
                    ((z < zc) == rising ? lo : hi) = mid;
                }
                (rising ? b : a) = 0.5 * (lo + hi);
            }
            double sum = 0;
            for (std::size_t q = 0; q < g.x.size(); ++q) {
                const double t = a + (b - a) * g.x[q];
                sum += g.w[q] * (b - a) * f(e, t, V.edge_point(e, t));
            }
            out[k] += sum;
        }
    }
    return out;
}

std::vector<double> lateral_force_below(const FunctionSpace& V, const std::function<double(double, double)>& psi,
                                        const std::vector<double>& heights) {
    return below(V, [&](const SurfaceEdge&, double, double r, double z) { return psi(r, z); }, heights);
}

std::vector<double> lateral_force_below(const FunctionSpace& V, const Eigen::VectorXd& psi,
                                        const std::vector<double>& heights) {
    return below(
        V,
        [&](const SurfaceEdge& e, double t, double, double) { return V.edge_point(e, t).value(e, psi, V.order()); },
        heights);
}

} // namespace slosh::fem
