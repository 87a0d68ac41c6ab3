#pragma once
// Viscous damping of a slosh mode from its shape (docs/theory.md, "Damping"):
// - the laminar Stokes layer on the wetted wall (both tangential velocity components, bottom
//   included): zeta = (1/2) sqrt(nu / (2 omega)) G with the wall factor G of the mode;
// - ring baffles: the drag of each annular plate in the mode's own velocity normal to it, with
//   the amplitude-dependent drag law behind Miles's ring-baffle relation.
// Free-surface and contact-line dissipation are left out (see the theory manual).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "fem/function_space.hpp"

namespace slosh::fem {

/// A mode's value and gradient at a point of the meridian plane.
struct ModeSample {
    double psi = 0, psi_r = 0, psi_z = 0;
};
using ModeField = std::function<ModeSample(double r, double z)>;

/// The wall factor G = int_W (Psi_s^2 + m^2 Psi^2 / r^2) r ds / (kappa int_F Psi^2 r dr) (1/m)
/// of a mode of order m (nodal vector on V, or a field with its gradient).
double wall_dissipation_factor(const FunctionSpace& V, int m, double kappa,
                               const Eigen::VectorXd& psi);
double wall_dissipation_factor(const FunctionSpace& V, int m, double kappa, const ModeField& psi);

/// zeta = (1/2) sqrt(nu / (2 omega)) G: nu kinematic viscosity (m^2/s), omega (rad/s).
double boundary_layer_damping_ratio(double wall_factor, double viscosity, double omega);

struct RingBaffle {
    double height = 0;       // m, plane of the baffle
    double inner_radius = 0; // m; the baffle spans inner_radius .. the wall
    std::string label;
};

/// Radius of the wetted wall at height z (the largest wall crossing; 0 if none).
double wall_radius_at(const FunctionSpace& V, double z);

/// Damping ratio of a mode of order m from the drag of a ring baffle below the free surface
/// (zero above it). `wave_amplitude` (m) is the mode's amplitude at the wall; 0 uses the
/// amplitude-free form of Miles's relation (docs/theory.md). Throws std::invalid_argument when
/// the baffle does not reach into the liquid.
double baffle_damping_ratio(const FunctionSpace& V, int m, double kappa, const Eigen::VectorXd& psi,
                            const RingBaffle& baffle, double fill_height, double wave_amplitude);

/// The value and gradient of the nodal vector u at (r, z); throws std::out_of_range outside
/// the mesh.
ModeSample evaluate(const FunctionSpace& V, const Eigen::VectorXd& u, double r, double z);

} // namespace slosh::fem
