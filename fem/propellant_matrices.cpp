#include "fem/propellant_matrices.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "fem/quadrature.hpp"
#include "fem/wall_problem.hpp"

namespace slosh::fem {

namespace {

constexpr double pi = std::numbers::pi;
// A mode whose contact-line value is this small against its largest surface value cannot be
// normalised to the elevation there.
constexpr double contact_value_floor = 1e-8;
// Gauss points of the inner (axial shortening) integral of the weight terms: exact for the
// polynomial shapes (Hermite products are of degree 4).
constexpr int shortening_points = 8;

// The outer contact line: the free-surface dof of largest radius.
int contact_dof(const FunctionSpace& V) {
    int best = -1;
    for (int i : V.surface_dofs())
        if (best < 0 || V.nodes()[i][0] > V.nodes()[best][0])
            best = i;
    if (best < 0)
        throw std::runtime_error("propellant matrices: the mesh has no free surface");
    return best;
}

} // namespace

Eigen::MatrixXd PropellantMatrices::A() const {
    const int nq = q_count(), nx = x_count();
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nq + nx, nq + nx);
    a.topLeftCorner(nq, nq) = A_qq;
    a.topRightCorner(nq, nx) = A_qx;
    a.bottomLeftCorner(nx, nq) = A_qx.transpose();
    a.bottomRightCorner(nx, nx) = A_xx;
    return a;
}

Eigen::MatrixXd PropellantMatrices::B(bool with_weight) const {
    const int nq = q_count(), nx = x_count();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(nq + nx, nq + nx);
    if (with_weight) {
        if (B_g.rows() != nq)
            throw std::logic_error("PropellantMatrices::B: the weight terms were not computed");
        b.topLeftCorner(nq, nq) = B_g;
    }
    b.bottomRightCorner(nx, nx) = B_xx;
    return b;
}

std::vector<std::string> PropellantMatrices::labels() const {
    std::vector<std::string> l;
    for (const auto& s : shapes)
        l.push_back(s.name);
    for (int n = 1; n <= x_count(); ++n)
        l.push_back("xi_" + std::to_string(n));
    return l;
}

std::vector<std::string> PropellantMatrices::units() const {
    std::vector<std::string> u;
    for (const auto& s : shapes)
        u.push_back(s.unit());
    for (int n = 1; n <= x_count(); ++n)
        u.push_back("m");
    return u;
}

