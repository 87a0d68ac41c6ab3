#pragma once
// Capillary-gravity modes about a static meniscus (docs/theory.md, "Low gravity: capillary-gravity
// modes"). Unknowns: the potential phi(r, z) cos(m theta) in the liquid and the normal displacement
// eta(s) cos(m theta) of the meniscus F (normal out of the liquid). With K the order-m Laplacian
// form (fem/assembly.hpp), C the coupling int_F phi chi r ds and S the surface operator below,
//     (C^T K^-1 C) eta = mu S eta,   omega^2 = 1 / (rho mu),   largest mu first.
// The mesh's free-surface edges may follow a curved meniscus; its geometry comes as plain data
// (SurfaceGeometry) from whoever solved the static meniscus. The flat meniscus (contact angle 90
// degrees on a vertical wall) has every curvature zero.
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"
#include "fem/eigen_solver.hpp"
#include "fem/function_space.hpp"

namespace slosh::fem {

/// The static meniscus at one of its points: psi the angle of the meridian tangent (direction of
/// increasing arc length s, from the axis towards the wall) to the r axis, k1 = psi' the meridian
/// curvature and k2 = sin(psi) / r the azimuthal one (1/m), both positive where the meniscus is
/// concave towards the gas (a wetting meniscus that rises at the wall).
struct SurfacePoint {
    double psi = 0, k1 = 0, k2 = 0;
};

/// One contact point of a surface that meets the wall more than once (an annulus): where it is
/// (m), its contact angle through the liquid (rad) and the wall's meridian curvature there (1/m),
/// in the conventions of SurfaceGeometry's single-line fields.
struct ContactPointData {
    double r = 0, z = 0;
    double contact_angle = std::numbers::pi / 2;
    double wall_curvature = 0;
};

struct SurfaceGeometry {
    /// The meniscus at a point (r, z) of the mesh's free-surface edges; empty: the flat one.
    std::function<SurfacePoint(double r, double z)> at;
    /// At the contact point: the contact angle through the liquid (rad) and the wall's meridian
    /// curvature (1/m) in the counter-clockwise orientation of the tank contour (liquid on the
    /// left): positive where the wall bends round the liquid (a sphere: 1 / its radius; the
    /// outside of a central sphere of radius b: -1 / b).
    double contact_angle = std::numbers::pi / 2;
    double wall_curvature = 0;
    /// Per contact point, for a surface with several (an annulus: a central column, a torus):
    /// each contact dof takes the entry nearest it, and each entry must be taken by exactly one
    /// dof. Empty: every contact point takes contact_angle and wall_curvature above. The same
    /// term holds at an inner line as at the outer (docs/theory.md, "Annular free surfaces").
    std::vector<ContactPointData> contacts;

