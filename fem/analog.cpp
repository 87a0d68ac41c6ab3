#include "fem/analog.hpp"

#include <optional>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fem/cholmod_quiet.hpp"
#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"
#include "fem/wall_problem.hpp"

namespace slosh::fem {

namespace {

constexpr double pi = std::numbers::pi;

// Integral along the edges of one tag of f(r, z, dr/dt, dz/dt, value of the nodal vector) dt,
// on the isoparametric edge geometry. Along the counter-clockwise boundary the outward normal
// is (dz, -dr)/ds, so n_r ds = dz and n_z ds = -dr.
template <class F>
double edge_integral(const FunctionSpace& V, mesh::BoundaryTag tag, const Eigen::VectorXd* u, F f) {
    const LineRule g = gauss_legendre(V.order() + 4);
    double total = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag != tag) continue;
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgePoint p = V.edge_point(e, g.x[q]);
            total += g.w[q] * f(p.r, p.z, p.dr, p.dz, u ? p.value(e, *u, V.order()) : 0.0);
        }
    }
    return total;
}

} // namespace

MechanicalAnalog mechanical_analog(const FunctionSpace& V, const SparseMatrix& K1, const std::vector<double>& kappa,
                                   const std::vector<const Eigen::VectorXd*>& psi, const AnalogInput& in,
                                   const ConstrainedSolver* impulsive) {
    if (kappa.size() != psi.size()) throw std::invalid_argument("mechanical_analog: kappa and modes differ in number");
    MechanicalAnalog a;
    const double rho = in.density, h = in.fill_height;
    a.liquid_mass = rho * in.volume;
    a.centroid_z = in.centroid_z;
    double sum_m = 0, sum_mz = 0;
    for (std::size_t k = 0; k < kappa.size(); ++k) {
        const Eigen::VectorXd& u = *psi[k];
        SloshMass s{};
        s.n = static_cast<int>(k) + 1;
        s.kappa = kappa[k];
        s.omega = std::sqrt(kappa[k] * in.axial_acceleration);
        // X = pi int_F r^2 Psi dr, N = pi int_F r Psi^2 dr (|dr|: F runs toward the axis).
        s.X = pi * edge_integral(V, mesh::BoundaryTag::free_surface, &u,
                                 [](double r, double, double dr, double, double v) { return r * r * v * std::abs(dr); });
        s.N = pi * edge_integral(V, mesh::BoundaryTag::free_surface, &u,
                                 [](double r, double, double dr, double, double v) { return r * v * v * std::abs(dr); });
        // B = pi int_W r^2 n_z Psi ds, n_z ds = -dr.
        s.B = pi * edge_integral(V, mesh::BoundaryTag::wall, &u,
                                 [](double r, double, double dr, double, double v) { return -r * r * v * dr; });
        s.mass = rho * s.kappa * s.X * s.X / s.N;
        s.depth = (2.0 / s.kappa) * (1.0 + s.B / s.X);
        s.height = h - s.depth;
        s.spring = s.mass * s.omega * s.omega;
        s.pendulum_length = 1.0 / s.kappa;
        s.hinge_depth = s.depth - s.pendulum_length;
        sum_m += s.mass;
        sum_mz += s.mass * s.height;
        a.modes.push_back(s);
    }
    a.fixed_mass = a.liquid_mass - sum_m;
    a.fixed_height = (a.liquid_mass * in.centroid_z - sum_mz) / a.fixed_mass;

    // Impulsive problems: chi (lateral: d chi/dn = n_r on W) and Omega (pitch about z_G:
    // d Omega/dn = (z - z_G) n_r - r n_z on W), both zero on F and on the axis.
    std::optional<ConstrainedSolver> own;
    if (!impulsive)
        own.emplace(K1, surface_and_axis_dofs(V), "impulsive problem");
    const ConstrainedSolver& solver = impulsive ? *impulsive : *own;
    const double zg = in.centroid_z;
    const Eigen::VectorXd b_lat = wall_load(V, [](double r, double, double, double dz) { return r * dz; });
    const Eigen::VectorXd b_rot =
        wall_load(V, [zg](double r, double z, double dr, double dz) { return r * ((z - zg) * dz + r * dr); });
    const Eigen::VectorXd chi = solver.solve(b_lat), omega = solver.solve(b_rot);
    a.impulsive_mass = rho * pi * b_lat.dot(chi);
    // The impulsive moment about z_G under unit lateral acceleration, m_imp (z_imp - z_G), by
    // reciprocity rho pi b_rot . chi.
    a.impulsive_height = zg + rho * pi * b_rot.dot(chi) / a.impulsive_mass;
    a.sum_rule_residual = a.liquid_mass - a.impulsive_mass - sum_m;
    a.impulsive_pitch_inertia = rho * pi * b_rot.dot(omega);
    const double arm = a.impulsive_height - zg;
    a.fixed_inertia = a.impulsive_pitch_inertia - a.impulsive_mass * arm * arm;
    return a;
}

} // namespace slosh::fem
