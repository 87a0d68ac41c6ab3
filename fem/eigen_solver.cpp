#include "fem/eigen_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "fem/cholmod_quiet.hpp"
#include "fem/condensed_factor.hpp"
#include "fem/out_of_memory.hpp"

namespace slosh::fem {

std::string to_string(EigenStatus s) {
    switch (s) {
    case EigenStatus::converged:
        return "converged";
    case EigenStatus::not_converged:
        return "not converged";
    case EigenStatus::factorization_failed:
        return "factorization failed";
    case EigenStatus::too_few_dofs:
        return "too few free-surface unknowns";
    case EigenStatus::out_of_memory:
        return "out of memory";
    }
    return "?";
}

std::string to_string(Ordering o) {
    switch (o) {
    case Ordering::surface_last:
        return "surface-last";
    case Ordering::amd:
        return "amd";
    case Ordering::metis:
        return "metis";
    case Ordering::nested_dissection:
        return "nesdis";
    case Ordering::automatic:
        return "auto";
    }
    return "?";
}

std::string to_string(Factorization f) {
    return f == Factorization::simplicial ? "simplicial" : "supernodal";
}

namespace {

// Eigen's CHOLMOD wrapper with its factor in reach, for the subset solves of SurfaceSolve.
class Cholesky : public Eigen::CholmodDecomposition<SparseMatrix> {
  public:
    cholmod_factor* factor() const { return m_cholmodFactor; }
};

// One ordering only (nmethods = 1): CHOLMOD's default (nmethods = 0) tries AMD and, when the fill
// is high, METIS too, paying for both orderings.
void configure(Cholesky& chol, const EigenOptions& o) {
    chol.setMode(o.factorization == Factorization::simplicial ? Eigen::CholmodSimplicialLLt
                                                              : Eigen::CholmodSupernodalLLt);
    cholmod_common& c = chol.cholmod();
    if (o.ordering == Ordering::automatic) {
        c.nmethods = 0;
        return;
    }
    c.nmethods = 1;
    c.method[0].ordering = o.ordering == Ordering::amd     ? CHOLMOD_AMD
                           : o.ordering == Ordering::metis ? CHOLMOD_METIS
                                                           : CHOLMOD_NESDIS;
    c.postorder = 1;
}

using Clock = std::chrono::steady_clock;
// Residuals and tolerances span many decades: %g, never %f (which prints 1e-9 as 0.000000).
std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Thrown out of the Lanczos iteration when a solve with the factor failed.
struct SolveFailed {
    bool out_of_memory;
};

// x_F = [A^-1 b]_F for a b that vanishes off the free surface F, with the simplicial factor
// A = P^T L L^T P. The forward solve L y = P b makes non-zero only the rows F reaches through the
// columns of L (each column's rows lie below it: one ascending pass finds them), and the back
// solve of an F row reads only rows it reaches: both solves run on those columns alone (a quarter
// of a P5 cylinder's factor, an eighth of a P4 one's at size 0.02), reading CHOLMOD's factor in
// place, with no allocation. The Lanczos products need no more. (CHOLMOD 3.0's own subset solve,
// cholmod_solve2 with Bset, is as fast but writes into its pattern workspace before it checks that
// the workspace was allocated: it crashed when memory ran out, test
// CholmodMemory.EigenSolverReportsOutOfMemoryAtEveryAllocation.)
class SurfaceSolve {
  public:
    SurfaceSolve(const Cholesky& A, const std::vector<int>& surf) {
        const cholmod_factor* L = A.factor();
        if (L->is_super || !L->is_ll)
            throw std::logic_error("SurfaceSolve: needs a simplicial LL' factor");
        const int n = static_cast<int>(L->n);
        m_p = static_cast<const int*>(L->p);
        m_i = static_cast<const int*>(L->i);
        m_x = static_cast<const double*>(L->x);
        m_nz = static_cast<const int*>(L->nz);
        const auto* perm = static_cast<const int*>(L->Perm);
        std::vector<int> position(n);
        for (int k = 0; k < n; ++k)
            position[perm ? perm[k] : k] = k;
        std::vector<char> reached(n, 0);
        m_surface_position.reserve(surf.size());
        for (int s : surf) {
            m_surface_position.push_back(position[s]);
            reached[position[s]] = 1;
        }
        for (int j = 0; j < n; ++j)
            if (reached[j]) {
                m_reach.push_back(j);
                for (int q = m_p[j] + 1; q < m_p[j] + m_nz[j]; ++q)
                    reached[m_i[q]] = 1;
            }
        m_y.assign(n, 0.0);
    }

