#pragma once
// The capillary-gravity modes of a tank case at one fill (docs/theory.md, "Low gravity"): on the
// fill's own mesh (the one its flat-surface modes were solved on), with the flat meniscus where it
// is an equilibrium, and the lateral analog at low gravity.
#include <string>
#include <vector>

#include "fem/capillary_problem.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/liquid_region.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

/// Where the flat free surface of a region meets the wall: the angle through the liquid between
/// the surface and the wall (rad; 90 deg on a vertical wall), at which a flat meniscus is an
/// equilibrium, and the wall's meridian curvature there (1/m, counter-clockwise contour).
struct ContactPoint {
    double r = 0, z = 0, angle = 0, wall_curvature = 0;
};
std::vector<ContactPoint> contact_points(const mesh::LiquidRegion& region);

/// The largest difference between the case's contact angle and the wall's angle at the flat
/// surface for which the flat meniscus is taken as the equilibrium: 1e-5 rad (6e-4 deg), above
/// the rounding of a tabulated wall's angle.
inline constexpr double flat_meniscus_angle_tolerance = 1e-5;

struct CapillaryModeRow {
    int m = 0, n = 0;
    double omega = 0; // rad/s
    double omega_flat =
        0; // rad/s: the flat-surface model's value of the same mode, sqrt(a_x kappa)
    double residual = 0;
    /// m = 1: slosh mass (kg) and spring m omega^2 (N/m); pendulum length a_x / omega^2 (m), which
    /// exists only for a_x > 0 (has_pendulum).
    double slosh_mass = 0, spring = 0, pendulum_length = 0;
    bool has_pendulum = false;
};

struct CapillaryAnalysis {
    double bond_number = 0; // on the free-surface radius
    double contact_angle = 0, wall_curvature = 0;
    std::string contact_line;            // "free" or "pinned"
    std::vector<CapillaryModeRow> modes; // in the order of the problem's orders, n ascending
    double seconds = 0;                  // factorization and eigen-solution
};

/// The capillary-gravity modes of `problem` (set up and solved: its flat-surface kappa give the
/// omega_flat column) for the case's liquid at `axial_acceleration` (>= 0). Throws InputError
/// when the case's contact angle curves the meniscus at this fill (the static meniscus is
/// another part of issue 35) or the surface meets the wall more than once, and
/// fem::NumericalError when a solve fails.
CapillaryAnalysis capillary_analysis(const TankCase& tank, fem::SloshProblem& problem,
                                     double axial_acceleration);

} // namespace slosh::verify
