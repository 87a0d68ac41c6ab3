#pragma once
// The axisymmetric Young-Laplace curve from its apex on the axis, for a given apex curvature:
// in arc length s from the axis, with psi the angle of the tangent to the r axis,
//   r' = cos psi,  zeta' = sin psi,  psi' = G zeta + 2 k0 - sin(psi) / r,
// zeta the height above the apex, G = rho a_x / sigma in the profile's length unit (the Bond
// number on that unit) and k0 the apex curvature. The shape does not depend on the apex height:
// the solver (meniscus.hpp) shifts it. Integrated by an adaptive Runge-Kutta-Fehlberg 7(8)
// method (Boost.Odeint) from a series start at the apex; any point between the accepted steps
// is one more step of the same method from the step before it, so the curve is known to the
// integration's tolerance everywhere, not only at its steps.
#include <array>
#include <vector>

namespace slosh::mesh {

/// Radius, height above the apex, tangent angle (rad), and int_0^s r^2 sin(psi) ds: pi times it
/// is int pi r^2 dz along the curve, the volume integral the liquid's boundary needs.
struct ProfileState {
    double r = 0, zeta = 0, psi = 0, v = 0;
};

/// Why the integration stopped.
enum class ProfileEnd {
    left_box,    // beyond the largest radius asked for: past every wall
    closed_up,   // back on the axis above the apex (a bubble), or turned over (psi > pi)
    closed_down, // back on the axis below the apex (a drop), or turned over (psi < -pi)
    too_long,    // longer than the length asked for
    failed       // the step size collapsed or a value was not finite
};

struct ProfileOptions {
    double gravity = 0;         // G, 1 / unit^2, >= 0
    double apex_curvature = 0;  // k0, 1 / unit
    double tolerance = 1e-12;   // Odeint's absolute and relative error bound a step
    double max_radius = 1;      // stop beyond this radius
    double max_length = 10;     // stop beyond this arc length
    double max_step = 1.0 / 64; // longest step (unit), so that chords follow the curve
};

class YoungLaplaceProfile {
  public:
    explicit YoungLaplaceProfile(const ProfileOptions& options);

    /// The state at arc length s, 0 <= s <= length() (clamped).
    ProfileState at(double s) const;
    /// psi' = G zeta + 2 k0 - sin(psi) / r at a state (k0 on the axis).
    double meridian_curvature(const ProfileState& x) const;
    /// sin(psi) / r (k0 on the axis).
    double azimuthal_curvature(const ProfileState& x) const;

    double length() const { return m_s.back(); }
    ProfileEnd end() const { return m_end; }
    double apex_curvature() const { return m_k0; }
    double gravity() const { return m_g; }
    /// The accepted steps: arc lengths and states (the apex first).
    const std::vector<double>& knot_s() const { return m_s; }
    const std::vector<ProfileState>& knots() const { return m_x; }

  private:
    ProfileState series(double s) const;
    double m_g, m_k0, m_tol, m_s_start;
    std::vector<double> m_s;
    std::vector<ProfileState> m_x;
    ProfileEnd m_end = ProfileEnd::failed;
};

} // namespace slosh::mesh
