#include "verify/legacy/bessel_series.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fem/assembly.hpp"
#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"
#include "verify/legacy/bessel.hpp"

namespace slosh::verify {

namespace {

constexpr double pi = std::numbers::pi;

struct Basis {
    int shallow, deep;
    double a, h;
    std::vector<double> e;
    int size() const { return shallow + deep; }
    // Values and (r, z) derivatives of every function at (r, z).
    void eval(double r, double z, Eigen::VectorXd& f, Eigen::VectorXd& fr,
              Eigen::VectorXd& fz) const {
        const double R = r / a, Z = (z - h) / a, R2 = R * R;
        // R^(2j-1) and its derivative by products: pow was a fifth of the report's Ritz time.
        double odd_power = R, even_power = 1; // R^k and R^(k-1), k = 2j - 1
        for (int j = 1; j <= shallow; ++j, odd_power *= R2, even_power *= R2) {
            const int k = 2 * j - 1;
            f[j - 1] = odd_power;
            fr[j - 1] = k * even_power / a;
            fz[j - 1] = 0;
        }
        for (int j = 1; j <= deep; ++j) {
            const double ej = e[j - 1], ex = std::exp(ej * Z);
            const BesselJ1 J1 = bessel_j1_with_derivative(ej * R);
            f[shallow + j - 1] = J1.value * ex;
            fr[shallow + j - 1] = ej / a * J1.derivative * ex;
            fz[shallow + j - 1] = ej / a * J1.value * ex;
        }
    }
};

// The basis at the quadrature points of the boundary edges of one tag, evaluated once and used
// by the surface mass and by the analog integrals of every mode.
struct EdgeValues {
    std::vector<double> r, dr, w; // position, d r/dt, rule weight
    Eigen::MatrixXd f;            // basis values, one row per point
};

EdgeValues edge_values(const fem::FunctionSpace& V, mesh::BoundaryTag tag, const Basis& b) {
    const fem::LineRule rule = fem::gauss_legendre(V.order() + 6);
    EdgeValues v;
    std::vector<std::pair<double, double>> at;
    for (const auto& e : V.boundary()) {
        if (e.tag != tag)
            continue;
        for (std::size_t q = 0; q < rule.x.size(); ++q) {
            const fem::EdgePoint p = V.edge_point(e, rule.x[q]);
            v.r.push_back(p.r), v.dr.push_back(p.dr), v.w.push_back(rule.w[q]);
            at.emplace_back(p.r, p.z);
        }
    }
    const int n = b.size();
    v.f.resize(static_cast<Eigen::Index>(at.size()), n);
    Eigen::VectorXd f(n), fr(n), fz(n);
    for (std::size_t i = 0; i < at.size(); ++i) {
        b.eval(at[i].first, at[i].second, f, fr, fz);
        v.f.row(static_cast<Eigen::Index>(i)) = f.transpose();
    }
    return v;
}

} // namespace

double bessel_series_mode(const Eigen::VectorXd& c, const BesselSeriesOptions& o, double h,
                          double a, double r, double z) {
    Basis b{o.shallow, o.deep, a, h, {}};
    for (int j = 1; j <= o.deep; ++j)
        b.e.push_back(bessel_derivative_root(1, j));
    Eigen::VectorXd f(b.size()), fr(b.size()), fz(b.size());
    b.eval(r, z, f, fr, fz);
    return f.dot(c);
}

void bessel_series_modes_at(const Eigen::MatrixXd& c, const BesselSeriesOptions& o, double h,
                            double a, const std::vector<std::array<double, 2>>& points,
                            Eigen::MatrixXd& value, Eigen::MatrixXd& d_r, Eigen::MatrixXd& d_z) {
    Basis b{o.shallow, o.deep, a, h, {}};
    for (int j = 1; j <= o.deep; ++j)
        b.e.push_back(bessel_derivative_root(1, j));
    const auto np = static_cast<Eigen::Index>(points.size());
    value.resize(np, c.cols()), d_r.resize(np, c.cols()), d_z.resize(np, c.cols());
    Eigen::VectorXd f(b.size()), fr(b.size()), fz(b.size());
    for (Eigen::Index k = 0; k < np; ++k) {
        b.eval(points[k][0], points[k][1], f, fr, fz);
        value.row(k) = f.transpose() * c, d_r.row(k) = fr.transpose() * c,
        d_z.row(k) = fz.transpose() * c;
    }
}

BesselSeriesResult bessel_series(const fem::FunctionSpace& V, double h, double a, double rho,
                                 const BesselSeriesOptions& o) {
    if (o.shallow < 0 || o.deep < 0 || o.shallow + o.deep < 1)
        throw std::invalid_argument("bessel series: empty basis");
    Basis b{o.shallow, o.deep, a, h, {}};
    for (int j = 1; j <= o.deep; ++j)
        b.e.push_back(bessel_derivative_root(1, j));
    const int n = b.size();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), S = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd f(n), fr(n), fz(n);
    // Volume integrals with the FEM's element rules for m = 1 (collapsed at the axis).
    // The lower triangle summed point by point (no temporaries: the outer products of the
    // expression form each allocated a matrix per quadrature point), mirrored after.
    std::vector<fem::ElementPoint> points;
    for (std::size_t e = 0; e < V.element_count(); ++e) {
        fem::element_points(V, e, 1, points, fem::PointData::geometry);
        for (const auto& ep : points) {
            b.eval(ep.r, ep.z, f, fr, fz);
            const double w = ep.weight * ep.r, w_axial = w / (ep.r * ep.r);
            for (int j = 0; j < n; ++j)
                for (int i = j; i < n; ++i)
                    K(i, j) += w * (fr[i] * fr[j] + fz[i] * fz[j]) + w_axial * f[i] * f[j];
        }
    }
    for (int j = 0; j < n; ++j)
        for (int i = j + 1; i < n; ++i)
            K(j, i) = K(i, j);
    const EdgeValues surface = edge_values(V, mesh::BoundaryTag::free_surface, b);
    const EdgeValues wall = edge_values(V, mesh::BoundaryTag::wall, b);
    for (std::size_t i = 0; i < surface.r.size(); ++i) {
        const auto fi = surface.f.row(static_cast<Eigen::Index>(i)).transpose();
        S.noalias() += surface.w[i] * std::abs(surface.dr[i]) * surface.r[i] * fi * fi.transpose();
    }
    // The basis is nearly dependent on F (odd powers approximate J_1), so S is nearly singular,
    // but K is positive definite (for m = 1 no function of the basis has zero energy): solve
    // S c = mu K c, mu = 1/kappa, whose largest mu are the lowest kappa. Near-null directions of
    // S only produce mu near 0 (kappa near infinity), never a spurious low mode.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(S, K);
    if (ge.info() != Eigen::Success)
        throw std::runtime_error("bessel series: the Ritz stiffness is not positive definite");
    BesselSeriesResult res;
    const Eigen::VectorXd mu = ge.eigenvalues();
    constexpr double rank_tolerance = 1e-13;
    for (int i = 0; i < n; ++i)
        res.rank += mu[i] > rank_tolerance * mu[n - 1];
    const int modes = std::min(o.modes, res.rank);
    for (int k = 0; k < modes; ++k) {
        BesselSeriesMode m;
        m.kappa = 1.0 / mu[n - 1 - k];
        m.coefficients = ge.eigenvectors().col(n - 1 - k);
        // The analog integrals of physics.md section 3 for Psi = sum c_j f_j.
        double X = 0, N = 0, Bw = 0;
        const Eigen::VectorXd psi_surface = surface.f * m.coefficients,
                              psi_wall = wall.f * m.coefficients;
        for (std::size_t i = 0; i < surface.r.size(); ++i) {
            const double w = surface.w[i], r = surface.r[i], dr = surface.dr[i];
            const double psi = psi_surface[static_cast<Eigen::Index>(i)];
            X += w * std::abs(dr) * r * r * psi;
            N += w * std::abs(dr) * r * psi * psi;
        }
        for (std::size_t i = 0; i < wall.r.size(); ++i)
            Bw += -wall.w[i] * wall.r[i] * wall.r[i] * wall.dr[i] *
                  psi_wall[static_cast<Eigen::Index>(i)];
        X *= pi, N *= pi, Bw *= pi;
        m.mass = rho * m.kappa * X * X / N;
        m.depth = 2.0 / m.kappa * (1.0 + Bw / X);
        res.modes.push_back(m);
    }
    return res;
}

} // namespace slosh::verify
