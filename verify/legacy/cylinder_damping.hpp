#pragma once
// Closed form of the Stokes-layer wall factor of a flat-bottom cylinder mode (docs/theory.md,
// "Damping"), for verification of fem::wall_dissipation_factor.
namespace slosh::verify {

/// G = int_W (Psi_s^2 + m^2 Psi^2/r^2) r ds / (kappa int_F Psi^2 r dr) (1/length) of mode (m, n)
/// of the cylinder of radius R filled to depth h: side wall and bottom.
double cylinder_wall_factor(int m, int n, double radius, double depth);

} // namespace slosh::verify
