#include "fem/damping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

namespace {

constexpr double pi = std::numbers::pi;

// Miles's ring-baffle relation as quoted in NASA SP-106 ("The Dynamic Behavior of Liquids in
// Moving Containers", ch. 4): delta = 2.83 exp(-4.6 d/R) alpha^(3/2) for a baffle at depth d in
// a cylinder of radius R (the value of the constant as the project's issue 16 quotes it).
constexpr double miles_constant = 2.83;
// e_11, the first root of J_1': Miles's exp(-4.6 d/R) is the mode's velocity decay
// exp(-e_11 d/R) to the power 5/2 of his drag law.
constexpr double e11 = 1.8411837813406593;
// int_0^{2 pi} |cos(m theta)|^(5/2) dtheta for m >= 1 (independent of m):
// 4 int_0^{pi/2} cos^(5/2) = 2 sqrt(pi) Gamma(7/4) / Gamma(9/4).
const double cos_five_halves = 2.0 * std::sqrt(pi) * std::tgamma(1.75) / std::tgamma(2.25);
// Gauss points per edge beyond the element order, as for the analog's edge integrals.
constexpr int extra_points = 4;

// int_0^{2 pi} |cos m theta|^(5/2) / int_0^{2 pi} cos^2(m theta): the angular factor of the
// baffle's drag power against the mode's energy.
double drag_angular_factor(int m) {
    return m == 0 ? 1.0 : cos_five_halves / pi;
}

// Psi and dPsi/dt of the nodal vector u along boundary edge e at parameter t.
struct EdgeValue {
    double r, z, ds, psi, dpsi_ds;
};

template <class Sample>
double wall_factor(const FunctionSpace& V, int m, double kappa, Sample sample) {
    const LineRule g = gauss_legendre(V.order() + extra_points);
    double wall = 0, surface = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::wall && e.tag != mesh::BoundaryTag::free_surface)
            continue;
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgeValue v = sample(e, g.x[q]);
            if (e.tag == mesh::BoundaryTag::free_surface) {
                surface += g.w[q] * v.r * v.psi * v.psi * v.ds;
                continue;
            }
            // The wall may touch the axis (a dome's pole) only at an end point, never at a
            // Gauss point, and there Psi = O(r) for m >= 1.
            const double azimuthal = v.r > 0 ? m * m * v.psi * v.psi / (v.r * v.r) : 0.0;
            wall += g.w[q] * v.r * (v.dpsi_ds * v.dpsi_ds + azimuthal) * v.ds;
        }
    }
    if (!(surface > 0))
        throw std::invalid_argument(
            "wall_dissipation_factor: the mode vanishes on the free surface");
    return wall / (kappa * surface);
}

// Whether (r, z) lies in element e, with the barycentrics found by Newton's method on the
// element's (possibly isoparametric) map; `s` receives the shape values there.
bool locate(const FunctionSpace& V, std::size_t e, double r, double z, ShapeValues& s) {
    const auto nodes = V.element(e);
    double rmin = 1e300, rmax = -1e300, zmin = 1e300, zmax = -1e300;
    for (int a : nodes) {
        const auto& x = V.nodes()[a];
        rmin = std::min(rmin, x[0]), rmax = std::max(rmax, x[0]);
        zmin = std::min(zmin, x[1]), zmax = std::max(zmax, x[1]);
    }
    const double pad = 1e-9 * V.length_scale() + 0.05 * std::max(rmax - rmin, zmax - zmin);
    if (r < rmin - pad || r > rmax + pad || z < zmin - pad || z > zmax + pad)
        return false;
    const LagrangeTriangle& fe = lagrange(V.order());
    double xi = 1.0 / 3, eta = 1.0 / 3;
    constexpr int newton_steps = 30;
    constexpr double inside = -1e-10;
    for (int it = 0; it < newton_steps; ++it) {
        s = fe.shape({1.0 - xi - eta, xi, eta});
        double x = 0, y = 0, j11 = 0, j12 = 0, j21 = 0, j22 = 0;
        for (int a = 0; a < s.n; ++a) {
            const auto& p = V.nodes()[nodes[a]];
            x += s.N[a] * p[0], y += s.N[a] * p[1];
            j11 += s.dxi[a] * p[0], j12 += s.deta[a] * p[0];
            j21 += s.dxi[a] * p[1], j22 += s.deta[a] * p[1];
        }
        const double det = j11 * j22 - j12 * j21;
        if (!(std::abs(det) > 0))
            return false;
        const double fr = r - x, fz = z - y;
        const double dxi = (j22 * fr - j12 * fz) / det, deta = (-j21 * fr + j11 * fz) / det;
        xi += dxi, eta += deta;
        if (std::abs(dxi) + std::abs(deta) < 1e-14)
            break;
        if (!V.curved(e) && it > 0)
            break; // affine: one step is exact
    }
    s = fe.shape({1.0 - xi - eta, xi, eta});
    return xi >= inside && eta >= inside && 1.0 - xi - eta >= inside;
}

} // namespace

