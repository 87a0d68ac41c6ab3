#pragma once
// The capillary-gravity modes of a tank case at one fill (docs/theory.md, "Low gravity"): with
// the flat meniscus on the fill's own mesh (the one its flat-surface modes were solved on) where
// the flat surface is an equilibrium, else under the curved static meniscus at the fill's volume
// on a mesh of the liquid below it made with the same settings; and the lateral analog at low
// gravity.
#include <string>
#include <vector>

#include "fem/capillary_problem.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/liquid_region.hpp"
#include "mesh/meniscus.hpp"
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

/// Whether the flat surface is the equilibrium at every one of its contact points for the
/// contact angle `contact_angle` (rad): each point's angle within flat_meniscus_angle_tolerance.
bool flat_is_equilibrium(const std::vector<ContactPoint>& contact, double contact_angle);

/// The static meniscus of the case at the fill of `problem` (set up): the Young-Laplace surface
/// on the problem's tank at the fill's volume, the case's contact angle, and the Bond number on
/// the flat surface's radius at `axial_acceleration`. Throws InputError naming the case file and
/// the solver's reason where no axisymmetric equilibrium exists.
mesh::Meniscus static_meniscus(const TankCase& tank, const fem::SloshProblem& problem,
                               double axial_acceleration);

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
    /// m = 1: the slosh mass's height from the modal moment (m, the tank's z;
    /// fem::capillary_slosh_mass_height), its depth below the flat surface of the same volume
    /// (m; the fill height), and with a pendulum the hinge's depth below it, depth - length (m;
    /// negative: above it).
    double slosh_height = 0, slosh_depth = 0, hinge_depth = 0;
};

/// A zero-frequency mode the static configuration has by symmetry (fem::capillary_modes'
/// neutral displacements): not among the rows; omega2_on_mesh is its Rayleigh quotient on the
/// mesh (rad^2/s^2; 0 in the continuous problem, so it measures the discretisation).
struct NeutralModeRow {
    int m = 0;
    std::string what;
    double omega2_on_mesh = 0;
};

struct CapillaryAnalysis {
    double bond_number = 0; // on the free-surface radius
    double contact_angle = 0, wall_curvature = 0; // wall_curvature: at the outermost line
    /// Every contact line, the outermost first (an annular surface has two): where it is, the
    /// wall's angle to the flat surface (the case's contact angle under a curved meniscus) and
    /// the wall's curvature there.
    std::vector<ContactPoint> contacts;
    std::string contact_line; // "free" or "pinned"
    /// The static meniscus meets the wall at a corner that holds it (mesh::Meniscus::at_corner):
    /// the line is pinned there whatever the case's contact_line.
    bool held_at_corner = false;
    /// "flat" (the flat surface is the equilibrium: the problem's own mesh) or "curved".
    std::string meniscus = "flat";
    /// The static meniscus (a flat one's points for "flat"): its apex height z0, the contact
    /// point (m), the flat surface's height for the same volume; Meniscus::points is its shape.
    mesh::Meniscus shape;
    /// The mesh the modes were solved on (the problem's for "flat").
    std::size_t triangles = 0;
    int unknowns = 0;
    std::vector<CapillaryModeRow> modes; // in the order of the problem's orders, n ascending
    std::vector<NeutralModeRow> neutral;
    double seconds = 0; // meniscus, mesh, factorization and eigen-solution
    /// The liquid the modes were solved in (under the meniscus): volume (m^3), centroid z (m).
    mesh::RegionIntegrals liquid;
    /// With m = 1 rows: the fixed mass, the liquid mass less the slosh masses of the modes kept
    /// (kg), at the height that keeps the liquid's centre of mass (m, the tank's z), as at 1 g
    /// (physics.md section 3); has_fixed_mass false where it is not positive.
    double fixed_mass = 0, fixed_height = 0;
    bool has_fixed_mass = false;
};

/// The capillary-gravity modes of `problem` (set up and solved: its flat-surface kappa give the
/// omega_flat column) for the case's liquid at `axial_acceleration` (>= 0). Where the case's
/// contact angle is the flat surface's angle at the wall (within flat_meniscus_angle_tolerance)
/// the flat meniscus on the problem's mesh; otherwise the curved static meniscus
/// (static_meniscus) on a mesh of the liquid under it with the problem's mesh settings and
/// element order. At zero gravity with a free contact line on a spherical wall the rigid
/// rotation about the sphere's centre is a zero-frequency m = 1 mode: reported in `neutral`, the
/// rows solved on its complement. A surface that meets the wall more than once (an annulus: a
/// central column, a torus) is taken where the flat surface is the equilibrium at every line,
/// each line with its own wall curvature. Throws InputError when no static meniscus exists or
/// the case's angle would curve an annular meniscus (not built), and fem::NumericalError when a
/// solve fails.
CapillaryAnalysis capillary_analysis(const TankCase& tank, fem::SloshProblem& problem,
                                     double axial_acceleration);

} // namespace slosh::verify
