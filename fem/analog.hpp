#pragma once
// The lateral (m = 1) mechanical analog of physics.md section 3: slosh masses on springs (or
// pendulums), a fixed mass, the impulsive (high-frequency) mass that closes the sum rule, and the
// fixed-mass pitch inertia from the rotational (Stokes-Zhukovsky) potential.
#include <vector>

#include "fem/assembly.hpp"
#include "fem/function_space.hpp"
#include "fem/wall_problem.hpp"

namespace slosh::fem {

struct SloshMass {
    int n;
    double kappa;           // 1/m
    double omega;           // rad/s
    double mass;            // kg:  rho kappa X^2 / N
    double depth;           // m below F: (2/kappa)(1 + B/X)
    double height;          // m: z_n = h - d_n
    double spring;          // N/m: m_n omega^2
    double pendulum_length; // m: 1/kappa
    double hinge_depth;     // m below F: d_n - L_n (negative: above F)
    double X, B, N;         // the integrals of physics.md section 3 (m^3, m^3, m^2 ... per unit Psi)
};

struct AnalogInput {
    double density;              // kg/m^3
    double axial_acceleration;   // m/s^2
    double fill_height;          // m
    double volume;               // m^3 (exact geometry)
    double centroid_z;           // m
};

struct MechanicalAnalog {
    double liquid_mass = 0, centroid_z = 0;
    std::vector<SloshMass> modes;
    double fixed_mass = 0, fixed_height = 0;    // from the modes kept
    double impulsive_mass = 0;                  // rho int_W chi n_x dS
    double impulsive_height = 0;                // height of the impulsive mass (impulsive moment)
    double sum_rule_residual = 0;               // M - m_imp - sum m_n (kg)
    double impulsive_pitch_inertia = 0;         // about the liquid centre of mass (kg m^2)
    double fixed_inertia = 0;                   // I_0 about the fixed (impulsive) mass (kg m^2)
};

/// Analog from m = 1 modes (columns Psi_n, s(Psi, Psi) = 1) on the space V with its m = 1
/// stiffness K1.
/// `impulsive`, when given, solves K1 u = b with u = 0 on the free surface and the axis (else one
/// is factored here).
MechanicalAnalog mechanical_analog(const FunctionSpace& V, const SparseMatrix& K1, const std::vector<double>& kappa,
                                   const std::vector<const Eigen::VectorXd*>& psi, const AnalogInput& in,
                                   const ConstrainedSolver* impulsive = nullptr);

} // namespace slosh::fem
