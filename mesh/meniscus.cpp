#include "mesh/meniscus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/toms748_solve.hpp>

#include "mesh/fill_volume.hpp"
#include "mesh/meniscus_profile.hpp"
#include "mesh/meniscus_wall.hpp"
#include "mesh/text_stream.hpp"

namespace slosh::mesh {

namespace {

// The apex curvature is k0 = curvature_floor sinh(u) in the tank's unit: the shooting variable
// u spans the many decades of k0 at a large Bond number (the apex is flat to exp(-sqrt(Bo)) and
// the wall layer grows like a Bessel function I_0 from it) as well as k0 = 0 (u = 0: a flat
// surface) and both signs. u = 700 is k0 = 5e3 / unit, a meniscus of 2e-4 of the tank; the least
// k0 that is not 0, 1e-300, is that of a wall layer at sqrt(Bo) = 690 on the tank's size.
constexpr double curvature_floor = 1e-300;
constexpr double max_u = 700.0;
// The apex stays this far (unit) inside the axis's ends.
constexpr double apex_margin = 1e-9;
// The integration's tolerance a step, relative to the solver's: the global error is the sum
// over the steps (hundreds).
constexpr double step_tolerance_ratio = 1e-3;
// A trial whose volume misses the target by more than this many times what the apex height's
// tolerance allows did not meet it; its contact point within corner_reach (unit) of a wall vertex
// passes through that corner.
constexpr double volume_slack = 1e3, corner_reach = 1e-6;
// Samples of the apex height between the axis's ends where the ends do not bracket the volume.
constexpr int apex_samples = 64;
// Iterations of each bracketed root (TOMS 748 converges in tens; the cap only bounds a hang).
constexpr std::uintmax_t max_root_iterations = 400;
// A meniscus meeting the wall tangentially (contact angle 0 or 180 degrees where the curve would
// cross the wall at any other angle) borders on curves that miss the wall: the angle reached
// falls like the square root of the distance in k0 from that border, and the bracket in k0 at
// double precision leaves about this much (rad; 1.3e-6 measured for theta = 0 at Bo = 1600 in a
// cylinder, 5e-7 at Bo = 0).
constexpr double tangential_angle_floor = 1e-5;

std::string num(double v, const char* unit) {
    TextStream os;
    os.precision(6);
    os << v;
    if (*unit != '\0')
        os << ' ' << unit;
    return os.str();
}

std::string degrees(double rad) {
    return num(rad * 180.0 / pi, "deg");
}

// The interior angle of the liquid at the contact: pi minus the turn from the wall's direction
// along the loop (upward, liquid on its left) to the meniscus's direction back to the axis.
double interior_angle(Point wall_direction, double psi) {
    const Point back{-std::cos(psi), -std::sin(psi)};
    const double turn = std::atan2(wall_direction.r * back.z - wall_direction.z * back.r,
                                   wall_direction.r * back.r + wall_direction.z * back.z);
    // A transversal crossing from inside the tank makes an angle in [0, pi]; rounding at a
    // tangential one may give a hair below 0, which the branch of atan2 would put near 2 pi.
    const double alpha = pi - turn;
    return alpha > 1.5 * pi ? alpha - two_pi : alpha;
}

struct Trial {
    MeniscusStatus status = MeniscusStatus::not_converged;
    double u = 0, k0 = 0, z0 = 0;
    std::shared_ptr<const YoungLaplaceProfile> profile;
    std::optional<MeniscusWall::Crossing> crossing;
    double residual = 0; // contact angle reached minus asked
    double volume = 0;   // unit^3
    /// Not regular: no apex height gives the volume, which jumps across z0 (where the meniscus
    /// passes through a corner of the wall and meets the piece beyond it far away, or not at all).
    bool volume_missed = false;

    bool regular() const { return status == MeniscusStatus::converged; }
    // The shooting function: the residual, or where none exists the side of the root the
    // failure lies on, as the largest residual of that sign: too curved toward the gas (k0 > 0:
    // a bubble, an apex that would lie below the bottom, a wall layer that turns over before the
    // wall) asks for a smaller k0, too curved toward the liquid for a larger one.
    double value() const {
        if (regular())
            return residual;
        return k0 > 0 ? -pi : pi;
    }
};

class Shooter {
  public:
    Shooter(const BoundaryLoop& loop, const MeniscusInput& in, double unit)
        : m_wall(loop, unit), m_in(in), m_unit(unit) {
        m_gravity = in.bond_number * (unit / in.reference_length) * (unit / in.reference_length);
        m_target = in.volume / (unit * unit * unit);
    }

