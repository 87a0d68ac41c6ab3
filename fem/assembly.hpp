#pragma once
// The bilinear forms of the axisymmetric free-surface eigenproblem (physics.md section 2):
//   stiffness:    k(Psi, v) = int ( Psi_r v_r + Psi_z v_z + m^2 Psi v / r^2 ) r dr dz
//   surface_mass: s(Psi, v) = int_F Psi v r dr
#include <Eigen/SparseCore>

#include <vector>

#include "fem/function_space.hpp"
#include "fem/lagrange_triangle.hpp"

namespace slosh::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// Stiffness of azimuthal order m over all dofs (axis conditions are applied by the solver):
/// K_m = G + m^2 R, the gradient term G_ab = int r grad N_a . grad N_b at the rule of m = 0 and
/// the inverse-radius term R_ab = int N_a N_b / r at the rule that resolves 1/r near the axis.
/// With threads > 1 the element matrices are computed over element ranges in parallel and summed
/// in element order, so the result is bit-identical to the one-thread assembly.
SparseMatrix stiffness(const FunctionSpace& V, int m, int threads = 1);

/// The stiffness of every order in `orders` (same positions), each bit-identical to
/// stiffness(V, m, threads): G and R assembled once for all of them.
std::vector<SparseMatrix> stiffness(const FunctionSpace& V, const std::vector<int>& orders,
                                    int threads = 1);

/// The inverse-radius term R_ab = int N_a N_b / r dr dz of K_m = G + m^2 R, at the rule the
/// stiffness uses; with `points` in 1..16, at that many points a direction on every element (to
/// check that rule against a finer one).
SparseMatrix inverse_radius_mass(const FunctionSpace& V, int points = 0);

/// Free-surface mass over all dofs (non-zero only on F).
SparseMatrix surface_mass(const FunctionSpace& V);

/// Boundary mass of a tag, int_tag Psi v r ds (used by patch tests and post-processing).
SparseMatrix boundary_mass(const FunctionSpace& V, mesh::BoundaryTag tag);

/// The rows and columns of A kept by `index` (new index, or -1 to drop), as an n x n matrix
/// (copied column by column without sorting where `index` keeps the order, the usual case).
SparseMatrix restrict_to(const SparseMatrix& A, const std::vector<int>& index, int n);

/// Geometry of one element at a quadrature point.
struct ElementPoint {
    double r, z, weight; // weight includes |J| (not r)
    std::array<double, max_nodes> N, dNr, dNz;
    int n;
};

/// What element_points fills in: r, z and weight; and the shape values N; and their gradients.
enum class PointData { geometry, values, gradients };

/// Evaluates element e at the points of the rule chosen for order m (shared by post-processing).
std::vector<ElementPoint> element_points(const FunctionSpace& V, std::size_t e, int m,
                                         PointData data = PointData::gradients);
/// The same into `out`, a workspace reused from element to element (no allocation per element).
void element_points(const FunctionSpace& V, std::size_t e, int m, std::vector<ElementPoint>& out,
                    PointData data = PointData::gradients);

} // namespace slosh::fem
