#pragma once
// One sparse Cholesky factor of A = K - sigma S that serves every solve of an order's modes and
// of its impulsive (rigid-lid) problems.
//
// The unknowns are ordered interior first and free surface last (CAMD with the surface as the
// last constraint set). Because S vanishes off the surface, the factor's two blocks are factors
// of their own:
//
//     A = [A_II A_IF; A_FI A_FF] = L L^T,  L = [L_II 0; L_FI L_FF]
//     A_II = K_II = L_II L_II^T                       (the problems held at zero on the surface)
//     Sigma = A_FF - A_FI A_II^-1 A_IF = L_FF L_FF^T  (the Schur complement on the surface)
//
// so [A^-1]_FF y = Sigma^-1 y is two dense triangular solves of the surface size (a few hundred
// unknowns), where a solve with the whole factor costs the whole mesh. The Lanczos iteration of
// the eigen-solution needs only that block; the impulsive problems need only the leading block.
// The price is the constraint on the ordering: a few tenths more fill than unconstrained AMD.
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"
#include "fem/cholmod_quiet.hpp"

struct cholmod_factor_struct;

namespace slosh::fem {

/// What a surface-last factorization takes from the matrix's pattern alone: the CAMD ordering and
/// CHOLMOD's symbolic factor. Both are structural, so a factor made from a shared analysis is,
/// bit for bit, the one its own analysis would give: the orders m >= 1 of one mesh (one pattern,
/// other values) analyse once.
class CondensedAnalysis {
  public:
    /// Analyses the lower triangle `lower` (compressed) with `surface` ordered last.
    CondensedAnalysis(const SparseMatrix& lower, const std::vector<int>& surface);
    ~CondensedAnalysis();
    CondensedAnalysis(const CondensedAnalysis&) = delete;
    CondensedAnalysis& operator=(const CondensedAnalysis&) = delete;
    FactorOutcome outcome() const { return m_outcome; }
    /// Whether it is the analysis of this pattern and these surface rows.
    bool serves(const SparseMatrix& lower, const std::vector<int>& surface) const;
    /// The symbolic factor, to be copied (cholmod_copy_factor) for each numeric factorization.
    const cholmod_factor_struct* symbolic() const { return m_symbolic; }

  private:
    FactorOutcome m_outcome = FactorOutcome::failed;
    std::vector<int> m_outer, m_inner, m_surface; // the pattern analysed
    cholmod_factor_struct* m_symbolic = nullptr;
};

/// The analyses of one set of factorizations (one mesh's orders), shared between threads: the
/// first factor of a pattern makes its analysis, the others with that pattern wait for it and
/// reuse it; any other pattern gets one of its own.
class CondensedAnalyses {
  public:
    std::shared_ptr<const CondensedAnalysis> of(const SparseMatrix& lower,
                                                const std::vector<int>& surface);
    /// How many analyses were made (a test's view of the sharing).
    std::size_t size() const;

  private:
    mutable std::mutex m_mutex;
    std::vector<std::shared_ptr<const CondensedAnalysis>> m_analyses;
};

class CondensedFactor {
  public:
    /// Factors the symmetric A (both triangles stored); `surface` lists A's surface rows. The
    /// outcome says whether it succeeded (a matrix that is not positive definite, or memory).
    /// With `analyses`, the ordering and symbolic factor come from there (made once per pattern).
    CondensedFactor(const SparseMatrix& A, const std::vector<int>& surface,
                    CondensedAnalyses* analyses = nullptr);
    ~CondensedFactor();
    CondensedFactor(const CondensedFactor&) = delete;
    CondensedFactor& operator=(const CondensedFactor&) = delete;

    FactorOutcome outcome() const { return m_outcome; }
    int size() const { return m_n; }
    int surface_size() const { return m_nf; }
    /// Entries of L (the fill the ordering left).
    long factor_entries() const;

    /// x = A^-1 b.
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    /// x = A_II^-1 b on the interior rows, zero on the surface rows (b's surface rows unused).
    Eigen::VectorXd solve_interior(const Eigen::VectorXd& b) const;
    /// x = Sigma^-1 y = [A^-1]_FF y, y and x indexed like the constructor's `surface`.
    Eigen::VectorXd solve_surface(const Eigen::VectorXd& y) const;
    /// The same for each column of Y (two dense triangular solves of all columns at once).
    Eigen::MatrixXd solve_surface(const Eigen::MatrixXd& Y) const;

  private:
    Eigen::VectorXd solve_leading(const Eigen::VectorXd& b, int columns) const;

    int m_n = 0, m_nf = 0, m_ni = 0;
    FactorOutcome m_outcome = FactorOutcome::failed;
    // Position in the factor's order of each row of A, and of each surface entry.
    std::vector<int> m_position, m_surface_position;
    // L's columns in the factor's order (compressed, diagonal first), copied out of CHOLMOD.
    std::vector<int> m_start, m_row;
    std::vector<double> m_value;
    // The trailing (surface) block of L, dense lower triangular.
    Eigen::MatrixXd m_LFF;
};

} // namespace slosh::fem
