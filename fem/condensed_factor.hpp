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
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"
#include "fem/cholmod_quiet.hpp"

namespace slosh::fem {

class CondensedFactor {
  public:
    /// Factors the symmetric A (both triangles stored); `surface` lists A's surface rows. The
    /// outcome says whether it succeeded (a matrix that is not positive definite, or memory).
    CondensedFactor(const SparseMatrix& A, const std::vector<int>& surface);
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
