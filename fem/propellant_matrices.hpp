#pragma once
// The propellant's share of the vehicle's mass and stiffness matrices, (omega^2 A - B) x = 0 of
// the Lockheed report's eq. 2.6, for exact potential flow (coupling note, section 2): m = 1,
// phi = Psi(r, z) cos(theta_c), Psi = sum_a qdot_a chi_a + sum_n xidot_n psi_n / kappa_n, with
// the rigid-lid responses chi_a of the deflection shapes (zero flux through F) and the slosh
// modes psi_n normalised so that the elevation at the outer contact line is xi_n.
// Derivation in docs/theory.md ("Propellant matrices").
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/assembly.hpp"
#include "fem/deflection_shape.hpp"
#include "fem/function_space.hpp"
#include "fem/wall_problem.hpp"

namespace slosh::fem {

struct PropellantInput {
    double density;            // kg/m^3
    double axial_acceleration; // m/s^2
    double fill_height;        // m
    double volume;             // m^3 (exact geometry)
    double centroid_z;         // m
    /// Height at which the beam is held axially: the weight terms B_g count the work of the
    /// liquid's weight through the beam's axial shortening above it.
    double weight_reference_z; // m
    /// Whether to compute B_g (a vehicle that carries no weight terms does not need it: its
    /// volume integral is the costly part for many shapes). Without it B_g is left empty.
    bool weight_terms = true;
};

struct PropellantMatrices {
    std::vector<DeflectionShape> shapes;
    std::vector<double> kappa; // 1/m, of the slosh coordinates xi_n
    /// A in kg, kg m or kg m^2 by the coordinates' units (m or rad); A_qx in kg or kg m.
    Eigen::MatrixXd A_qq, A_qx, A_xx;
    /// The impulsive value of A_qq (phi = 0 on F: the free surface cannot move).
    Eigen::MatrixXd A_qq_impulsive;
    /// B_xx = rho a_x pi s_n (N/m, diagonal); B_g: the liquid's weight on the deflected beam
    /// (N/m, N or N m), kept apart: vehicle models differ in whether they carry it already
    /// (empty when PropellantInput::weight_terms is false).
    Eigen::MatrixXd B_xx, B_g;
    double liquid_mass = 0;           // kg
    double surface_area_moment = 0;   // m^4: int_F x^2 dA
    double contact_radius = 0;        // m: where xi_n is the elevation
    /// X_n = pi int_F r^2 psi_n dr (m^3), and c_n = X_n / N_n (m) with N_n = pi s_n: the
    /// elevation xi_n of mode n in the projection of a surface tilted by 1 rad (eta = -x).
    std::vector<double> surface_moment, tilt_projection;
    std::vector<Eigen::VectorXd> chi; // rigid-lid responses (nodal, per unit qdot_a)
    std::vector<Eigen::VectorXd> psi; // modes, psi_n = 1 at the contact line

    int q_count() const { return static_cast<int>(shapes.size()); }
    int x_count() const { return static_cast<int>(kappa.size()); }
    /// The full A (q then xi) and B, with or without the weight terms.
    Eigen::MatrixXd A() const;
    Eigen::MatrixXd B(bool with_weight) const;
    /// Coordinate labels with units: the shapes' names, then xi_1..xi_N.
    std::vector<std::string> labels() const;
    std::vector<std::string> units() const;
};

/// From the m = 1 stiffness K1 and modes (columns with s(Psi, Psi) = 1) on V. Throws
/// std::runtime_error when a factorization fails or a mode has no elevation at the contact line.
PropellantMatrices propellant_matrices(const FunctionSpace& V, const SparseMatrix& K1,
                                       const std::vector<double>& kappa,
                                       const std::vector<const Eigen::VectorXd*>& psi,
                                       const std::vector<DeflectionShape>& shapes,
                                       const PropellantInput& in,
                                       const ConstrainedSolver* rigid_lid = nullptr,
                                       const ConstrainedSolver* impulsive = nullptr);

/// The same liquid with each slosh coordinate measured from the plane normal to the beam at the
/// surface height h instead of the horizontal: xi_space = xi - c theta(h), theta(h) = sum_a
/// Theta_a(h) q_a, c_n = tilt_projection[n]. The kinetic energy is the same motion in the new
/// coordinates (A' = T^T A T, T = [I 0; -c Theta(h)^T I]); B_xx is kept and acts on the relative
/// elevation, the restoring force of an axial acceleration that turns with the vehicle
/// (docs/theory.md, "Acceleration frame"). A_qq_impulsive, B_g and the fields are unchanged.
PropellantMatrices in_vehicle_frame(const PropellantMatrices& P, double fill_height);

} // namespace slosh::fem