    // b_F and x_F indexed like `surf`.
    void solve(const Eigen::VectorXd& bf, Eigen::VectorXd& xf) {
        for (int j : m_reach)
            m_y[j] = 0.0;
        for (std::size_t k = 0; k < m_surface_position.size(); ++k)
            m_y[m_surface_position[k]] = bf[k];
        for (int j : m_reach) { // L y = P b (the diagonal is each column's first entry)
            const int q0 = m_p[j], q1 = q0 + m_nz[j];
            const double yj = m_y[j] /= m_x[q0];
            for (int q = q0 + 1; q < q1; ++q)
                m_y[m_i[q]] -= m_x[q] * yj;
        }
        for (auto it = m_reach.rbegin(); it != m_reach.rend(); ++it) { // L^T (P x) = y
            const int j = *it, q0 = m_p[j], q1 = q0 + m_nz[j];
            double yj = m_y[j];
            for (int q = q0 + 1; q < q1; ++q)
                yj -= m_x[q] * m_y[m_i[q]];
            m_y[j] = yj / m_x[q0];
        }
        for (std::size_t k = 0; k < m_surface_position.size(); ++k)
            xf[k] = m_y[m_surface_position[k]];
    }

  private:
    const int *m_p, *m_i, *m_nz;
    const double* m_x;
    std::vector<int> m_surface_position, m_reach; // in the factor's order; m_reach ascending
    std::vector<double> m_y;
};

// y = B^T [A^-1]_FF B x on the free-surface unknowns, optionally with the constant projected out.
class SurfaceOperator {
  public:
    using Scalar = double;

    // With `condensed` the operator needs only its factor's surface block; otherwise each
    // application solves with the whole factor `A`.
    SurfaceOperator(const Cholesky* A, const CondensedFactor* condensed,
                    const Eigen::SimplicialLLT<SparseMatrix>& Sff, const std::vector<int>& surf,
                    int n_free, const Eigen::VectorXd* deflate, SurfaceSolve* subset = nullptr)
        : m_A(A), m_condensed(condensed), m_S(Sff), m_surf(surf), m_n(n_free), m_deflate(deflate),
          m_subset(subset) {}

    Eigen::Index rows() const { return static_cast<Eigen::Index>(m_surf.size()); }
    Eigen::Index cols() const { return rows(); }

    // B y = P^T L y where Sff = P^T L L^T P.
    Eigen::VectorXd apply_B(const Eigen::VectorXd& y) const {
        Eigen::VectorXd ly = m_S.matrixL() * y;
        return m_S.permutationPinv() * ly;
    }
    Eigen::VectorXd apply_Bt(const Eigen::VectorXd& x) const {
        Eigen::VectorXd px = m_S.permutationP() * x;
        return m_S.matrixU() * px;
    }
    // Full free-dof solutions A^-1 pad(B y), one a column of Y: with the whole factor, one solve
    // of all the columns, which reads L once for them all.
    Eigen::MatrixXd lift(const Eigen::MatrixXd& Y) const {
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m_n, Y.cols());
        for (Eigen::Index k = 0; k < Y.cols(); ++k) {
            const Eigen::VectorXd by = apply_B(Y.col(k));
            for (std::size_t i = 0; i < m_surf.size(); ++i)
                rhs(m_surf[i], k) = by[i];
        }
        if (m_condensed) {
            for (Eigen::Index k = 0; k < Y.cols(); ++k)
                rhs.col(k) = m_condensed->solve(rhs.col(k));
            return rhs;
        }
        Eigen::MatrixXd x = m_A->solve(rhs);
        // A failed cholmod_solve leaves x unwritten and only sets info(); its status says why
        // (reading it needs the non-const accessor, nothing is changed).
        if (m_A->info() != Eigen::Success)
            throw SolveFailed{const_cast<Cholesky*>(m_A)->cholmod().status ==
                              CHOLMOD_OUT_OF_MEMORY};
        return x;
    }
    void perform_op(const double* x_in, double* y_out) const {
        Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
        if (m_deflate)
            y -= m_deflate->dot(y) * (*m_deflate);
        Eigen::VectorXd zf(rows());
        if (m_condensed) {
            zf = m_condensed->solve_surface(apply_B(y));
        } else if (m_subset) {
            m_subset->solve(apply_B(y), zf);
        } else {
            const Eigen::VectorXd z = lift(y).col(0);
            for (std::size_t i = 0; i < m_surf.size(); ++i)
                zf[i] = z[m_surf[i]];
        }
        Eigen::VectorXd out = apply_Bt(zf);
        if (m_deflate)
            out -= m_deflate->dot(out) * (*m_deflate);
        Eigen::Map<Eigen::VectorXd>(y_out, rows()) = out;
    }