    const MeniscusWall& wall() const { return m_wall; }
    double unit() const { return m_unit; }
    double contact_angle() const { return m_in.contact_angle; }

    Trial trial(double u) const {
        Trial t;
        t.u = u;
        t.k0 = curvature_floor * std::sinh(u);
        ProfileOptions o;
        o.gravity = m_gravity;
        o.apex_curvature = t.k0;
        o.tolerance = step_tolerance_ratio * m_in.tolerance;
        o.max_radius = m_wall.max_radius() * (1.0 + 1e-6) + 1e-9;
        o.max_length = 4.0 * m_wall.perimeter();
        auto profile = std::make_shared<const YoungLaplaceProfile>(o);
        t.profile = profile;
        const ProfileEnd end = profile->end();
        if (end == ProfileEnd::failed || end == ProfileEnd::too_long)
            return t; // not_converged
        const double v_end = profile->knots().back().v;
        bool undefined = false;
        auto excess = [&](double z0) {
            const auto c = m_wall.first_crossing(*profile, z0);
            if (c)
                return m_wall.volume_to(c->loop_curve, c->t) - pi * profile->at(c->s).v - m_target;
            // Closed on the axis inside the tank: the liquid around a bubble, or in a drop; the
            // volume joins the crossing curves' continuously where the closed curve touches the
            // wall.
            if (end == ProfileEnd::closed_up)
                return m_wall.capacity() - pi * v_end - m_target;
            if (end == ProfileEnd::closed_down)
                return -pi * v_end - m_target;
            undefined = true;
            return 0.0;
        };
        double lo = m_wall.axis_bottom() + apex_margin, hi = m_wall.axis_top() - apex_margin;
        double f_lo = excess(lo), f_hi = excess(hi);
        if (undefined)
            return t;
        // The volume grows with z0 while the meniscus meets the wall, but an apex placed high in a
        // widening tank may give a drop that closes on the axis short of the wall, holding less:
        // the ends then may show no change of sign though one lies between, or bracket a root
        // among the drops. The lowest change of sign is the meniscus that meets the wall.
        auto lowest_change = [&](double top) {
            double z = lo, f = f_lo;
            for (int k = 1; k <= apex_samples && !undefined; ++k) {
                const double zk = lo + (top - lo) * k / apex_samples, fk = excess(zk);
                if (fk >= 0) {
                    lo = z, f_lo = f, hi = zk, f_hi = fk;
                    return;
                }
                z = zk, f = fk;
            }
        };
        if (f_lo <= 0 && f_hi < 0)
            lowest_change(hi);
        if (undefined)
            return t;
        if (f_lo > 0) {
            t.status = MeniscusStatus::apex_below_bottom;
            return t;
        }
        if (f_hi < 0) {
            t.status = MeniscusStatus::apex_above_top;
            return t;
        }
        const double z_tol = step_tolerance_ratio * m_in.tolerance;
        auto root = [&] {
            std::uintmax_t iterations = max_root_iterations;
            const auto [a, b] = boost::math::tools::toms748_solve(
                excess, lo, hi, f_lo, f_hi,
                [z_tol](double x, double y) { return std::abs(y - x) <= z_tol; }, iterations);
            return 0.5 * (a + b);
        };
        // The apex height's tolerance leaves at most the widest section times it in the volume:
        // a volume missed by far more jumps across z0 (toms748 closed on the jump).
        const double allowed =
            volume_slack * z_tol * pi * m_wall.max_radius() * m_wall.max_radius();
        auto settle = [&] { // the crossing, the volume and the angle at t.z0
            t.crossing = m_wall.first_crossing(*profile, t.z0);
            if (!t.crossing)
                return false;
            const ProfileState x = profile->at(t.crossing->s);
            t.volume = m_wall.volume_to(t.crossing->loop_curve, t.crossing->t) - pi * x.v;
            const Point dw = m_wall.derivative(t.crossing->loop_curve, t.crossing->t);
            t.residual = interior_angle(dw, x.psi) - m_in.contact_angle;
            return std::abs(t.volume - m_target) <= allowed;
        };
        t.z0 = root();
        if (undefined)
            return t;
        if (!settle() && t.z0 > lo) { // a drop's root or a jump: a lower root that meets the wall?
            lowest_change(t.z0);
            if (undefined)
                return t;
            if (f_lo <= 0 && f_hi >= 0) {
                t.z0 = root();
                if (undefined)
                    return t;
                settle();
            }
        }
        if (!t.crossing) {
            t.status = MeniscusStatus::no_contact;
            return t;
        }
        if (std::abs(t.volume - m_target) > allowed) {
            t.status = MeniscusStatus::no_equilibrium;
            t.volume_missed = true;
            return t;
        }
        t.status = MeniscusStatus::converged;
        return t;
    }

