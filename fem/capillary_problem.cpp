#include "fem/capillary_problem.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>

#include "fem/condensed_factor.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

std::string to_string(ContactLine c) {
    return c == ContactLine::free ? "free" : "pinned";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

// The contact data of each contact dof: SurfaceGeometry::contacts matched by nearness (each
// entry to exactly one dof), or the single-line fields for all.
std::vector<ContactPointData> contact_data(const FunctionSpace& V, const std::vector<int>& contact,
                                           const SurfaceGeometry& g) {
    if (g.contacts.empty())
        return std::vector<ContactPointData>(contact.size(),
                                             {0, 0, g.contact_angle, g.wall_curvature});
    if (g.contacts.size() != contact.size())
        throw std::invalid_argument("surface_operator: " + std::to_string(g.contacts.size()) +
                                    " contact points' data for " + std::to_string(contact.size()) +
                                    " contact points");
    std::vector<ContactPointData> out;
    std::vector<char> taken(g.contacts.size(), 0);
    for (int c : contact) {
        const auto& x = V.nodes()[static_cast<std::size_t>(c)];
        std::size_t best = 0;
        for (std::size_t k = 1; k < g.contacts.size(); ++k)
            if (std::hypot(g.contacts[k].r - x[0], g.contacts[k].z - x[1]) <
                std::hypot(g.contacts[best].r - x[0], g.contacts[best].z - x[1]))
                best = k;
        if (taken[best]++)
            throw std::invalid_argument(
                "surface_operator: two contact points take the data at r = " +
                sci(g.contacts[best].r) + " m");
        out.push_back(g.contacts[best]);
    }
    return out;
}

} // namespace

std::vector<int> contact_dofs(const FunctionSpace& V) {
    std::set<int> wall;
    for (const auto& e : V.boundary())
        if (e.tag == mesh::BoundaryTag::wall)
            wall.insert({e.dofs[0], e.dofs[1]});
    std::set<int> contact;
    for (const auto& e : V.boundary())
        if (e.tag == mesh::BoundaryTag::free_surface)
            for (int k : {0, 1})
                if (wall.contains(e.dofs[k]))
                    contact.insert(e.dofs[k]);
    return {contact.begin(), contact.end()};
}

SparseMatrix surface_operator(const FunctionSpace& V, int m, const CapillaryLiquid& liquid,
                              const SurfaceGeometry& geometry) {
    const int p = V.order();
    // On a straight edge the integrands are polynomials of degree 2p + 1 (r eta_s chi_s, r eta chi)
    // and, for m >= 1 with eta = 0 on the axis, 2p - 1 (eta chi / r): p + 4 Gauss points integrate
    // them exactly, as boundary_mass does.
    const LineRule g = gauss_legendre(p + 4);
    const int nn = p + 1;
    const double sigma = liquid.surface_tension, rho_g = liquid.density * liquid.axial_acceleration;
    const double m2 = static_cast<double>(m) * m;
    std::vector<Eigen::Triplet<double>> trip;
    std::array<double, max_order + 1> N{}, dN{};
    for (const auto& edge : V.boundary()) {
        if (edge.tag != mesh::BoundaryTag::free_surface)
            continue;
        double Se[max_order + 1][max_order + 1] = {};
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgePoint pt = V.edge_point(edge, g.x[q]);
            lagrange_edge(p, g.x[q], N.data(), dN.data());
            const double J = std::hypot(pt.dr, pt.dz); // ds / dt
            const SurfacePoint sp = geometry(pt.r, pt.z);
            const double w = g.w[q] * J * pt.r;
            const double potential =
                rho_g * std::cos(sp.psi) - sigma * (sp.k1 * sp.k1 + sp.k2 * sp.k2);
            for (int a = 0; a < nn; ++a)
                for (int b = 0; b < nn; ++b)
                    Se[a][b] +=
                        w * (sigma * (dN[a] * dN[b] / (J * J) + m2 * N[a] * N[b] / (pt.r * pt.r)) +
                             potential * N[a] * N[b]);
        }
        for (int a = 0; a < nn; ++a)
            for (int b = 0; b < nn; ++b)
                trip.emplace_back(edge.dofs[a], edge.dofs[b], Se[a][b]);
    }
    if (liquid.contact_line == ContactLine::free && sigma > 0) {
        // The displaced contact line stays on the wall and keeps its angle:
        //     d(eta)/ds + (k1 cot(theta) - k_w / sin(theta)) eta = 0
        // (docs/theory.md), a natural condition whose boundary term joins the weak form.
        // The same term at an inner line, with that line's angle and wall curvature (the inner
        // line's signs: docs/theory.md, "Annular free surfaces").
        const std::vector<int> contact = contact_dofs(V);
        const std::vector<ContactPointData> data = contact_data(V, contact, geometry);
        for (std::size_t i = 0; i < contact.size(); ++i) {
            const int c = contact[i];
            const auto& x = V.nodes()[static_cast<std::size_t>(c)];
            const SurfacePoint sp = geometry(x[0], x[1]);
            const double theta = data[i].contact_angle;
            const double chi = sp.k1 * std::cos(theta) / std::sin(theta) -
                               data[i].wall_curvature / std::sin(theta);
            trip.emplace_back(c, c, sigma * x[0] * chi);
        }
    }
    SparseMatrix S(V.size(), V.size());
    S.setFromTriplets(trip.begin(), trip.end());
    return S;
}