    SurfacePoint operator()(double r, double z) const { return at ? at(r, z) : SurfacePoint{}; }
};

enum class ContactLine { free, pinned };
std::string to_string(ContactLine c);

struct CapillaryLiquid {
    double density = 1000;         // kg/m^3
    double axial_acceleration = 0; // m/s^2, >= 0 (0: zero gravity)
    double surface_tension = 0;    // N/m, >= 0
    ContactLine contact_line = ContactLine::free;
};

/// The contact points: the dofs of the free-surface vertices that lie on a wall edge.
std::vector<int> contact_dofs(const FunctionSpace& V);

/// The surface operator of order m over all dofs (non-zero on F only), in N/m:
///   S(eta, chi) = int_F [ sigma (eta_s chi_s + m^2 eta chi / r^2)
///                         + (rho a_x cos psi - sigma (k1^2 + k2^2)) eta chi ] r ds
///                 + sigma r_c (k1 cot(theta) - k_w / sin(theta)) eta(c) chi(c)
/// the last term at each contact point c for a free contact line only (theta and k_w that
/// point's: SurfaceGeometry::contacts, or its single-line fields). Throws std::invalid_argument
/// when SurfaceGeometry::contacts does not name each contact point once.
SparseMatrix surface_operator(const FunctionSpace& V, int m, const CapillaryLiquid& liquid,
                              const SurfaceGeometry& geometry);

struct CapillaryMode {
    int m = 0, n = 0;
    double omega2 = 0;   // rad^2/s^2
    double residual = 0; // relative residual of the surface eigenproblem
    /// Full-size nodal vectors: eta on the free surface (zero elsewhere), normalised to
    /// int_F eta^2 r ds = 1 with its largest value positive; phi = K^-1 C eta, the potential per
    /// unit i omega (phi_n = i omega phi e^{i omega t}), with int_F phi r ds = 0 for m = 0.
    Eigen::VectorXd eta, phi;
};

struct CapillaryResult {
    EigenStatus status = EigenStatus::not_converged;
    std::string message;
    std::vector<CapillaryMode> modes; // ascending omega^2
    /// For each neutral displacement given (capillary_modes): its Rayleigh quotient
    /// v^T S v / (rho v^T C^T K^-1 C v), rad^2/s^2: 0 in the continuous problem, so on a mesh
    /// it measures the discretisation of a mode whose frequency is exactly 0.
    std::vector<double> neutral_omega2;
    double factor_seconds = 0, solve_seconds = 0;
};

/// Above this many free-surface unknowns the dense surface eigenproblem is refused (its cost
/// grows as their cube; capillary_problem.cpp says why it is dense).
inline constexpr int max_capillary_surface_unknowns = 3000;

/// The `modes` lowest capillary-gravity modes of order m. K: the order-m stiffness over all
/// dofs (stiffness(V, m)). `neutral`: full-size nodal displacements (m >= 1) the caller knows
/// to be exact zero-frequency modes, a symmetry of the static configuration (the rigid rotation
/// of liquid in a sphere at zero gravity): the discrete S has them only to the discretisation,
/// near zero of either sign, so the pencil is solved on their complement in the C^T K^-1 C
/// inner product (where the other modes lie) and their Rayleigh quotients are reported
/// (CapillaryResult::neutral_omega2). Fails with a status and message, never silently: too few
/// surface unknowns, a factorization that failed, or S not positive definite on the admissible
/// eta.
CapillaryResult capillary_modes(const FunctionSpace& V, const SparseMatrix& K, int m,
                                const CapillaryLiquid& liquid, const SurfaceGeometry& geometry,
                                int modes, const std::vector<Eigen::VectorXd>& neutral = {});

/// The lateral slosh mass of an m = 1 mode (kg), from its force on the tank as at 1 g:
/// with the surface displacement q eta(s) cos(theta), the kinetic mass is
/// mu = rho pi int_F phi eta r ds and the tank's lateral acceleration forces the mode through the
/// lateral moment of the displaced volume X = pi int_F r eta r ds, so the mode's force on the
/// wall is that of a mass m = (rho X)^2 / mu on a spring k = m omega^2 (docs/theory.md). At
/// sigma = 0 it is fem/analog's m_n = rho kappa X_n^2 / N_n.
double capillary_slosh_mass(const FunctionSpace& V, const CapillaryMode& mode, double density);

/// The height z_n (m, in the mesh's z) of an m = 1 mode's slosh mass: where the analog's mass
/// (on its spring, its displaced weight counted as at 1 g) gives the mode's pitching moment on
/// the tank. The moment comes from the angular momentum balance of the contents, so it holds
/// whatever carries the load to the wall (pressure or the contact line's pull):
///     z_n = pi oint phi (z n_r - r n_z) r ds / X,   X = pi int_F r eta r ds,
/// over every boundary edge off the axis (docs/theory.md, "Analog at low gravity"). At sigma = 0
/// it is fem/analog's h - d_n.
double capillary_slosh_mass_height(const FunctionSpace& V, const CapillaryMode& mode);

} // namespace slosh::fem
