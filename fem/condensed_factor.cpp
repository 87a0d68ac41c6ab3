#include "fem/condensed_factor.hpp"

#include <cholmod.h>

#include <Eigen/CholmodSupport>

#include <algorithm>

namespace slosh::fem {

namespace {

// CHOLMOD's workspace for one factorization, released on every path out.
struct Common {
    cholmod_common c;
    Common() {
        cholmod_start(&c);
        c.print = 0; // failures are reported through the outcome (fem/cholmod_quiet.hpp)
    }
    ~Common() { cholmod_finish(&c); }
    FactorOutcome failure() const {
        return c.status == CHOLMOD_OUT_OF_MEMORY ? FactorOutcome::out_of_memory
                                                 : FactorOutcome::failed;
    }
};

} // namespace

CondensedAnalysis::CondensedAnalysis(const SparseMatrix& lower, const std::vector<int>& surface)
    : m_outer(lower.outerIndexPtr(), lower.outerIndexPtr() + lower.outerSize() + 1),
      m_inner(lower.innerIndexPtr(), lower.innerIndexPtr() + lower.nonZeros()), m_surface(surface) {
    Common common;
    cholmod_common& c = common.c;
    // CHOLMOD's view takes a non-const matrix; CAMD and the analysis only read it.
    cholmod_sparse view = Eigen::viewAsCholmod(const_cast<SparseMatrix&>(lower));
    view.stype = -1; // symmetric, lower triangle stored
    const auto n = static_cast<std::size_t>(lower.rows());
    // CAMD with two constraint sets: the interior (0) before the surface (1).
    std::vector<int> member(n, 0), perm(n);
    for (int s : surface)
        member[static_cast<std::size_t>(s)] = 1;
    if (!cholmod_camd(&view, nullptr, 0, member.data(), perm.data(), &c)) {
        m_outcome = common.failure();
        return;
    }
    // That order as given; no postordering, which may move surface unknowns before interior
    // ones (a simplicial factor does not need it).
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    c.postorder = 0;
    c.supernodal = CHOLMOD_SIMPLICIAL;
    m_symbolic = cholmod_analyze_p(&view, perm.data(), nullptr, 0, &c);
    m_outcome = m_symbolic != nullptr ? FactorOutcome::success : common.failure();
}

CondensedAnalysis::~CondensedAnalysis() {
    if (m_symbolic != nullptr) {
        Common common;
        cholmod_free_factor(&m_symbolic, &common.c);
    }
}

bool CondensedAnalysis::serves(const SparseMatrix& lower, const std::vector<int>& surface) const {
    const auto outer = static_cast<std::size_t>(lower.outerSize()) + 1;
    const auto inner = static_cast<std::size_t>(lower.nonZeros());
    return m_outer.size() == outer && m_inner.size() == inner && m_surface == surface &&
           std::equal(m_outer.begin(), m_outer.end(), lower.outerIndexPtr()) &&
           std::equal(m_inner.begin(), m_inner.end(), lower.innerIndexPtr());
}

std::shared_ptr<const CondensedAnalysis> CondensedAnalyses::of(const SparseMatrix& lower,
                                                               const std::vector<int>& surface) {
    // Held while an analysis is made: a second factor of the same pattern waits for it rather
    // than repeating it (the analysis is a third of a factorization).
    const std::lock_guard<std::mutex> lock(m_mutex);
    for (const auto& a : m_analyses)
        if (a->serves(lower, surface))
            return a;
    auto made = std::make_shared<const CondensedAnalysis>(lower, surface);
    if (made->outcome() == FactorOutcome::success)
        m_analyses.push_back(made);
    return made;
}

std::size_t CondensedAnalyses::size() const {
    const std::lock_guard<std::mutex> lock(m_mutex);
    return m_analyses.size();
}

CondensedFactor::CondensedFactor(const SparseMatrix& A, const std::vector<int>& surface,
                                 CondensedAnalyses* analyses)
    : m_n(static_cast<int>(A.rows())), m_nf(static_cast<int>(surface.size())), m_ni(m_n - m_nf) {
    SparseMatrix lower = A.triangularView<Eigen::Lower>();
    lower.makeCompressed();
    const std::shared_ptr<const CondensedAnalysis> analysis =
        analyses != nullptr ? analyses->of(lower, surface)
                            : std::make_shared<const CondensedAnalysis>(lower, surface);
    if (analysis->outcome() != FactorOutcome::success) {
        m_outcome = analysis->outcome();
        return;
    }
    Common common;
    cholmod_common& c = common.c;
    cholmod_sparse view = Eigen::viewAsCholmod(lower);
    view.stype = -1;
    c.final_ll = 1;
    cholmod_factor* L = cholmod_copy_factor(const_cast<cholmod_factor*>(analysis->symbolic()), &c);
    if (L == nullptr) {
        m_outcome = common.failure();
        return;
    }
    const bool factored = cholmod_factorize(&view, L, &c) && c.status == CHOLMOD_OK &&
                          L->minor == static_cast<std::size_t>(m_n) && L->is_ll;
    if (!factored) {
        m_outcome = c.status == CHOLMOD_NOT_POSDEF ? FactorOutcome::failed : common.failure();
        cholmod_free_factor(&L, &c);
        return;
    }
    const int* P = static_cast<const int*>(L->Perm);
    const int* Lp = static_cast<const int*>(L->p);
    const int* Li = static_cast<const int*>(L->i);
    const int* Lnz = static_cast<const int*>(L->nz);
    const double* Lx = static_cast<const double*>(L->x);
    m_position.assign(static_cast<std::size_t>(m_n), 0);
    for (int k = 0; k < m_n; ++k)
        m_position[static_cast<std::size_t>(P[k])] = k;
    m_surface_position.resize(surface.size());
    bool surface_last = true;
    for (std::size_t i = 0; i < surface.size(); ++i) {
        m_surface_position[i] = m_position[static_cast<std::size_t>(surface[i])];
        surface_last &= m_surface_position[i] >= m_ni;
    }
    if (!surface_last) { // the constraint was not kept: the blocks are not the factors above
        cholmod_free_factor(&L, &c);
        m_outcome = FactorOutcome::failed;
        return;
    }
    m_start.resize(static_cast<std::size_t>(m_n) + 1);
    m_start[0] = 0;
    for (int j = 0; j < m_n; ++j)
        m_start[static_cast<std::size_t>(j) + 1] = m_start[static_cast<std::size_t>(j)] + Lnz[j];
    m_row.resize(static_cast<std::size_t>(m_start.back()));
    m_value.resize(m_row.size());
    m_LFF = Eigen::MatrixXd::Zero(m_nf, m_nf);
    for (int j = 0; j < m_n; ++j) {
        auto out = static_cast<std::size_t>(m_start[static_cast<std::size_t>(j)]);
        for (int p = Lp[j]; p < Lp[j] + Lnz[j]; ++p, ++out) {
            m_row[out] = Li[p];
            m_value[out] = Lx[p];
            if (j >= m_ni)
                m_LFF(Li[p] - m_ni, j - m_ni) = Lx[p];
        }
    }
    cholmod_free_factor(&L, &c);
    m_outcome = FactorOutcome::success;
}

CondensedFactor::~CondensedFactor() = default;

long CondensedFactor::factor_entries() const {
    return m_start.empty() ? 0 : m_start.back();
}

namespace {

// L y = b then L^T x = y over the factor's first `columns` columns (rows past them are skipped:
// the leading block is a factor of its own). The diagonal is each column's first entry.
void triangular_solves(const std::vector<int>& start, const std::vector<int>& row,
                       const std::vector<double>& value, int columns, Eigen::VectorXd& y) {
    for (int j = 0; j < columns; ++j) {
        const auto b = static_cast<std::size_t>(start[static_cast<std::size_t>(j)]),
                   e = static_cast<std::size_t>(start[static_cast<std::size_t>(j) + 1]);
        const double yj = y[j] /= value[b];
        for (std::size_t p = b + 1; p < e; ++p)
            if (row[p] < columns)
                y[row[p]] -= value[p] * yj;
    }
    for (int j = columns - 1; j >= 0; --j) {
        const auto b = static_cast<std::size_t>(start[static_cast<std::size_t>(j)]),
                   e = static_cast<std::size_t>(start[static_cast<std::size_t>(j) + 1]);
        double s = y[j];
        for (std::size_t p = b + 1; p < e; ++p)
            if (row[p] < columns)
                s -= value[p] * y[row[p]];
        y[j] = s / value[b];
    }
}

} // namespace

// With the factor's first `columns` columns: all of them solve A, the interior ones A_II (the
// surface rows, past them, are left at zero).
Eigen::VectorXd CondensedFactor::solve_leading(const Eigen::VectorXd& b, int columns) const {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(m_n);
    for (int i = 0; i < m_n; ++i) {
        const int k = m_position[static_cast<std::size_t>(i)];
        if (k < columns)
            y[k] = b[i];
    }
    triangular_solves(m_start, m_row, m_value, columns, y);
    Eigen::VectorXd x(m_n);
    for (int i = 0; i < m_n; ++i)
        x[i] = y[m_position[static_cast<std::size_t>(i)]];
    return x;
}

Eigen::VectorXd CondensedFactor::solve(const Eigen::VectorXd& b) const {
    return solve_leading(b, m_n);
}

Eigen::VectorXd CondensedFactor::solve_interior(const Eigen::VectorXd& b) const {
    return solve_leading(b, m_ni);
}

Eigen::VectorXd CondensedFactor::solve_surface(const Eigen::VectorXd& y) const {
    Eigen::VectorXd w(m_nf);
    for (int i = 0; i < m_nf; ++i)
        w[m_surface_position[static_cast<std::size_t>(i)] - m_ni] = y[i];
    m_LFF.triangularView<Eigen::Lower>().solveInPlace(w);
    m_LFF.transpose().triangularView<Eigen::Upper>().solveInPlace(w);
    Eigen::VectorXd x(m_nf);
    for (int i = 0; i < m_nf; ++i)
        x[i] = w[m_surface_position[static_cast<std::size_t>(i)] - m_ni];
    return x;
}

Eigen::MatrixXd CondensedFactor::solve_surface(const Eigen::MatrixXd& Y) const {
    Eigen::MatrixXd W(m_nf, Y.cols());
    for (int i = 0; i < m_nf; ++i)
        W.row(m_surface_position[static_cast<std::size_t>(i)] - m_ni) = Y.row(i);
    m_LFF.triangularView<Eigen::Lower>().solveInPlace(W);
    m_LFF.transpose().triangularView<Eigen::Upper>().solveInPlace(W);
    Eigen::MatrixXd X(m_nf, Y.cols());
    for (int i = 0; i < m_nf; ++i)
        X.row(i) = W.row(m_surface_position[static_cast<std::size_t>(i)] - m_ni);
    return X;
}

} // namespace slosh::fem
