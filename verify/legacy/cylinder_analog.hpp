#pragma once
// Closed forms of the lateral mechanical analog of a flat-bottom cylinder (radius R, depth h),
// for verification (physics.md section 3; the pitch inertia derived in docs/theory.md).
namespace slosh::verify {

/// m_n / M = 2 tanh(e h/R) / (e (e^2 - 1) h/R), e = e_1n.
double cylinder_slosh_mass_fraction(int n, double radius, double depth);
/// d_n = (2R/e) tanh(e h / 2R), below the free surface.
double cylinder_slosh_depth(int n, double radius, double depth);

struct CylinderImpulsive {
    double mass_fraction; // m_imp / M = 1 - sum over all modes of m_n / M
    double height;        // z_imp (bottom at z = 0)
    double pitch_inertia; // I_imp about the liquid centre of mass, / (rho R^5)
    double fixed_inertia; // I_0 = I_imp - m_imp (z_imp - z_G)^2, / (rho R^5)
};

/// The infinite-frequency (impulsive) analog of the cylinder from its series solutions.
CylinderImpulsive cylinder_impulsive(double radius, double depth);

/// The rigid-lid (closed, full) cylinder's pitch inertia about the liquid centre of mass,
/// / (rho R^5): the potential-flow liquid of a flat-bottom cylinder whose surface cannot move
/// (docs/theory.md, "Cylinder closed form of the rigid-lid pitch inertia").
double cylinder_rigid_lid_pitch_inertia(double radius, double depth);

} // namespace slosh::verify