double wall_dissipation_factor(const FunctionSpace& V, int m, double kappa,
                               const Eigen::VectorXd& psi) {
    const int p = V.order();
    return wall_factor(V, m, kappa, [&](const SurfaceEdge& e, double t) {
        const EdgePoint x = V.edge_point(e, t);
        double N[max_order + 1], dN[max_order + 1];
        lagrange_edge(p, t, N, dN);
        double dpsi = 0;
        for (int k = 0; k <= p; ++k)
            dpsi += dN[k] * psi[e.dofs[k]];
        const double ds = std::hypot(x.dr, x.dz);
        return EdgeValue{x.r, x.z, ds, x.value(e, psi, p), dpsi / ds};
    });
}

double wall_dissipation_factor(const FunctionSpace& V, int m, double kappa, const ModeField& psi) {
    return wall_factor(V, m, kappa, [&](const SurfaceEdge& e, double t) {
        const EdgePoint x = V.edge_point(e, t);
        const double ds = std::hypot(x.dr, x.dz);
        const ModeSample u = psi(x.r, x.z);
        return EdgeValue{x.r, x.z, ds, u.psi, (u.psi_r * x.dr + u.psi_z * x.dz) / ds};
    });
}

double boundary_layer_damping_ratio(double wall_factor, double viscosity, double omega) {
    if (!(viscosity >= 0) || !(omega > 0))
        throw std::invalid_argument("boundary-layer damping needs viscosity >= 0 and omega > 0");
    return 0.5 * std::sqrt(viscosity / (2.0 * omega)) * wall_factor;
}

double wall_radius_at(const FunctionSpace& V, double z) {
    double best = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::wall)
            continue;
        const EdgePoint a = V.edge_point(e, 0.0), b = V.edge_point(e, 1.0);
        if ((a.z - z) * (b.z - z) > 0)
            continue;
        if (a.z == b.z) {
            best = std::max({best, a.r, b.r});
            continue;
        }
        // z is monotone along a short wall edge: bisection for the crossing.
        double lo = 0, hi = 1;
        const bool rising = b.z > a.z;
        constexpr int bisections = 60;
        for (int it = 0; it < bisections; ++it) {
            const double mid = 0.5 * (lo + hi);
            ((V.edge_point(e, mid).z < z) == rising ? lo : hi) = mid;
        }
        best = std::max(best, V.edge_point(e, 0.5 * (lo + hi)).r);
    }
    return best;
}

