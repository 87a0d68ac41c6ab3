#pragma once
// Potential problems driven by the motion of the wall (m = 1): the Neumann load of a prescribed
// wall normal velocity, and the solution of K u = b with u held at zero on a set of dofs (the
// axis, and for the impulsive problems also the free surface), one factorization for several
// right-hand sides.
#include <Eigen/CholmodSupport>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/condensed_factor.hpp"
#include "fem/function_space.hpp"

namespace slosh::fem {

/// Wall data g(r, z, dr/dt, dz/dt) per unit edge parameter t (it carries the weight r and the
/// normal: n_r ds = dz dt, n_z ds = -dr dt along the counter-clockwise boundary).
using WallData = std::function<double(double r, double z, double dr, double dz)>;

/// The dofs the impulsive problems hold at zero: the free surface and the axis.
std::vector<int> surface_and_axis_dofs(const FunctionSpace& V);

/// b_i = int_W N_i g dt on the isoparametric wall edges.
Eigen::VectorXd wall_load(const FunctionSpace& V, const WallData& g);

/// Solves K u = b with u = 0 on `fixed` (the rows of b there are ignored).
class ConstrainedSolver {
  public:
    /// `what` names the problem in the error a failed factorization throws.
    ConstrainedSolver(const SparseMatrix& K, const std::vector<int>& fixed,
                      const std::string& what);
    /// The same problem through the interior block of an eigen-solution's factor of
    /// K - sigma S (fem/condensed_factor.hpp): `rows` maps each dof to its row of the factor (-1
    /// fixed); the free surface's rows are held at zero too. No factorization.
    ConstrainedSolver(std::shared_ptr<const CondensedFactor> factor, std::vector<int> rows,
                      const std::string& what);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  private:
    std::vector<int> m_free;
    std::string m_what;
    int m_n = 0;
    Eigen::CholmodSimplicialLLT<SparseMatrix> m_chol;
    std::shared_ptr<const CondensedFactor> m_condensed;
};

} // namespace slosh::fem
