#pragma once
// The static meniscus: the axisymmetric Young-Laplace surface on the tank's actual wall at a
// given liquid volume, Bond number and contact angle (docs/theory.md, "The static meniscus").
//
// In arc length s from the axis along the meridian, psi the angle of the tangent to the r axis,
//   r' = cos psi,  z' = sin psi,  psi' = (rho a_x / sigma) (z - z0) + 2 k0 - sin(psi) / r,
// with z0 the apex height and k0 the apex curvature. Two conditions fix k0 and z0: where the
// curve first meets the wall (any of its pieces: lines, arcs, ellipses, tables, the lids), the
// angle between the meniscus and the wall measured through the liquid is the contact angle; and
// the liquid under the meniscus has the given volume. The contact point is where the curve meets
// the wall, wherever that is: it moves along the wall with the volume.
//
// Plain data for fem/ (the capillary-gravity eigenproblem): along the meniscus the tangent
// angle psi, k1 = psi' (meridian) and k2 = sin(psi) / r (azimuthal), and at the contact point the
// contact angle and the wall's meridian curvature.
#include <memory>
#include <string>
#include <vector>

#include "mesh/contour.hpp"
#include "mesh/curve.hpp"

namespace slosh::mesh {

class YoungLaplaceProfile;

/// One point of the meniscus: arc length from the axis (m), position (m), tangent angle to the r
/// axis (rad), meridian curvature psi' and azimuthal curvature sin(psi) / r (1/m; both k0 on the
/// axis). Positive curvatures: the surface is concave toward the gas (a wetting meniscus in a
/// cylinder, apex lowest).
struct MeniscusPoint {
    double s = 0, r = 0, z = 0, psi = 0, k1 = 0, k2 = 0;
};

/// The Bond number rho a_x L^2 / sigma (kg/m^3, m/s^2, N/m, m): throws ContourError naming the
/// value when one is not finite, the density, the tension or the length not positive, or the
/// acceleration negative.
double bond_number(double density, double acceleration, double surface_tension, double length);

struct MeniscusInput {
    double volume = 0;             // liquid volume, m^3, between 0 and the tank's capacity
    double bond_number = 0;        // rho a_x L^2 / sigma on reference_length; 0: zero gravity
    double reference_length = 1;   // L, m
    double contact_angle = pi / 2; // rad, in [0, pi], through the liquid
    /// Relative tolerance: positions to it times the tank's size, the contact angle to it in
    /// radians, the volume to it relative. In [1e-13, 1e-3]. A meniscus meeting the wall
    /// tangentially (contact angle 0 or 180 deg where the curve would otherwise cross the wall:
    /// the vertical wall at theta = 0) borders on curves that miss the wall: there the angle is
    /// met to 1e-5 rad and the contact point along the wall to about 1e-6 of the tank, while the
    /// apex curvature and height keep the tolerance. Bond numbers up to about 4e5 on the tank's
    /// size: beyond, the apex curvature exp(-sqrt(Bo)) falls below 1e-300.
    double tolerance = 1e-10;
    /// Points of Meniscus::points, equally spaced in arc length (at least 2).
    int points = 201;
};

enum class MeniscusStatus {
    converged,
    apex_below_bottom, // the apex would lie below the tank's bottom: the axis is left dry
    apex_above_top,    // the apex would lie above the tank's top: the axis is all liquid
    no_contact,        // the surface closes on the axis without meeting the wall (a bubble/drop)
    no_equilibrium,    // no axisymmetric surface meets the wall at the angle with the volume
    not_converged      // the iteration did not reach the tolerance
};

std::string to_string(MeniscusStatus status);

/// Where the meniscus meets the wall.
struct MeniscusContact {
    Point p;                    // m
    std::size_t loop_curve = 0; // index into BoundaryLoop::curves
    double curve_t = 0;         // parameter on that curve
    double s = 0;               // arc length of the meniscus from the axis, m
    double psi = 0;             // the meniscus's tangent angle there, rad
    double contact_angle = 0;   // the angle reached, rad (through the liquid)
    double wall_angle = 0;      // angle of the wall's tangent, upward along the loop, rad
    /// The wall's meridian curvature d(wall_angle) / d(arc length), 1/m: positive where the wall
    /// turns toward the liquid (the inside of a sphere, +1 / radius).
    double wall_curvature = 0;
};

/// The meniscus from the axis (t = 0) to the contact point (t = 1), t proportional to arc
/// length: point(t) is the solved curve to the tolerance everywhere (mesher and quadratic nodes
/// place their points on it).
class MeniscusCurve final : public Curve {
  public:
    MeniscusCurve(std::shared_ptr<const YoungLaplaceProfile> profile, double unit,
                  double apex_height, double contact_s);
    Point point(double t) const override;
    Point derivative(double t) const override;
    std::vector<double> level_crossings(double h) const override;
    std::string kind() const override { return "meniscus"; }
    int sampling_hint() const override;

    /// The point at arc length s from the axis (m), clamped to [0, length].
    MeniscusPoint at(double s) const;
    double arc_length() const { return m_contact_s * m_unit; }

  private:
    std::shared_ptr<const YoungLaplaceProfile> m_profile;
    double m_unit, m_z0, m_contact_s; // the profile's unit (m), apex (m), contact (unit)
};

struct Meniscus {
    MeniscusStatus status = MeniscusStatus::not_converged;
    std::string message;       // one line, saying why when not converged
    double apex_height = 0;    // z0, m
    double apex_curvature = 0; // k0, 1/m
    double flat_height = 0;    // the flat surface's height for the same volume, m
    double volume = 0;         // the liquid volume under the solved meniscus, m^3
    double angle_residual = 0; // contact angle reached minus asked, rad
    MeniscusContact contact;
    /// Held at a corner of the wall (a vertex where the wall turns): the contact point is the
    /// vertex (to 1e-9 of the tank), contact.contact_angle the angle to the wall piece before it
    /// and corner_angle_beyond to the piece after it (rad, through the liquid); the angle asked
    /// lies between the two, so the edge holds the line (Gibbs's condition) and a small motion
    /// leaves it there: the line is pinned.
    bool at_corner = false;
    double corner_angle_beyond = 0;
    /// MeniscusInput::points points from the axis to the contact point.
    std::vector<MeniscusPoint> points;
    /// The curve itself (null unless converged).
    std::shared_ptr<const MeniscusCurve> curve;

    bool converged() const { return status == MeniscusStatus::converged; }
};

/// Solves the static meniscus in the tank. Throws ContourError naming the field for invalid
/// input (a volume outside the tank, an angle outside [0, 180] degrees, a negative or non-finite
/// Bond number, a tank without the axis); returns a status and a message, never a NaN, where no
/// axisymmetric equilibrium with the surface across the axis exists.
Meniscus solve_meniscus(const BoundaryLoop& loop, const MeniscusInput& input);

} // namespace slosh::mesh
