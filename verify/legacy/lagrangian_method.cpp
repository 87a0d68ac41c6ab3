#include "verify/legacy/lagrangian_method.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fem/assembly.hpp"
#include "fem/quadrature.hpp"

namespace slosh::verify {

namespace {
constexpr double pi = std::numbers::pi;
} // namespace

Eigen::MatrixXd LagrangianMethod::A() const {
    const auto nq = A_qq.rows(), nx = A_xx.rows();
    Eigen::MatrixXd a(nq + nx, nq + nx);
    a << A_qq, A_qx, A_qx.transpose(), A_xx;
    return a;
}

Eigen::MatrixXd LagrangianMethod::B() const {
    const auto nq = A_qq.rows(), nx = A_xx.rows();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(nq + nx, nq + nx);
    b.bottomRightCorner(nx, nx) = B_xx;
    return b;
}

LagrangianMethod lagrangian_method(const fem::FunctionSpace& V, double h, double a, double rho,
                                   double ax, const std::vector<fem::DeflectionShape>& shapes,
                                   int modes) {
    BesselSeriesOptions bo;
    bo.modes = modes;
    const BesselSeriesResult ritz = bessel_series(V, h, a, rho, bo);
    if (static_cast<int>(ritz.modes.size()) < modes)
        throw std::runtime_error("Lagrangian method: the Ritz basis gives only " +
                                 std::to_string(ritz.modes.size()) + " modes");
    LagrangianMethod L;
    L.shapes = shapes;
    L.surface_radius = a;
    const int nq = static_cast<int>(shapes.size()), nx = modes;
    // Slosh coordinates as in the FEM: psi_n = 1 at the outer contact line (r = a, z = h).
    L.coefficients.resize(ritz.modes[0].coefficients.size(), nx);
    for (int n = 0; n < nx; ++n) {
        const double at_contact = bessel_series_mode(ritz.modes[n].coefficients, bo, h, a, a, h);
        L.coefficients.col(n) = ritz.modes[n].coefficients / at_contact;
        L.kappa.push_back(ritz.modes[n].kappa);
    }

    // Eq. A.1 with v = W_a(z) e_x - Theta_a x e_z per unit qdot_a (eq. 3.2: the layer's lateral
    // motion and the chord rotation) and the slosh velocity grad(psi_n cos) xidot_n / kappa_n:
    //   T = (rho/2) int |v|^2 dV, integrated over the azimuth:
    //   A_qq = rho pi int (2 W_a W_b + r^2 Theta_a Theta_b) r dr dz
    //   A_qx = (rho pi / kappa_n) int [W_a (psi_r + psi/r) - Theta_a r psi_z] r dr dz
    //   A_xx = (rho pi / (kappa_n kappa_m)) int (grad psi_n . grad psi_m + psi_n psi_m / r^2) r dr
    //   dz
    L.A_qq = Eigen::MatrixXd::Zero(nq, nq);
    L.A_qx = Eigen::MatrixXd::Zero(nq, nx);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nx, nx);
    Eigen::VectorXd W(nq), T(nq);
    for (int q = 0; q < nq; ++q)
        T[q] = shapes[q].layer_rotation;
    for (std::size_t e = 0; e < V.element_count(); ++e) {
        const auto pts = fem::element_points(V, e, 1, fem::PointData::geometry);
        std::vector<std::array<double, 2>> xy;
        for (const auto& p : pts)
            xy.push_back({p.r, p.z});
        Eigen::MatrixXd f, fr, fz;
        bessel_series_modes_at(L.coefficients, bo, h, a, xy, f, fr, fz);
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const double r = pts[k].r, w = pts[k].weight * r;
            for (int q = 0; q < nq; ++q)
                W[q] = shapes[q].W(pts[k].z);
            L.A_qq.noalias() += w * (2 * W * W.transpose() + r * r * T * T.transpose());
            const Eigen::RowVectorXd radial = fr.row(k) + f.row(k) / r;
            L.A_qx.noalias() += w * (W * radial - r * T * fz.row(k));
            K.noalias() +=
                w * (fr.row(k).transpose() * fr.row(k) + fz.row(k).transpose() * fz.row(k) +
                     f.row(k).transpose() * f.row(k) / (r * r));
        }
    }
    // Eq. 3.7: P = (rho a_x / 2) int_F eta^2 dA, eta = cos sum xi_n psi_n.
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(nx, nx);
    const fem::LineRule g = fem::gauss_legendre(V.order() + 6);
    for (const auto& edge : V.boundary()) {
        if (edge.tag != mesh::BoundaryTag::free_surface)
            continue;
        std::vector<std::array<double, 2>> xy;
        std::vector<double> w;
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const fem::EdgePoint p = V.edge_point(edge, g.x[q]);
            xy.push_back({p.r, p.z});
            w.push_back(g.w[q] * std::abs(p.dr) * p.r);
        }
        Eigen::MatrixXd f, fr, fz;
        bessel_series_modes_at(L.coefficients, bo, h, a, xy, f, fr, fz);
        for (std::size_t q = 0; q < xy.size(); ++q)
            S.noalias() += w[q] * f.row(q).transpose() * f.row(q);
    }
    const Eigen::VectorXd inv_kappa =
        Eigen::Map<const Eigen::VectorXd>(L.kappa.data(), nx).cwiseInverse();
    L.A_qq *= rho * pi;
    L.A_qx = rho * pi * L.A_qx * inv_kappa.asDiagonal();
    L.A_xx = rho * pi * inv_kappa.asDiagonal() * K * inv_kappa.asDiagonal();
    L.B_xx = rho * ax * pi * S;

    // The report's named terms (T = pi a^3 rho {...}, eq. A.2, each term as the volume integral
    // of its A.1 integrand; P = (pi/2) rho a_x a^2 sum p_nm xi_n xi_m, eq. A.7), lambda_n = kappa_n
    // a.
    const double mass_scale = pi * a * a * a * rho;
    int lower = -1, upper = -1;
    std::vector<int> Y;
    for (int q = 0; q < nq; ++q) {
        if (shapes[q].kind == fem::ShapeKind::beam_lower)
            lower = q;
        if (shapes[q].kind == fem::ShapeKind::beam_upper)
            upper = q;
        if (shapes[q].kind == fem::ShapeKind::tabulated)
            Y.push_back(q);
    }
    auto add = [&](const std::string& name, const std::string& where, double v) {
        L.named.push_back({name, where, v});
    };
    auto lambda = [&](int n) { return L.kappa[n] * a; };
    if (lower >= 0 && upper >= 0) {
        add("V^pp", "A.3", L.A_qq(lower, lower) / (2 * mass_scale));
        add("V^pq", "A.3", L.A_qq(lower, upper) / mass_scale);
        add("V^qq", "A.3", L.A_qq(upper, upper) / (2 * mass_scale));
        for (std::size_t j = 0; j < Y.size(); ++j) {
            add("ULB_" + std::to_string(j + 1), "A.4", L.A_qq(lower, Y[j]) / mass_scale);
            add("URB_" + std::to_string(j + 1), "A.4", L.A_qq(upper, Y[j]) / mass_scale);
        }
        for (int n = 0; n < nx; ++n) {
            add("s^p_" + std::to_string(n + 1), "A.5", L.A_qx(lower, n) * lambda(n) / mass_scale);
            add("s^q_" + std::to_string(n + 1), "A.5", L.A_qx(upper, n) * lambda(n) / mass_scale);
        }
    }
    for (std::size_t j = 0; j < Y.size(); ++j) {
        for (std::size_t m = 0; m < Y.size(); ++m)
            add("BB_" + std::to_string(j + 1) + std::to_string(m + 1), "A.4",
                L.A_qq(Y[j], Y[m]) / (2 * mass_scale));
        for (int n = 0; n < nx; ++n)
            add("BS_" + std::to_string(j + 1) + std::to_string(n + 1), "A.4",
                L.A_qx(Y[j], n) * lambda(n) / mass_scale);
    }
    for (int n = 0; n < nx; ++n)
        for (int m = 0; m < nx; ++m) {
            add("S_" + std::to_string(n + 1) + std::to_string(m + 1), "A.6",
                L.A_xx(n, m) * lambda(n) * lambda(m) / mass_scale);
            add("p_" + std::to_string(n + 1) + std::to_string(m + 1), "A.8",
                L.B_xx(n, m) / (pi * rho * ax * a * a));
        }
    return L;
}

} // namespace slosh::verify
