#include "mesh/meniscus_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

namespace slosh::mesh {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 4>;
using Stepper = odeint::runge_kutta_fehlberg78<State>;

State pack(const ProfileState& x) {
    return {x.r, x.zeta, x.psi, x.v};
}
ProfileState unpack(const State& x) {
    return {x[0], x[1], x[2], x[3]};
}

// The series start: the terms after those kept are of order (s max(k0, sqrt G))^4 relative to
// the leading ones, below 1e-12 at this fraction of the apex's lengths 1 / k0 and 1 / sqrt(G).
constexpr double series_fraction = 1e-3;
// The turning of the tangent allowed in one step (rad): chords of the steps stay within 1.3 %
// of their length of the curve, so that the wall crossings are bracketed by chords.
constexpr double max_turn = 0.1;
// Back on the axis: the radius (in the profile's unit) below which an inward-going curve is
// taken as closed; sin(psi) / r is singular there unless psi reaches 0 or pi exactly.
constexpr double axis_radius = 1e-6;
// The least step, relative to the unit: below it the integration has failed.
constexpr double min_step = 1e-14;
constexpr int max_steps = 200000;
constexpr double pi = std::numbers::pi;

// The equation's right-hand side in Odeint's form.
struct YoungLaplace {
    double g, k0;
    void operator()(const State& x, State& d, double) const {
        const double c = std::cos(x[2]), sn = std::sin(x[2]);
        d[0] = c;
        d[1] = sn;
        d[2] = g * x[1] + 2.0 * k0 - sn / x[0];
        d[3] = x[0] * x[0] * sn;
    }
};

} // namespace

// GCC warns that Odeint's controlled stepper copies the scratch arrays of the stepper it is built
// from before they are set: they are scratch, written before each read (a false positive of
// -Wmaybe-uninitialized in boost/numeric/odeint/stepper/explicit_error_generic_rk.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
YoungLaplaceProfile::YoungLaplaceProfile(const ProfileOptions& o)
    : m_g(o.gravity), m_k0(o.apex_curvature), m_tol(o.tolerance) {
    const double apex_scale = std::max({1.0, std::abs(m_k0), std::sqrt(m_g)});
    m_s_start = std::min(series_fraction / apex_scale, 0.5 * o.max_length);
    m_s = {0.0, m_s_start};
    m_x = {ProfileState{}, series(m_s_start)};
    const YoungLaplace rhs{m_g, m_k0};
    // The absolute error bound scales with k0 below 1: the angle and the height in the apex's
    // flat core are of order k0 (1e-60 at a large Bond number), and a fixed bound there left them
    // unresolved, the wall layer that grows out of them wrong by percents.
    const double absolute = m_tol * std::max(std::min(1.0, std::abs(m_k0)), 1e-300);
    auto stepper = odeint::make_controlled<Stepper>(absolute, m_tol);
    State x = pack(m_x.back());
    double s = m_s_start, ds = m_s_start;
    for (int n = 0; n < max_steps; ++n) {
        const double k1 = std::abs(meridian_curvature(unpack(x)));
        ds = std::min({ds, o.max_step, max_turn / std::max(k1, 1e-300)});
        if (!(ds > min_step)) {
            m_end = ProfileEnd::failed;
            return;
        }
        if (stepper.try_step(rhs, x, s, ds) != odeint::success)
            continue;
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]) ||
            !std::isfinite(x[3])) {
            m_end = ProfileEnd::failed;
            return;
        }
        m_s.push_back(s);
        m_x.push_back(unpack(x));
        if (x[0] > o.max_radius) {
            m_end = ProfileEnd::left_box;
            return;
        }
        // Back on the axis, or turned over beyond it (|psi| > pi: the curve would cut itself;
        // the spirals of a too curved apex at a large Bond number).
        if ((x[0] < axis_radius && std::cos(x[2]) < 0.0) || std::abs(x[2]) > pi) {
            m_end = x[1] > 0.0 ? ProfileEnd::closed_up : ProfileEnd::closed_down;
            return;
        }
        if (s > o.max_length) {
            m_end = ProfileEnd::too_long;
            return;
        }
    }
    m_end = ProfileEnd::too_long;
}
#pragma GCC diagnostic pop

// psi = k0 s + G k0 s^3 / 8, r = s - k0^2 s^3 / 6, zeta = k0 s^2 / 2 + (G k0 / 8 - k0^3 / 6) s^4
// / 4, v = k0 s^4 / 4: the regular solution of the equation at the apex (psi(0) = 0,
// sin(psi) / r -> k0), term by term.
ProfileState YoungLaplaceProfile::series(double s) const {
    const double k = m_k0, s2 = s * s;
    return {s - k * k * s * s2 / 6.0,
            0.5 * k * s2 + (m_g * k / 8.0 - k * k * k / 6.0) * s2 * s2 / 4.0,
            k * s + m_g * k * s * s2 / 8.0, 0.25 * k * s2 * s2};
}

ProfileState YoungLaplaceProfile::at(double s) const {
    s = std::clamp(s, 0.0, length());
    if (s <= m_s_start)
        return series(s);
    const auto it = std::upper_bound(m_s.begin(), m_s.end(), s);
    const std::size_t i = static_cast<std::size_t>(it - m_s.begin()) - 1;
    const double ds = s - m_s[i];
    if (ds == 0.0)
        return m_x[i];
    const YoungLaplace rhs{m_g, m_k0};
    Stepper stepper;
    State x = pack(m_x[i]);
    stepper.do_step(rhs, x, m_s[i], ds);
    return unpack(x);
}

double YoungLaplaceProfile::meridian_curvature(const ProfileState& x) const {
    return m_g * x.zeta + 2.0 * m_k0 - azimuthal_curvature(x);
}

double YoungLaplaceProfile::azimuthal_curvature(const ProfileState& x) const {
    // On the axis sin(psi) / r tends to k0 (the series).
    return x.r > 0.0 ? std::sin(x.psi) / x.r : m_k0;
}

} // namespace slosh::mesh