  private:
    const Cholesky* m_A;
    const CondensedFactor* m_condensed;
    const Eigen::SimplicialLLT<SparseMatrix>& m_S;
    const std::vector<int>& m_surf;
    int m_n;
    const Eigen::VectorXd* m_deflate;
    SurfaceSolve* m_subset;
};

// K - sigma S, entry by entry as Eigen's difference computes it (k - sigma s, and k where S has no
// entry), but in K's own pattern when it holds S's (the surface mass couples the nodes of one
// element's edge, which K couples too): a copy and a pass over S, where the general expression
// merged the two patterns column by column.
SparseMatrix shifted(const SparseMatrix& K, double sigma, const SparseMatrix& S) {
    SparseMatrix A = K;
    if (!A.isCompressed() || !S.isCompressed())
        return K - sigma * S;
    for (Eigen::Index j = 0; j < S.outerSize(); ++j) {
        const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[j];
        const int* end = A.innerIndexPtr() + A.outerIndexPtr()[j + 1];
        for (SparseMatrix::InnerIterator it(S, j); it; ++it) {
            const int* at = std::lower_bound(begin, end, static_cast<int>(it.row()));
            if (at == end || *at != it.row())
                return K - sigma * S; // S has an entry K does not: the general difference
            A.valuePtr()[at - A.innerIndexPtr()] -= sigma * it.value();
        }
    }
    return A;
}

// (A X^T)^T for a symmetric A and the rows of X, in one pass over A: column j of A is row j, so
// entry (k, j) is the sum over A's rows i of A_ij X_ki, in ascending i, the products and the
// order in which A * x sums them for each row of X (bit for bit, A's stored triangles being
// equal). Ten sparse products, one per mode, read A ten times.
Eigen::MatrixXd symmetric_times(const SparseMatrix& A, const Eigen::MatrixXd& X) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(X.rows(), A.cols());
    for (Eigen::Index j = 0; j < A.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(A, j); it; ++it)
            out.col(j) += it.value() * X.col(it.row());
    return out;
}