// Why dense on the surface: once the interior is eliminated (the surface-last factor's trailing
// block is the Schur complement Sigma of K on F), C^T K^-1 C = M_FE^T Sigma^-1 M_FE is a dense
// matrix of the surface size, and S is the surface operator there. The surface has a few hundred
// unknowns (P4 at the fine preset: 101 on a cylinder), so forming both and solving the dense
// symmetric-definite pencil costs less than the factorization of the mesh; a Lanczos iteration
// on the same operator would apply Sigma^-1 tens of times for five modes and gain nothing.
CapillaryResult capillary_modes(const FunctionSpace& V, const SparseMatrix& K, int m,
                                const CapillaryLiquid& liquid, const SurfaceGeometry& geometry,
                                int modes, const std::vector<Eigen::VectorXd>& neutral) {
    if (!(liquid.density > 0) || !(liquid.axial_acceleration >= 0) ||
        !(liquid.surface_tension >= 0) ||
        !(liquid.axial_acceleration > 0 || liquid.surface_tension > 0))
        throw std::invalid_argument("capillary_modes: needs density > 0, a_x >= 0, sigma >= 0 and "
                                    "a restoring force (a_x > 0 or sigma > 0)");
    if (m < 0 || modes < 1)
        throw std::invalid_argument("capillary_modes: order m >= 0 and at least one mode");
    if (m == 0 && !neutral.empty())
        throw std::invalid_argument("capillary_modes: neutral displacements for m >= 1 only");
    for (const auto& v : neutral)
        if (v.size() != V.size())
            throw std::invalid_argument(
                "capillary_modes: a neutral displacement of the wrong size");
    CapillaryResult res;
    const int n = V.size();
    const std::vector<int>& surface = V.surface_dofs();
    std::vector<char> on_surface(static_cast<std::size_t>(n), 0);
    for (int s : surface)
        on_surface[static_cast<std::size_t>(s)] = 1;

    // phi's fixed dofs: the axis for m >= 1 (phi = 0 there). For m = 0, K's null space is the
    // constants; phi = 0 at one dof off the surface removes it. That changes nothing for an
    // admissible eta (int_F eta r ds = 0): K phi = C eta is then consistent, its equation at the
    // held dof follows from the others (their sum is 1^T (K phi - C eta) = 0), so the reduced
    // solution solves the whole system, a constant apart, which C^T does not see on admissible
    // test functions.
    std::vector<int> phi_index(static_cast<std::size_t>(n), 0);
    if (m >= 1) {
        for (int a : V.axis_dofs())
            phi_index[static_cast<std::size_t>(a)] = -1;
    } else {
        const auto off = std::find(on_surface.begin(), on_surface.end(), 0);
        if (off == on_surface.end())
            throw std::invalid_argument("capillary_modes: the mesh has no dof off the surface");
        phi_index[static_cast<std::size_t>(off - on_surface.begin())] = -1;
    }
    int n_free = 0;
    for (auto& i : phi_index)
        i = i < 0 ? -1 : n_free++;
    std::vector<int> phi_surface, phi_surface_full; // free index, full index
    for (int s : surface)
        if (phi_index[static_cast<std::size_t>(s)] >= 0)
            phi_surface.push_back(phi_index[static_cast<std::size_t>(s)]),
                phi_surface_full.push_back(s);
    // eta's dofs: the surface off the axis (m >= 1), less the contact points when pinned.
    std::vector<char> eta_held(static_cast<std::size_t>(n), 0);
    if (m >= 1)
        for (int a : V.axis_dofs())
            eta_held[static_cast<std::size_t>(a)] = 1;
    if (liquid.contact_line == ContactLine::pinned)
        for (int c : contact_dofs(V))
            eta_held[static_cast<std::size_t>(c)] = 1;
    std::vector<int> eta_dofs;
    for (int s : surface)
        if (!eta_held[static_cast<std::size_t>(s)])
            eta_dofs.push_back(s);
    const int ne = static_cast<int>(eta_dofs.size()), nfp = static_cast<int>(phi_surface.size());
    const int admissible = ne - (m == 0 ? 1 : 0) - static_cast<int>(neutral.size());
    if (admissible < modes + 1) {
        res.status = EigenStatus::too_few_dofs;
        res.message = "the free surface has " + std::to_string(admissible) +
                      " admissible unknowns, fewer than " + std::to_string(modes) +
                      " modes need; refine the mesh";
        return res;
    }
    if (ne > max_capillary_surface_unknowns) {
        res.status = EigenStatus::too_few_dofs;
        res.message = "the free surface has " + std::to_string(ne) + " unknowns, more than the " +
                      std::to_string(max_capillary_surface_unknowns) +
                      " the dense capillary eigenproblem takes; use a coarser surface mesh";
        return res;
    }

    const auto t0 = Clock::now();
    const SparseMatrix Kf = restrict_to(K, phi_index, n_free);
    const CondensedFactor factor(Kf, phi_surface);
    res.factor_seconds = seconds_since(t0);
    if (factor.outcome() != FactorOutcome::success) {
        res.status = factor.outcome() == FactorOutcome::out_of_memory
                         ? EigenStatus::out_of_memory
                         : EigenStatus::factorization_failed;
        res.message = factor.outcome() == FactorOutcome::out_of_memory
                          ? "out of memory in the Cholesky factorization of K (" +
                                std::to_string(n_free) + " unknowns): use a coarser mesh"
                          : "Cholesky factorization of K failed (matrix not positive definite)";
        return res;
    }
    const auto t1 = Clock::now();
    const SparseMatrix M = surface_mass(V);
    const SparseMatrix S = surface_operator(V, m, liquid, geometry);
    std::vector<int> eta_of(static_cast<std::size_t>(n), -1),
        phis_of(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < ne; ++k)
        eta_of[static_cast<std::size_t>(eta_dofs[k])] = k;
    for (int k = 0; k < nfp; ++k)
        phis_of[static_cast<std::size_t>(phi_surface_full[k])] = k;
    // B = C restricted: rows phi's surface dofs, columns eta's. Sd = S on eta's dofs.
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nfp, ne), Sd = Eigen::MatrixXd::Zero(ne, ne);
    Eigen::VectorXd volume = Eigen::VectorXd::Zero(ne); // int_F N_i r ds
    for (Eigen::Index j = 0; j < M.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(M, j); it; ++it) {
            const int e = eta_of[static_cast<std::size_t>(it.col())];
            const int f = phis_of[static_cast<std::size_t>(it.row())];
            if (e >= 0 && f >= 0)
                B(f, e) = it.value();
            const int ei = eta_of[static_cast<std::size_t>(it.row())];
            if (ei >= 0)
                volume[ei] += it.value();
        }
    for (Eigen::Index j = 0; j < S.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(S, j); it; ++it) {
            const int a = eta_of[static_cast<std::size_t>(it.row())],
                      b = eta_of[static_cast<std::size_t>(it.col())];
            if (a >= 0 && b >= 0)
                Sd(a, b) = it.value();
        }
    const Eigen::MatrixXd Z = factor.solve_surface(B);
    Eigen::MatrixXd A = B.transpose() * Z;
    A = 0.5 * (A + A.transpose()).eval(); // symmetric to rounding; the solver reads one triangle
    // The admissible eta are the complement of the constraints, Q's columns: for m = 0 the
    // volume kept, and A-orthogonality to each neutral mode (the modes of non-zero frequency are
    // A-orthogonal to a null vector of S: lambda u^T A v = u^T S v = 0).
    std::vector<Eigen::VectorXd> constraints;
    if (m == 0)
        constraints.push_back(volume);
    for (const auto& v : neutral) {
        Eigen::VectorXd ve(ne);
        for (int k = 0; k < ne; ++k)
            ve[k] = v[eta_dofs[k]];
        const double a = ve.dot(A * ve);
        if (!(a > 0)) {
            res.status = EigenStatus::not_converged;
            res.message = "a neutral displacement of m=" + std::to_string(m) +
                          " is zero on the free surface's unknowns";
            return res;
        }
        res.neutral_omega2.push_back(ve.dot(Sd * ve) / (liquid.density * a));
        constraints.push_back(A * ve);
    }
    Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(ne, ne);
    if (!constraints.empty()) {
        Eigen::MatrixXd Cm(ne, static_cast<Eigen::Index>(constraints.size()));
        for (std::size_t k = 0; k < constraints.size(); ++k)
            Cm.col(static_cast<Eigen::Index>(k)) = constraints[k];
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(Cm);
        Q = Eigen::MatrixXd(qr.householderQ()).rightCols(ne - Cm.cols());
    }
    const Eigen::MatrixXd Ar = Q.transpose() * A * Q, Sr = Q.transpose() * Sd * Q;
    Eigen::LLT<Eigen::MatrixXd> sllt(Sr);
    if (sllt.info() != Eigen::Success) {
        res.status = EigenStatus::factorization_failed;
        res.message = "the surface operator S is not positive definite on the admissible "
                      "displacements (m=" +
                      std::to_string(m) +
                      "): the meniscus is not a stable equilibrium at this contact line condition, "
                      "or it has a zero-frequency mode (a symmetry of the static configuration) "
                      "that the discretisation puts below zero";
        res.solve_seconds = seconds_since(t1);
        return res;
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(
        Ar, Sr, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (ges.info() != Eigen::Success) {
        res.status = EigenStatus::not_converged;
        res.message = "the dense surface eigenproblem did not converge";
        res.solve_seconds = seconds_since(t1);
        return res;
    }
    const Eigen::VectorXd mu = ges.eigenvalues(); // ascending: the last are the lowest omega
    const int nr = static_cast<int>(mu.size());
    const double mu_max = mu[nr - 1];
    constexpr double residual_limit = 1e-8;
    for (int k = 0; k < modes; ++k) {
        const double mk = mu[nr - 1 - k];
        // A is positive definite on the admissible eta (B has full column rank there): a mu at
        // rounding level of the largest is a numerical failure, not a mode.
        if (!(mk > 1e-13 * mu_max) || !std::isfinite(mk)) {
            res.status = EigenStatus::not_converged;
            res.message = "mode " + std::to_string(k + 1) + " of m=" + std::to_string(m) +
                          " has a non-positive eigenvalue " + sci(mk);
            res.modes.clear();
            return res;
        }
        Eigen::VectorXd e = Q * ges.eigenvectors().col(nr - 1 - k);
        // The residual on the admissible space (Q^T: the m = 0 volume constraint's complement).
        const Eigen::VectorXd Ae = Q.transpose() * (A * e), Se = Q.transpose() * (Sd * e);
        CapillaryMode md;
        md.m = m;
        md.n = k + 1;
        md.omega2 = 1.0 / (liquid.density * mk);
        md.residual = (Ae - mk * Se).norm() / (Ae.norm() + mk * Se.norm());
        if (!(md.residual <= residual_limit)) {
            res.status = EigenStatus::not_converged;
            res.message = "mode " + std::to_string(k + 1) + " of m=" + std::to_string(m) +
                          " has relative residual " + sci(md.residual) + " (limit " +
                          sci(residual_limit) + ")";
            res.modes.clear();
            return res;
        }
        md.eta = Eigen::VectorXd::Zero(n);
        for (int i = 0; i < ne; ++i)
            md.eta[eta_dofs[i]] = e[i];
        // phi = K^-1 C eta over the whole mesh.
        const Eigen::VectorXd c_eta = M * md.eta;
        Eigen::VectorXd rhs(n_free);
        for (int i = 0; i < n; ++i)
            if (phi_index[static_cast<std::size_t>(i)] >= 0)
                rhs[phi_index[static_cast<std::size_t>(i)]] = c_eta[i];
        const Eigen::VectorXd x = factor.solve(rhs);
        md.phi = Eigen::VectorXd::Zero(n);
        for (int i = 0; i < n; ++i)
            if (phi_index[static_cast<std::size_t>(i)] >= 0)
                md.phi[i] = x[phi_index[static_cast<std::size_t>(i)]];
        if (m == 0) { // the constant that makes int_F phi r ds = 0
            const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
            md.phi -= (ones.dot(M * md.phi) / ones.dot(M * ones)) * ones;
        }
        const double norm = std::sqrt(md.eta.dot(M * md.eta));
        Eigen::Index peak = 0;
        md.eta.cwiseAbs().maxCoeff(&peak);
        const double scale = (md.eta[peak] < 0 ? -1.0 : 1.0) / norm;
        md.eta *= scale;
        md.phi *= scale;
        if (!md.eta.allFinite() || !md.phi.allFinite() || !std::isfinite(md.omega2)) {
            res.status = EigenStatus::not_converged;
            res.message =
                "mode " + std::to_string(k + 1) + " of m=" + std::to_string(m) + " is not finite";
            res.modes.clear();
            return res;
        }
        res.modes.push_back(std::move(md));
    }
    res.solve_seconds = seconds_since(t1);
    res.status = EigenStatus::converged;
    return res;
}

namespace {

// The lateral moment of the displaced volume, X = pi int_F r eta r ds, and M eta (M the surface
// mass int_F N_i N_j r ds): r is in the isoparametric space, so r^T M eta is X / pi exactly.
double lateral_moment(const FunctionSpace& V, const Eigen::VectorXd& eta, Eigen::VectorXd* Meta) {
    Eigen::VectorXd r(V.size());
    for (int i = 0; i < V.size(); ++i)
        r[i] = V.nodes()[static_cast<std::size_t>(i)][0];
    Eigen::VectorXd m = surface_mass(V) * eta;
    const double X = std::numbers::pi * r.dot(m);
    if (Meta)
        *Meta = std::move(m);
    return X;
}

} // namespace

double capillary_slosh_mass(const FunctionSpace& V, const CapillaryMode& mode, double density) {
    if (mode.m != 1)
        throw std::invalid_argument("capillary_slosh_mass: an m = 1 mode");
    Eigen::VectorXd Meta;
    const double X = lateral_moment(V, mode.eta, &Meta);
    const double mu = density * std::numbers::pi * mode.phi.dot(Meta);
    if (!(mu > 0))
        throw std::runtime_error("capillary_slosh_mass: the mode's kinetic mass is not positive");
    return density * density * X * X / mu;
}

double capillary_slosh_mass_height(const FunctionSpace& V, const CapillaryMode& mode) {
    if (mode.m != 1)
        throw std::invalid_argument("capillary_slosh_mass_height: an m = 1 mode");
    const double X = lateral_moment(V, mode.eta, nullptr);
    // The angular momentum of the contents about the y axis per unit velocity,
    // pi oint phi (z n_r - r n_z) r ds; along the counter-clockwise boundary n_r ds = dz dt and
    // n_z ds = -dr dt, so the integrand is phi r (z dz + r dr) dt. On an isoparametric edge of
    // order p it has degree 4p - 1 in t: 2p + 1 Gauss points integrate it exactly.
    const LineRule g = gauss_legendre(2 * V.order() + 1);
    double moment = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag == mesh::BoundaryTag::axis)
            continue; // r = 0 there
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            const EdgePoint p = V.edge_point(e, g.x[q]);
            moment += g.w[q] * p.value(e, mode.phi, V.order()) * p.r * (p.z * p.dz + p.r * p.dr);
        }
    }
    moment *= std::numbers::pi;
    if (!(std::abs(X) > 0) || !std::isfinite(moment))
        throw std::runtime_error("capillary_slosh_mass_height: the mode has no lateral force");
    return moment / X;
}

} // namespace slosh::fem