  private:
    MeniscusWall m_wall;
    const MeniscusInput& m_in;
    double m_unit = 1, m_gravity = 0, m_target = 0;
};

std::string failure_reason(const Trial& t) {
    switch (t.status) {
    case MeniscusStatus::apex_below_bottom:
        return "the meniscus would reach below the tank's bottom on the axis (the liquid would "
               "leave the axis dry)";
    case MeniscusStatus::apex_above_top:
        return "the meniscus would reach above the tank's top on the axis (the gas would leave "
               "the axis)";
    case MeniscusStatus::no_contact:
        return "the surface closes on the axis without meeting the wall (a bubble or a drop)";
    default:
        return "the meniscus does not reach the wall";
    }
}

// Where a trial leaves the flat surface's neighbourhood: its contact point or its angle moved.
constexpr double departure = 1e-3;
// A contact point that moves farther than this (unit) in one step has jumped: the curve missed
// the wall where it was and met another part of it (a lid beyond a tangency).
constexpr double contact_jump = 2e-2;
// Steps in u along the branch: at most this (a factor 1.6 in k0), halved down to the least near a
// jump or the branch's end.
constexpr double branch_step = 0.5, least_branch_step = 1e-13;

// Two trials whose contact points lie on two wall pieces this close together (unit) met the wall
// on either side of the vertex between them.
constexpr double corner_gap = 1e-9;

bool moved(const Trial& a, const Trial& b, double by) {
    if (a.regular() != b.regular())
        return true;
    if (!a.regular())
        return false;
    return distance(a.crossing->p, b.crossing->p) > by || std::abs(a.residual - b.residual) > by;
}

// Follows the branch of menisci from the flat surface `a` (u = 0) toward the side its residual
// asks for (a contact angle above the one asked needs a meniscus more concave toward the gas):
// through the flat neighbourhood by doubling steps, then in steps short enough that the contact
// point moves continuously, up to the first change of sign. On return a and b bracket it (true),
// or b is where the branch ended without one (false). The root of the shooting function nearest
// the flat surface along the branch is the meniscus: a bracket of the whole range of u found a
// root where the contact jumped from a cone's wall to its lid past a tangency.
// How the branch ended: a bracket of the root (a and b on its two sides), at a corner of the wall
// that holds the line (a and b on its two sides, the angle's residual changing sign across it),
// or without either.
enum class BranchEnd { bracket, corner, none };

// A vertex of the wall between the two trials' contact points, which the contact point crossed
// continuously while the angle to the wall jumped by the wall's turn there.
bool across_corner(const Trial& a, const Trial& b) {
    return a.regular() && b.regular() && a.crossing->loop_curve != b.crossing->loop_curve &&
           distance(a.crossing->p, b.crossing->p) <= corner_gap;
}

BranchEnd follow_branch(const Shooter& shooter, Trial& a, Trial& b) {
    const double direction = a.value() > 0 ? 1.0 : -1.0;
    const Trial flat = a;
    auto sign = [](const Trial& t) { return t.value() > 0; };
    // Doubling while the surface stays flat, then bisection down to the departure.
    double step = 1.0;
    for (;; step *= 2.0) {
        b = shooter.trial(direction * std::min(std::abs(a.u) + step, max_u));
        if (moved(flat, b, departure) || sign(b) != sign(a) || std::abs(b.u) >= max_u)
            break;
        a = b;
    }
    while (std::abs(b.u - a.u) > branch_step) {
        const Trial mid = shooter.trial(0.5 * (a.u + b.u));
        if (moved(flat, mid, departure) || sign(mid) != sign(a))
            b = mid;
        else
            a = mid;
    }
    // Along the branch.
    step = std::abs(b.u - a.u);
    for (;;) {
        const bool jump = a.regular() && moved(a, b, contact_jump);
        if (sign(b) != sign(a) && (!jump || !b.regular()) && !b.volume_missed &&
            (a.regular() || step <= least_branch_step))
            return BranchEnd::bracket; // a continuous change of sign, or the branch's tangential
                                       // border
        if (sign(b) != sign(a) || jump || !b.regular()) {
            // Past the end of the branch or across a jump: closer.
            step *= 0.5;
            if (step <= least_branch_step) {
                // A corner: the angle jumps by the wall's turn while the contact point moves on.
                // Where the angle asked lies within the jump the edge holds the line (Gibbs's
                // condition); else the branch goes on along the next piece.
                if (across_corner(a, b)) {
                    if (sign(b) != sign(a))
                        return BranchEnd::corner;
                    a = b;
                } else if (const auto beyond =
                               a.regular() && b.volume_missed
                                   ? shooter.wall().beyond_corner(a.crossing->loop_curve,
                                                                  a.crossing->t, corner_reach)
                                   : std::nullopt) {
                    // a reached a corner past which the meniscus meets the wall far away or
                    // not at all: held there where the angle asked lies between its angles to
                    // the two pieces; else on past the menisci through the corner, to the first
                    // that meets the wall again.
                    const double residual_beyond =
                        interior_angle(*beyond, a.profile->at(a.crossing->s).psi) -
                        shooter.contact_angle();
                    if ((a.residual > 0) != (residual_beyond > 0)) {
                        b = a;
                        b.residual = residual_beyond;
                        return BranchEnd::corner;
                    }
                    Trial c = b;
                    for (double leap = least_branch_step; !c.regular(); leap *= 2.0) {
                        if (std::abs(b.u) + leap >= max_u)
                            return BranchEnd::none;
                        c = shooter.trial(direction * (std::abs(b.u) + leap));
                        if (!c.regular() && !c.volume_missed)
                            return BranchEnd::none;
                    }
                    a = c;
                    step = least_branch_step;
                } else
                    return sign(b) != sign(a) && !b.regular() ? BranchEnd::bracket
                                                              : BranchEnd::none;
            }
        } else {
            a = b;
            step = std::min(2.0 * step, branch_step);
        }
        if (std::abs(a.u) >= max_u)
            return BranchEnd::none;
        b = shooter.trial(direction * std::min(std::abs(a.u) + step, max_u));
    }
}

void check_input(const BoundaryLoop& loop, const MeniscusInput& in) {
    const double capacity = tank_capacity(loop);
    if (!std::isfinite(in.volume) || !(in.volume > 0.0) || !(in.volume < capacity))
        throw ContourError("meniscus: liquid volume " + num(in.volume, "m^3") +
                           " is not between 0 and the tank capacity " + num(capacity, "m^3"));
    if (!std::isfinite(in.bond_number) || in.bond_number < 0.0)
        throw ContourError("meniscus: Bond number " + num(in.bond_number, "") +
                           " must be finite and zero or positive");
    if (!std::isfinite(in.reference_length) || !(in.reference_length > 0.0))
        throw ContourError("meniscus: reference length " + num(in.reference_length, "m") +
                           " of the Bond number must be positive");
    if (!(in.contact_angle >= 0.0 && in.contact_angle <= pi))
        throw ContourError("meniscus: contact angle " + degrees(in.contact_angle) +
                           " is not between 0 and 180 deg");
    constexpr double finest = 1e-13, coarsest = 1e-3;
    if (!(in.tolerance >= finest && in.tolerance <= coarsest))
        throw ContourError("meniscus: tolerance " + num(in.tolerance, "") +
                           " is not between 1e-13 and 1e-3");
    if (in.points < 2)
        throw ContourError("meniscus: " + std::to_string(in.points) + " points asked, at least 2");
}

} // namespace

double bond_number(double density, double acceleration, double surface_tension, double length) {
    if (!std::isfinite(density) || !(density > 0.0))
        throw ContourError("Bond number: density " + num(density, "kg/m^3") + " must be positive");
    if (!std::isfinite(acceleration) || acceleration < 0.0)
        throw ContourError("Bond number: acceleration " + num(acceleration, "m/s^2") +
                           " must be zero or positive");
    if (!std::isfinite(surface_tension) || !(surface_tension > 0.0))
        throw ContourError("Bond number: surface tension " + num(surface_tension, "N/m") +
                           " must be positive");
    if (!std::isfinite(length) || !(length > 0.0))
        throw ContourError("Bond number: length " + num(length, "m") + " must be positive");
    return density * acceleration * length * length / surface_tension;
}

std::string to_string(MeniscusStatus s) {
    switch (s) {
    case MeniscusStatus::converged:
        return "converged";
    case MeniscusStatus::apex_below_bottom:
        return "apex below the bottom";
    case MeniscusStatus::apex_above_top:
        return "apex above the top";
    case MeniscusStatus::no_contact:
        return "no contact with the wall";
    case MeniscusStatus::no_equilibrium:
        return "no axisymmetric equilibrium";
    case MeniscusStatus::not_converged:
        return "not converged";
    }
    return "?";
}

MeniscusCurve::MeniscusCurve(std::shared_ptr<const YoungLaplaceProfile> profile, double unit,
                             double apex_height, double contact_s)
    : m_profile(std::move(profile)), m_unit(unit), m_z0(apex_height), m_contact_s(contact_s) {}

Point MeniscusCurve::point(double t) const {
    const ProfileState x = m_profile->at(t * m_contact_s);
    return {x.r * m_unit, (x.zeta + m_z0) * m_unit};
}

Point MeniscusCurve::derivative(double t) const {
    const ProfileState x = m_profile->at(t * m_contact_s);
    const double ds = m_contact_s * m_unit;
    return {ds * std::cos(x.psi), ds * std::sin(x.psi)};
}

int MeniscusCurve::sampling_hint() const {
    const auto& s = m_profile->knot_s();
    const auto steps = std::upper_bound(s.begin(), s.end(), m_contact_s) - s.begin();
    return std::max(8, static_cast<int>(steps));
}

std::vector<double> MeniscusCurve::level_crossings(double h) const {
    // Sign changes of z - h between samples at the steps' density, then bisection.
    const int n = 4 * sampling_hint();
    std::vector<double> t;
    auto f = [&](double u) { return point(u).z - h; };
    double fa = f(0.0);
    if (fa == 0.0)
        t.push_back(0.0);
    for (int k = 1; k <= n; ++k) {
        double a = static_cast<double>(k - 1) / n, b = static_cast<double>(k) / n;
        const double fb = f(b);
        if (fb == 0.0)
            t.push_back(b);
        else if (fa != 0.0 && (fa < 0) != (fb < 0)) {
            double fl = fa;
            constexpr int bisections = 60;
            for (int i = 0; i < bisections; ++i) {
                const double m = 0.5 * (a + b), fm = f(m);
                if ((fm < 0) == (fl < 0))
                    a = m, fl = fm;
                else
                    b = m;
            }
            t.push_back(0.5 * (a + b));
        }
        fa = fb;
    }
    return t;
}

MeniscusPoint MeniscusCurve::at(double s) const {
    const double su = std::clamp(s / m_unit, 0.0, m_contact_s);
    const ProfileState x = m_profile->at(su);
    return {su * m_unit,
            x.r * m_unit,
            (x.zeta + m_z0) * m_unit,
            x.psi,
            m_profile->meridian_curvature(x) / m_unit,
            m_profile->azimuthal_curvature(x) / m_unit};
}

namespace {

// The meniscus of the trial `best` into `m`, converged.
Meniscus held(const Shooter& shooter, const Trial& best, Meniscus m, const MeniscusInput& in) {
    const double unit = shooter.unit();
    const auto& c = *best.crossing;
    const ProfileState x = best.profile->at(c.s);
    const MeniscusWall& wall = shooter.wall();
    m.status = MeniscusStatus::converged;
    m.apex_height = best.z0 * unit;
    m.apex_curvature = best.k0 / unit;
    m.volume = best.volume * unit * unit * unit;
    m.angle_residual = best.residual;
    m.contact.p = unit * c.p;
    m.contact.loop_curve = c.loop_curve;
    m.contact.curve_t = c.t;
    m.contact.s = c.s * unit;
    m.contact.psi = x.psi;
    m.contact.contact_angle = best.residual + in.contact_angle;
    const Point d = wall.derivative(c.loop_curve, c.t),
                dd = wall.second_derivative(c.loop_curve, c.t);
    m.contact.wall_angle = std::atan2(d.z, d.r);
    m.contact.wall_curvature = (d.r * dd.z - d.z * dd.r) / std::pow(norm(d), 3) / unit;
    m.curve = std::make_shared<const MeniscusCurve>(best.profile, unit, best.z0, c.s);
    for (int k = 0; k < in.points; ++k)
        m.points.push_back(m.curve->at(m.curve->arc_length() * k / (in.points - 1)));
    return m;
}

} // namespace

Meniscus solve_meniscus(const BoundaryLoop& loop, const MeniscusInput& in) {
    check_input(loop, in);
    const double unit = loop.length_scale;
    const Shooter shooter(loop, in, unit);
    Meniscus m;
    m.flat_height = height_for_volume(loop, in.volume);

    // Bracket the root in u along the branch of menisci that grows continuously out of the flat
    // surface (u = 0; follow_branch).
    Trial a = shooter.trial(0.0);
    Trial best = a;
    if (!(a.regular() && std::abs(a.residual) <= in.tolerance)) {
        Trial b;
        const BranchEnd end = follow_branch(shooter, a, b);
        if (end == BranchEnd::none) {
            m.status = MeniscusStatus::no_equilibrium;
            m.message =
                "no axisymmetric meniscus meets the wall at " + degrees(in.contact_angle) +
                " with Bond number " + num(in.bond_number, "") + " (on " +
                num(in.reference_length, "m") +
                "): from the flat surface to the apex "
                "curvature " +
                num(b.k0 / unit, "1/m") + " the contact angle reaches " +
                (a.regular() ? degrees(a.residual + in.contact_angle) : std::string("no value")) +
                " at most, beyond which " + failure_reason(b);
            return m;
        }
        if (end == BranchEnd::corner) {
            // Held at the corner: the meniscus that reaches it, the side before it (its contact
            // point within corner_gap of the vertex); its angle to the wall beyond says how far
            // the edge holds it.
            m.corner_angle_beyond = b.residual + in.contact_angle;
            m.at_corner = true;
            return held(shooter, a, m, in);
        }
        Trial lo = a.u < b.u ? a : b, hi = a.u < b.u ? b : a;
        auto f = [&](double u) {
            Trial t = shooter.trial(u);
            // Keep the ends of the bracket: the root's two sides.
            if ((t.value() > 0) == (lo.value() > 0))
                lo = t;
            else
                hi = t;
            return t.value();
        };
        std::uintmax_t iterations = max_root_iterations;
        boost::math::tools::toms748_solve(
            f, lo.u, hi.u, lo.value(), hi.value(),
            [](double x, double y) {
                return std::abs(y - x) <= 4.0 * std::numeric_limits<double>::epsilon() *
                                              std::max({1.0, std::abs(x), std::abs(y)});
            },
            iterations);
        const bool pick_lo =
            lo.regular() && (!hi.regular() || std::abs(lo.residual) <= std::abs(hi.residual));
        best = pick_lo ? lo : hi;
        const Trial& other = pick_lo ? hi : lo;
        const double acceptance = other.regular()
                                      ? 10.0 * in.tolerance
                                      : std::max(10.0 * in.tolerance, tangential_angle_floor);
        if (!best.regular() || std::abs(best.residual) > acceptance) {
            m.status = best.regular() ? MeniscusStatus::no_equilibrium : best.status;
            m.message = "no axisymmetric meniscus meets the wall at " + degrees(in.contact_angle) +
                        " with Bond number " + num(in.bond_number, "") + " (on " +
                        num(in.reference_length, "m") + ")";
            if (best.regular())
                m.message += ": the closest is " + degrees(best.residual + in.contact_angle) +
                             ", beyond which " + failure_reason(other);
            else
                m.message += ": " + failure_reason(best);
            return m;
        }
    }

    return held(shooter, best, m, in);
}

} // namespace slosh::mesh