PropellantMatrices propellant_matrices(const FunctionSpace& V, const SparseMatrix& K1,
                                       const std::vector<double>& kappa,
                                       const std::vector<const Eigen::VectorXd*>& psi,
                                       const std::vector<DeflectionShape>& shapes,
                                       const PropellantInput& in,
                                       const ConstrainedSolver* rigid_lid,
                                       const ConstrainedSolver* impulsive) {
    if (kappa.size() != psi.size())
        throw std::invalid_argument("propellant_matrices: kappa and modes differ in number");
    PropellantMatrices P;
    P.shapes = shapes;
    P.kappa = kappa;
    const double rho = in.density;
    P.liquid_mass = rho * in.volume;
    const int nq = static_cast<int>(shapes.size()), nx = static_cast<int>(kappa.size());

    // Wall data g_a r ds = (W n_r - Theta r n_z) r ds = r (W dz + Theta r dr).
    std::vector<Eigen::VectorXd> b;
    for (const auto& s : shapes)
        b.push_back(wall_load(V, [&s](double r, double z, double dr, double dz) {
            return r * (s.W(z) * dz + s.Theta(z) * r * dr);
        }));
    // Rigid lid: zero flux through F is the natural condition; Psi = 0 on the axis (m = 1). The
    // m = 1 stiffness is positive definite on the rest (its r^2 term), with or without an axis.
    std::optional<ConstrainedSolver> own_lid, own_impulsive;
    if (!rigid_lid)
        rigid_lid = &own_lid.emplace(K1, V.axis_dofs(), "rigid-lid problem");
    if (!impulsive)
        impulsive = &own_impulsive.emplace(K1, surface_and_axis_dofs(V), "impulsive problem");
    std::vector<Eigen::VectorXd> omega;
    for (const auto& ba : b) {
        P.chi.push_back(rigid_lid->solve(ba));
        omega.push_back(impulsive->solve(ba));
    }
    P.A_qq.resize(nq, nq);
    P.A_qq_impulsive.resize(nq, nq);
    for (int a = 0; a < nq; ++a)
        for (int c = 0; c < nq; ++c) {
            P.A_qq(a, c) = rho * pi * b[a].dot(P.chi[c]);
            P.A_qq_impulsive(a, c) = rho * pi * b[a].dot(omega[c]);
        }

    // Slosh coordinates: psi_n = 1 at the outer contact line, s_n = s(psi_n, psi_n).
    const int contact = contact_dof(V);
    P.contact_radius = V.nodes()[contact][0];
    P.A_qx.resize(nq, nx);
    P.A_xx = Eigen::MatrixXd::Zero(nx, nx);
    P.B_xx = Eigen::MatrixXd::Zero(nx, nx);
    std::vector<double> surface_norm; // N_n = pi s_n, m^2
    for (int n = 0; n < nx; ++n) {
        const Eigen::VectorXd& u = *psi[n];
        double peak = 0;
        for (int i : V.surface_dofs())
            peak = std::max(peak, std::abs(u[i]));
        const double at_contact = u[contact];
        if (!(std::abs(at_contact) > contact_value_floor * peak))
            throw std::runtime_error(
                "propellant matrices: mode " + std::to_string(n + 1) +
                " has no elevation at the contact line (cannot be its coordinate)");
        P.psi.push_back(u / at_contact);
        const double s_n = 1.0 / (at_contact * at_contact);
        for (int a = 0; a < nq; ++a)
            P.A_qx(a, n) = rho * pi / kappa[n] * b[a].dot(P.psi.back());
        P.A_xx(n, n) = rho * pi * s_n / kappa[n];
        P.B_xx(n, n) = rho * in.axial_acceleration * pi * s_n;
        surface_norm.push_back(pi * s_n);
    }

    // Surface moments: int_F x^2 dA (for B_g) and X_n (for the tilt projection).
    const LineRule edge = gauss_legendre(V.order() + 4);
    P.surface_moment.assign(nx, 0.0);
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::free_surface)
            continue;
        for (std::size_t q = 0; q < edge.x.size(); ++q) {
            const EdgePoint p = V.edge_point(e, edge.x[q]);
            const double r2dr = pi * edge.w[q] * p.r * p.r * std::abs(p.dr);
            P.surface_area_moment += r2dr * p.r;
            for (int n = 0; n < nx; ++n)
                P.surface_moment[n] += r2dr * p.value(e, P.psi[n], V.order());
        }
    }
    for (int n = 0; n < nx; ++n)
        P.tilt_projection.push_back(P.surface_moment[n] / surface_norm[n]);
    if (!in.weight_terms)
        return P;
    // Weight terms (docs/theory.md): B_g[a][b] = -a_x rho ( int_Omega S_ab(z) dV + Theta_a(h)
    // Theta_b(h) int_F x^2 dA ), S_ab(z) = int_{z_0}^{z} Theta_a Theta_b dz'.
    const LineRule inner = gauss_legendre(shortening_points);
    const double z0 = in.weight_reference_z, h = in.fill_height;
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(nq, nq);
    Eigen::VectorXd th(nq);
    for (std::size_t e = 0; e < V.element_count(); ++e)
        for (const auto& ep : element_points(V, e, 0, PointData::geometry)) {
            const double dV = 2 * pi * ep.r * ep.weight;
            for (std::size_t k = 0; k < inner.x.size(); ++k) {
                const double z = z0 + (ep.z - z0) * inner.x[k];
                for (int a = 0; a < nq; ++a)
                    th[a] = shapes[a].Theta(z);
                S.noalias() += dV * inner.w[k] * (ep.z - z0) * th * th.transpose();
            }
        }
    for (int a = 0; a < nq; ++a)
        th[a] = shapes[a].Theta(h);
    P.B_g = -in.axial_acceleration * rho * (S + P.surface_area_moment * th * th.transpose());
    return P;
}

PropellantMatrices in_vehicle_frame(const PropellantMatrices& P, double fill_height) {
    const int nq = P.q_count(), nx = P.x_count();
    if (static_cast<int>(P.tilt_projection.size()) != nx)
        throw std::invalid_argument("in_vehicle_frame: the matrices carry no tilt projection");
    // xi_space = xi + D q with D = -c Theta(h)^T.
    Eigen::MatrixXd D(nx, nq);
    for (int n = 0; n < nx; ++n)
        for (int a = 0; a < nq; ++a)
            D(n, a) = -P.tilt_projection[n] * P.shapes[a].Theta(fill_height);
    PropellantMatrices out = P;
    out.A_qq = P.A_qq + P.A_qx * D + D.transpose() * P.A_qx.transpose() +
               D.transpose() * P.A_xx * D;
    out.A_qx = P.A_qx + D.transpose() * P.A_xx;
    // Exactly symmetric (the sum above is, up to the order of the round-off).
    out.A_qq = 0.5 * (out.A_qq + out.A_qq.transpose()).eval();
    return out;
}

} // namespace slosh::fem