EigenResult lowest_modes_or_throw(const SparseMatrix& K, const SparseMatrix& S,
                                  const std::vector<int>& fixed, const std::vector<int>& surface,
                                  double length_scale, const EigenOptions& o) {
    EigenResult res;
    const int n = static_cast<int>(K.rows());
    // Free dof numbering.
    std::vector<int> free_of(n, 0);
    for (int f : fixed)
        free_of[f] = -1;
    int n_free = 0;
    for (int i = 0; i < n; ++i)
        if (free_of[i] == 0)
            free_of[i] = n_free++;
        else
            free_of[i] = -1;
    std::vector<int> full_of(n_free);
    for (int i = 0; i < n; ++i)
        if (free_of[i] >= 0)
            full_of[free_of[i]] = i;
    std::vector<int> surf; // free-dof indices of surface dofs
    for (int s : surface)
        if (free_of[s] >= 0)
            surf.push_back(free_of[s]);
    const int nf = static_cast<int>(surf.size());
    const int nev = o.modes;
    if (nev < 1 || nf < nev + 2 + (o.deflate_constant ? 1 : 0)) {
        res.status = EigenStatus::too_few_dofs;
        res.message = "the free surface has " + std::to_string(nf) + " unknowns, fewer than " +
                      std::to_string(nev) + " modes need; refine the mesh";
        return res;
    }

    const SparseMatrix Kf = restrict_to(K, free_of, n_free), Sf = restrict_to(S, free_of, n_free);
    const double sigma = o.relative_shift / length_scale;

    const auto t0 = Clock::now();
    SparseMatrix A = shifted(Kf, sigma, Sf);
    Cholesky chol;
    std::shared_ptr<CondensedFactor> condensed;
    FactorOutcome factored;
    if (o.ordering == Ordering::surface_last) {
        condensed = std::make_shared<CondensedFactor>(A, surf, o.analyses);
        factored = condensed->outcome();
    } else {
        configure(chol, o);
        silence_cholmod(chol);
        factored = factorize_checked(chol, A);
    }
    // The surface block of S: positive definite on the surface dofs (weight r > 0 a.e.).
    std::vector<int> surface_of(n_free, -1);
    for (int i = 0; i < nf; ++i)
        surface_of[surf[i]] = i;
    const SparseMatrix Sff = restrict_to(Sf, surface_of, nf);
    Eigen::SimplicialLLT<SparseMatrix> sllt(Sff);
    res.factor_seconds = seconds_since(t0);
    if (factored != FactorOutcome::success || sllt.info() != Eigen::Success) {
        res.status = factored == FactorOutcome::out_of_memory ? EigenStatus::out_of_memory
                                                              : EigenStatus::factorization_failed;
        res.message = factored == FactorOutcome::out_of_memory
                          ? "out of memory in the Cholesky factorization of K - sigma S (" +
                                std::to_string(n_free) + " unknowns): use a coarser mesh"
                      : factored == FactorOutcome::failed
                          ? "Cholesky factorization of K - sigma S failed (matrix not positive "
                            "definite)"
                          : "Cholesky factorization of the free-surface mass failed";
        return res;
    }

    const auto t1 = Clock::now();
    Eigen::VectorXd constant;
    if (o.deflate_constant) {
        Eigen::VectorXd ones = Eigen::VectorXd::Ones(nf);
        SurfaceOperator tmp(&chol, condensed.get(), sllt, surf, n_free, nullptr);
        constant = tmp.apply_Bt(ones);
        constant.normalize();
    }
    std::unique_ptr<SurfaceSolve> subset;
    if (!condensed && o.factorization == Factorization::simplicial)
        subset = std::make_unique<SurfaceSolve>(chol, surf);
    SurfaceOperator op(&chol, condensed.get(), sllt, surf, n_free,
                       o.deflate_constant ? &constant : nullptr, subset.get());
    // Lanczos basis size: the fewest operator applications (solves with the factor) for the
    // first five modes of the LWT LO2 tank at 100, 300 and 500 in, P2-P4 (5,931-23,333 unknowns,
    // 116-232 surface unknowns): nev + 8 takes 30, nev + 20 took 42; below 2 nev + 1 Spectra's
    // restarts multiply.
    constexpr int extra_basis = 8;
    const int ncv = std::min(nf, std::max(2 * nev + 1, nev + extra_basis));
    Spectra::SymEigsSolver<SurfaceOperator> eigs(op, nev, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestAlge, o.max_iterations, o.tolerance,
                 Spectra::SortRule::LargestAlge);
    res.iterations = static_cast<int>(eigs.num_iterations());
    res.operations = static_cast<int>(eigs.num_operations());
    if (eigs.info() != Spectra::CompInfo::Successful) {
        res.status = EigenStatus::not_converged;
        res.message =
            "Lanczos iteration did not converge: " + std::to_string(eigs.num_iterations()) +
            " restarts, tolerance " + sci(o.tolerance);
        res.solve_seconds = seconds_since(t1);
        return res;
    }
    const Eigen::VectorXd nu = eigs.eigenvalues();
    const Eigen::MatrixXd Y = eigs.eigenvectors();
    res.vectors.resize(n, nev);
    Eigen::MatrixXd Xf(nev, n_free); // the modes on the free dofs, one a row
    const Eigen::MatrixXd lifted = op.lift(Y);
    for (int k = 0; k < nev; ++k) {
        const double kappa = sigma + 1.0 / nu[k];
        Eigen::VectorXd xf = lifted.col(k);
        // Normalise s(x, x) = 1; sign: the largest surface value is positive (deterministic).
        xf /= std::sqrt(xf.dot(Sf * xf));
        int peak = surf[0];
        for (int s : surf)
            if (std::abs(xf[s]) > std::abs(xf[peak]))
                peak = s;
        if (xf[peak] < 0)
            xf = -xf;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        for (int i = 0; i < n_free; ++i)
            x[full_of[i]] = xf[i];
        res.kappa.push_back(kappa);
        res.vectors.col(k) = x;
        Xf.row(k) = xf;
    }
    const Eigen::MatrixXd KX = symmetric_times(Kf, Xf);
    for (int k = 0; k < nev; ++k) {
        const Eigen::VectorXd kx = KX.row(k).transpose(), sx = Sf * Xf.row(k).transpose();
        res.residuals.push_back((kx - res.kappa[k] * sx).norm() /
                                (kx.norm() + std::abs(res.kappa[k]) * sx.norm()));
    }
    res.solve_seconds = seconds_since(t1);
    // Guard rails: every value finite, ascending, residuals and S-orthogonality at the level the
    // Lanczos tolerance promises. A failure here is reported, never passed on.
    constexpr double residual_limit = 1e-8, orthogonality_limit = 1e-8;
    for (int k = 0; k < nev; ++k) {
        if (!std::isfinite(res.kappa[k]) || !res.vectors.col(k).allFinite()) {
            res.status = EigenStatus::not_converged;
            res.message = "mode " + std::to_string(k + 1) + " is not finite";
            return res;
        }
        if (k > 0 && res.kappa[k] < res.kappa[k - 1]) {
            res.status = EigenStatus::not_converged;
            res.message = "eigenvalues out of order at mode " + std::to_string(k + 1);
            return res;
        }
        if (!(res.kappa[k] > 0)) {
            res.status = EigenStatus::not_converged;
            res.message = "non-positive eigenvalue " + sci(res.kappa[k]) + " 1/m at mode " +
                          std::to_string(k + 1);
            return res;
        }
        if (res.residuals[k] > residual_limit) {
            res.status = EigenStatus::not_converged;
            res.message = "mode " + std::to_string(k + 1) + " has relative residual " +
                          sci(res.residuals[k]) + " (limit " + sci(residual_limit) + ")";
            return res;
        }
    }
    const Eigen::MatrixXd G = res.vectors.transpose() * (S * res.vectors);
    res.orthogonality = (G - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff();
    if (res.orthogonality > orthogonality_limit) {
        res.status = EigenStatus::not_converged;
        res.message = "loss of S-orthogonality between modes: " + sci(res.orthogonality);
        return res;
    }
    res.status = EigenStatus::converged;
    if (condensed) {
        res.factor = condensed;
        res.factor_rows = free_of;
    }
    return res;
}

} // namespace

EigenResult lowest_modes(const SparseMatrix& K, const SparseMatrix& S,
                         const std::vector<int>& fixed, const std::vector<int>& surface,
                         double length_scale, const EigenOptions& o) {
    try {
        return lowest_modes_or_throw(K, S, fixed, surface, length_scale, o);
    } catch (const SolveFailed& f) {
        EigenResult res;
        res.status = f.out_of_memory ? EigenStatus::out_of_memory : EigenStatus::not_converged;
        res.message = f.out_of_memory ? "out of memory in a solve with the Cholesky factor of K - "
                                        "sigma S (" +
                                            std::to_string(K.rows()) +
                                            " unknowns): use a coarser mesh"
                                      : "a solve with the Cholesky factor of K - sigma S failed";
        return res;
    }
}

} // namespace slosh::fem
