#include "fem/wall_problem.hpp"

#include <stdexcept>

#include "fem/cholmod_quiet.hpp"
#include "fem/out_of_memory.hpp"
#include "fem/quadrature.hpp"

namespace slosh::fem {

Eigen::VectorXd wall_load(const FunctionSpace& V, const WallData& g) {
    // Two points more than the element order: the data are smooth, the edge map of order p.
    const LineRule rule = gauss_legendre(V.order() + 4);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(V.size());
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::wall)
            continue;
        for (std::size_t q = 0; q < rule.x.size(); ++q) {
            const EdgePoint p = V.edge_point(e, rule.x[q]);
            const double w = rule.w[q] * g(p.r, p.z, p.dr, p.dz);
            for (int a = 0; a <= V.order(); ++a)
                b[e.dofs[a]] += w * p.N[a];
        }
    }
    return b;
}

std::vector<int> surface_and_axis_dofs(const FunctionSpace& V) {
    std::vector<int> fixed = V.surface_dofs();
    fixed.insert(fixed.end(), V.axis_dofs().begin(), V.axis_dofs().end());
    return fixed;
}

ConstrainedSolver::ConstrainedSolver(const SparseMatrix& K, const std::vector<int>& fixed,
                                     const std::string& what)
    : m_free(static_cast<std::size_t>(K.rows()), 0), m_what(what) {
    for (int i : fixed)
        m_free[i] = -1;
    int n = 0;
    for (int& f : m_free)
        f = f == 0 ? n++ : -1;
    silence_cholmod(m_chol);
    const FactorOutcome factored = factorize_checked(m_chol, restrict_to(K, m_free, n));
    if (factored == FactorOutcome::out_of_memory)
        throw OutOfMemoryError(what + ": out of memory in the Cholesky factorization (" +
                               std::to_string(n) + " unknowns): use a coarser mesh");
    if (factored != FactorOutcome::success)
        throw std::runtime_error(what + ": factorization failed");
    m_n = n;
}

ConstrainedSolver::ConstrainedSolver(std::shared_ptr<const CondensedFactor> factor,
                                     std::vector<int> rows, const std::string& what)
    : m_free(std::move(rows)), m_what(what), m_condensed(std::move(factor)) {
    if (!m_condensed || m_condensed->outcome() != FactorOutcome::success)
        throw std::logic_error(what + ": no factor to solve with");
    m_n = m_condensed->size();
}

Eigen::VectorXd ConstrainedSolver::solve(const Eigen::VectorXd& b) const {
    Eigen::VectorXd bf(m_n);
    for (std::size_t i = 0; i < m_free.size(); ++i)
        if (m_free[i] >= 0)
            bf[m_free[i]] = b[static_cast<Eigen::Index>(i)];
    const Eigen::VectorXd uf = m_condensed ? m_condensed->solve_interior(bf) : m_chol.solve(bf);
    // A failed cholmod_solve (out of memory: the factor is valid) leaves uf unwritten.
    if (!m_condensed && m_chol.info() != Eigen::Success)
        throw OutOfMemoryError(m_what + ": out of memory in a solve with the Cholesky factor");
    Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m_free.size()));
    for (std::size_t i = 0; i < m_free.size(); ++i)
        if (m_free[i] >= 0)
            u[static_cast<Eigen::Index>(i)] = uf[m_free[i]];
    return u;
}

} // namespace slosh::fem