ModeSample evaluate(const FunctionSpace& V, const Eigen::VectorXd& u, double r, double z) {
    ShapeValues s;
    for (std::size_t e = 0; e < V.element_count(); ++e) {
        if (!locate(V, e, r, z, s))
            continue;
        const auto nodes = V.element(e);
        double j11 = 0, j12 = 0, j21 = 0, j22 = 0, v = 0, uxi = 0, ueta = 0;
        for (int a = 0; a < s.n; ++a) {
            const auto& p = V.nodes()[nodes[a]];
            j11 += s.dxi[a] * p[0], j12 += s.deta[a] * p[0];
            j21 += s.dxi[a] * p[1], j22 += s.deta[a] * p[1];
            v += s.N[a] * u[nodes[a]], uxi += s.dxi[a] * u[nodes[a]],
                ueta += s.deta[a] * u[nodes[a]];
        }
        // grad u = J^-T (u_xi, u_eta), J = d(r, z)/d(xi, eta).
        const double det = j11 * j22 - j12 * j21;
        return {v, (j22 * uxi - j21 * ueta) / det, (-j12 * uxi + j11 * ueta) / det};
    }
    throw std::out_of_range("point (" + std::to_string(r) + ", " + std::to_string(z) +
                            ") m is outside the mesh");
}

double baffle_damping_ratio(const FunctionSpace& V, int m, double kappa, const Eigen::VectorXd& psi,
                            const RingBaffle& baffle, double fill_height, double wave_amplitude) {
    if (baffle.height >= fill_height)
        return 0.0;
    const double wall = wall_radius_at(V, baffle.height);
    const double width = wall - baffle.inner_radius;
    if (!(width > 0))
        throw std::invalid_argument(
            "baffle" + (baffle.label.empty() ? "" : " '" + baffle.label + "'") + ": inner radius " +
            std::to_string(baffle.inner_radius) + " m does not lie inside the wall (radius " +
            std::to_string(wall) + " m at its height)");
    // The contact line: the surface node of largest radius carries the wave amplitude at the wall.
    int contact = -1;
    for (int i : V.surface_dofs())
        if (contact < 0 || V.nodes()[i][0] > V.nodes()[contact][0])
            contact = i;
    const double a = V.nodes()[contact][0], psi_wall = std::abs(psi[contact]);
    if (!(psi_wall > 0))
        return 0.0; // a mode with a node at the wall does not drive the baffle
    double surface = 0;
    const LineRule g = gauss_legendre(V.order() + extra_points);
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::free_surface)
            continue;
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgePoint x = V.edge_point(e, g.x[q]);
            const double v = x.value(e, psi, V.order());
            surface += g.w[q] * x.r * v * v * std::hypot(x.dr, x.dz);
        }
    }
    // int |Psi_z|^(5/2) r dr across the baffle: composite Gauss, the FEM gradient being only
    // piecewise smooth. The wall end is taken a hair inside so that the point is in the mesh.
    constexpr int panels = 24;
    const LineRule gp = gauss_legendre(6);
    const double r0 = baffle.inner_radius, r1 = wall * (1.0 - 1e-12);
    double drag = 0;
    for (int k = 0; k < panels; ++k)
        for (std::size_t q = 0; q < gp.x.size(); ++q) {
            const double r = r0 + (r1 - r0) * (k + gp.x[q]) / panels;
            const double w = std::abs(evaluate(V, psi, r, baffle.height).psi_z);
            drag += gp.w[q] * (r1 - r0) / panels * r * std::pow(w, 2.5);
        }
    // The drag law behind Miles's relation (docs/theory.md): power ~ U^(5/2) (2w)^(1/2) per
    // unit area; its constant is fixed so that the narrow baffle in a deep cylinder gives
    // Miles's delta = 2.83 exp(-4.6 d/R) alpha^(3/2) (eta/R)^(1/2), eta = R when no amplitude
    // is given.
    const double eta = wave_amplitude > 0 ? wave_amplitude : a;
    const double limit = (1.0 - 1.0 / (e11 * e11)) / e11;
    const double functional = std::sqrt(2.0 * width * eta) * drag /
                              (std::pow(kappa, 1.5) * std::sqrt(psi_wall) * surface);
    const double delta =
        miles_constant * limit * functional * drag_angular_factor(m) / drag_angular_factor(1);
    return delta / (2.0 * pi);
}

} // namespace slosh::fem
