#pragma once
// Lowest eigenpairs of K x = kappa S x with S semi-definite (non-zero on the free surface only).
//
// Why this operator: with a shift sigma < 0, A = K - sigma S is positive definite (K is
// semi-definite, its only null vectors, the constants of m = 0, are not in the null space of S),
// so CHOLMOD factors it. S = B B^T restricted to the surface dofs, B from a sparse Cholesky of
// the (positive definite) surface block. Then C = B^T [A^-1]_FF B is symmetric positive
// semi-definite of the surface size, with eigenvalues nu = 1 / (kappa - sigma): the lowest kappa
// are the largest nu, which Spectra's Lanczos finds. Spectra's generalized shift-invert mode
// needs a positive definite B-matrix, which S is not; this reduction does not.
//
// For m = 0 the constant is an exact eigenvector of C (K 1 = 0) with nu = -1/sigma, the largest;
// it is projected out, so it is never returned and the modes satisfy int_F Psi r dr = 0.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"

namespace slosh::fem {

class CondensedFactor;
class CondensedAnalyses;

/// Fill-reducing ordering of the CHOLMOD factorization. surface_last: CAMD with the free surface
/// after the interior, whose factor's trailing block is the Schur complement on the surface
/// (fem/condensed_factor.hpp); the others are cholmod_common.method[0].ordering of one factor
/// of the whole matrix, kept for `slosh bench --orderings`.
enum class Ordering { surface_last, amd, metis, nested_dissection, automatic };
/// CHOLMOD's factor kind: simplicial (column by column) or supernodal (dense blocks, BLAS).
enum class Factorization { simplicial, supernodal };
std::string to_string(Ordering o);
std::string to_string(Factorization f);

struct EigenOptions {
    int modes = 5;
    /// Shift relative to the scale 1/L of the problem (negative).
    double relative_shift = -0.1;
    double tolerance = 1e-12;
    int max_iterations = 1000;
    /// Remove the constant (m = 0).
    bool deflate_constant = false;
    /// Chosen by `slosh bench --orderings`, see docs/verification.md section 3.
    Ordering ordering = Ordering::amd;
    Factorization factorization = Factorization::simplicial;
    /// With surface_last: where the orderings of a set of solves are shared (the orders of one
    /// mesh); none, each factor analyses its own matrix.
    CondensedAnalyses* analyses = nullptr;
};

/// out_of_memory: CHOLMOD ran out of memory (a resource failure, not a numerical one).
enum class EigenStatus { converged, not_converged, factorization_failed, too_few_dofs, out_of_memory };
std::string to_string(EigenStatus s);

struct EigenResult {
    EigenStatus status = EigenStatus::not_converged;
    std::string message;
    std::vector<double> kappa;     // ascending
    Eigen::MatrixXd vectors;       // full-size columns, s(x, x) = 1
    std::vector<double> residuals; // |K x - kappa S x| / (|K x| + kappa |S x|)
    double orthogonality = 0;      // max |x_i^T S x_j - delta_ij|
    int iterations = 0, operations = 0;
    double factor_seconds = 0, solve_seconds = 0;
    /// With the surface-last ordering: the factor of K - sigma S on the unfixed dofs and each
    /// dof's row in it (-1: fixed). Its interior block solves the problems held at zero on the
    /// free surface and the fixed dofs (the impulsive problems of the analog) without a
    /// factorization of their own.
    std::shared_ptr<const CondensedFactor> factor;
    std::vector<int> factor_rows;
};

/// Solves on the dofs not in `fixed` (Dirichlet zero). `length_scale` sets the shift.
EigenResult lowest_modes(const SparseMatrix& K, const SparseMatrix& S,
                         const std::vector<int>& fixed, const std::vector<int>& surface,
                         double length_scale, const EigenOptions& o);

} // namespace slosh::fem
