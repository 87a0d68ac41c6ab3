#include "mesh/meniscus_wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

namespace slosh::mesh {

namespace {

// Gauss-Legendre, 5 points on [-1, 1] (half, symmetric), per sub-interval of a piece (as many
// as the piece's sampling hint, at least 8): exact for r^2 dz on a line (degree 2).
constexpr std::array<double, 3> gl_x = {0.0, 0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 3> gl_w = {0.5688888888888889, 0.4786286704993665, 0.2369268850561891};

// Polyline pieces of a curved wall piece for the crossing search: the chords bracket the
// crossings, Newton on the true curve then finds them.
constexpr int min_curve_pieces = 64;
// A crossing's parameters on a chord and a wall segment may stray this far outside [0, 1]
// (rounding at a segment's shared end).
constexpr double end_slack = 1e-12;
// Newton on the true curves: iterations and the step (unit) at which it has converged.
constexpr int newton_iterations = 60;
constexpr double newton_step = 1e-15;
// Cells a side of the segment grid, at most.
constexpr double max_cells_a_side = 512;
// Steps of the profile searched beyond a crossing of the wall's polyline for the true wall's.
constexpr std::size_t max_settle_steps = 256;
// Parameter step of the central difference for the second derivative: its error is of order
// step^2 relative, 1e-10.
constexpr double second_derivative_step = 1e-5;

double cross(Point a, Point b) {
    return a.r * b.z - a.z * b.r;
}

} // namespace

MeniscusWall::MeniscusWall(const BoundaryLoop& loop, double unit) : m_loop(&loop), m_unit(unit) {
    const std::size_t n = loop.curves.size();
    std::size_t axis = n;
    for (std::size_t i = 0; i < n; ++i)
        if (loop.curves[i].tag == BoundaryTag::axis)
            axis = i;
    if (axis == n)
        throw ContourError("the meniscus needs a tank on the axis: this contour is closed off it "
                           "(a torus, an annulus) and its free surface cannot cross the axis");
    const Point a0 = loop.curves[axis].curve->start(), a1 = loop.curves[axis].curve->end();
    m_axis_top = std::max(a0.z, a1.z) / unit;
    m_axis_bottom = std::min(a0.z, a1.z) / unit;
    m_position.assign(n, n);
    for (std::size_t k = 1; k < n; ++k) {
        const std::size_t i = (axis + k) % n;
        m_position[i] = m_order.size();
        m_order.push_back(i);
    }
    double total = 0;
    for (std::size_t i : m_order) {
        m_volume_before.push_back(total);
        total += volume_to(i, 1.0) - m_volume_before.back();
    }
    m_capacity = total;

    // The polyline of the wall, bucketed.
    for (std::size_t i : m_order) {
        const Curve& c = *loop.curves[i].curve;
        m_perimeter += c.length() / unit;
        const int pieces = c.kind() == "line" ? 1 : std::max(min_curve_pieces, c.sampling_hint());
        for (int k = 0; k < pieces; ++k) {
            const double ta = static_cast<double>(k) / pieces,
                         tb = static_cast<double>(k + 1) / pieces;
            m_segments.push_back({point(i, ta), point(i, tb), i, ta, tb});
        }
    }
    m_perimeter += (m_axis_top - m_axis_bottom);
    std::vector<Segment> plain;
    for (const auto& w : m_segments)
        plain.push_back({w.a, w.b});
    m_grid = std::make_unique<SegmentGrid>(plain, max_cells_a_side);
    m_max_radius = m_grid->hi().r;
}

Point MeniscusWall::point(std::size_t i, double t) const {
    return (1.0 / m_unit) * m_loop->curves[i].curve->point(t);
}

Point MeniscusWall::derivative(std::size_t i, double t) const {
    return (1.0 / m_unit) * m_loop->curves[i].curve->derivative(t);
}

Point MeniscusWall::second_derivative(std::size_t i, double t) const {
    const double a = std::max(0.0, t - second_derivative_step),
                 b = std::min(1.0, t + second_derivative_step);
    return (1.0 / (b - a)) * (derivative(i, b) - derivative(i, a));
}

double MeniscusWall::volume_to(std::size_t i, double t) const {
    const std::size_t pos = m_position[i];
    const double before = pos < m_volume_before.size() ? m_volume_before[pos] : 0.0;
    const Curve& c = *m_loop->curves[i].curve;
    const int parts = std::max(8, c.sampling_hint());
    double sum = 0;
    for (int k = 0; k < parts; ++k) {
        const double a = t * k / parts, h = t / parts;
        for (std::size_t q = 0; q < gl_x.size(); ++q)
            for (double sgn : {-1.0, 1.0}) {
                if (q == 0 && sgn > 0)
                    continue; // the centre node once
                const double u = a + 0.5 * h * (1.0 + sgn * gl_x[q]);
                const Point p = point(i, u), d = derivative(i, u);
                sum += 0.5 * h * gl_w[q] * p.r * p.r * d.z;
            }
    }
    return before + pi * sum;
}

std::optional<std::size_t> MeniscusWall::nearest_segment(Point p, double radius) const {
    std::optional<std::size_t> best;
    double best_d = radius;
    m_grid->any_in_box(
        {p.r - radius, p.z - radius}, {p.r + radius, p.z + radius}, [&](std::size_t i) {
            const WallSegment& w = m_segments[i];
            const Point e = w.b - w.a;
            const double len2 = e.r * e.r + e.z * e.z;
            const double u =
                len2 > 0 ? std::clamp(((p.r - w.a.r) * e.r + (p.z - w.a.z) * e.z) / len2, 0.0, 1.0)
                         : 0.0;
            const double d = distance(p, w.a + u * e);
            if (d < best_d)
                best_d = d, best = i;
            return false;
        });
    return best;
}

std::optional<Point> MeniscusWall::beyond_corner(std::size_t c, double t, double reach) const {
    const std::size_t pos = m_position[c];
    const Point here = point(c, t);
    // A turn of the direction below this is a smooth joint, not a corner.
    constexpr double least_turn = 1e-9;
    auto across = [&](Point before, Point after) -> std::optional<Point> {
        const double turn =
            std::atan2(cross(before, after), before.r * after.r + before.z * after.z);
        return std::abs(turn) > least_turn ? std::optional<Point>(after) : std::nullopt;
    };
    if (pos + 1 < m_order.size() && distance(here, point(c, 1.0)) <= reach)
        if (auto d = across(derivative(c, 1.0), derivative(m_order[pos + 1], 0.0)))
            return d;
    if (pos > 0 && distance(here, point(c, 0.0)) <= reach)
        if (across(derivative(m_order[pos - 1], 1.0), derivative(c, 0.0)))
            return derivative(m_order[pos - 1], 1.0);
    return std::nullopt;
}

double MeniscusWall::signed_distance(Point p, std::size_t& c, double& t) const {
    for (int it = 0; it < newton_iterations; ++it) {
        const Point w = point(c, t), d = derivative(c, t);
        const double len2 = d.r * d.r + d.z * d.z;
        const double dt = ((p.r - w.r) * d.r + (p.z - w.z) * d.z) / len2;
        double next = t + dt;
        const std::size_t pos = m_position[c];
        if (next < 0.0 && t == 0.0 && pos > 0) {
            c = m_order[pos - 1];
            next = 1.0;
        } else if (next > 1.0 && t == 1.0 && pos + 1 < m_order.size()) {
            c = m_order[pos + 1];
            next = 0.0;
        }
        next = std::clamp(next, 0.0, 1.0);
        const bool done = std::abs(next - t) * std::sqrt(len2) < newton_step;
        t = next;
        if (done)
            break;
    }
    const Point w = point(c, t), d = derivative(c, t);
    // The foot at a corner between two pieces: inside a convex corner is left of both pieces'
    // tangents, inside a reflex one left of either (the nearer piece's side alone put points
    // beyond a tank's rim inside).
    const std::size_t pos = m_position[c];
    const bool at_start = t == 0.0 && pos > 0, at_end = t == 1.0 && pos + 1 < m_order.size();
    if (at_start || at_end) {
        const Point other =
            at_start ? derivative(m_order[pos - 1], 1.0) : derivative(m_order[pos + 1], 0.0);
        const Point in = at_start ? other : d, out = at_start ? d : other;
        const bool left_in = cross(in, p - w) > 0.0, left_out = cross(out, p - w) > 0.0;
        const bool inside = cross(in, out) >= 0.0 ? left_in && left_out : left_in || left_out;
        return inside ? distance(p, w) : -distance(p, w);
    }
    return cross(d, p - w) / norm(d);
}

std::optional<MeniscusWall::Crossing> MeniscusWall::first_crossing(const YoungLaplaceProfile& g,
                                                                   double z0) const {
    const auto& s = g.knot_s();
    const auto& x = g.knots();
    auto at = [&](std::size_t i) { return Point{x[i].r, x[i].zeta + z0}; };
    // Distances of the knots from the wall within a step's reach (HUGE_VAL: farther).
    std::vector<double> near(x.size(), HUGE_VAL);
    std::vector<std::pair<std::size_t, double>> foot(x.size());
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const Point p = at(i), q = at(i + 1);
        const double step = distance(p, q);
        if (const auto k = nearest_segment(q, step)) {
            const WallSegment& w = m_segments[*k];
            std::size_t c = w.loop_curve;
            double t = 0.5 * (w.ta + w.tb);
            near[i + 1] = signed_distance(q, c, t);
            foot[i + 1] = {c, t};
        }
        // A chord across the wall: the profile crosses it (transversally) in the step.
        const Point lo{std::min(p.r, q.r), std::min(p.z, q.z)},
            hi{std::max(p.r, q.r), std::max(p.z, q.z)};
        double best = HUGE_VAL, best_t = 0;
        std::size_t best_curve = 0;
        const Point d = q - p;
        m_grid->any_in_box(lo, hi, [&](std::size_t j) {
            const WallSegment& w = m_segments[j];
            const Point e = w.b - w.a;
            const double den = cross(d, e);
            if (den == 0.0)
                return false;
            const double a = cross(w.a - p, e) / den, b = cross(w.a - p, d) / den;
            if (a < 0.0 || a > 1.0 + end_slack || b < -end_slack || b > 1.0 + end_slack)
                return false;
            if (a < best) {
                best = a;
                best_t = w.ta + std::clamp(b, 0.0, 1.0) * (w.tb - w.ta);
                best_curve = w.loop_curve;
            }
            return false;
        });
        // A knot nearest the wall among its neighbours, within a step of it: the profile may
        // pass beyond the wall and back inside the steps on either side.
        if (i >= 1 && near[i] < HUGE_VAL && near[i] <= near[i - 1] && near[i] <= near[i + 1] &&
            near[i] < step) {
            if (auto c = graze(g, z0, s[i - 1], s[i + 1], foot[i].first, foot[i].second))
                if (best > 1.0 + end_slack || c->s <= s[i] + best * (s[i + 1] - s[i]))
                    return c;
        }
        if (best <= 1.0 + end_slack)
            if (auto c = settle(g, z0, i, best_curve, best_t))
                return c;
    }
    return std::nullopt;
}

// The chord of step i crosses the wall's polyline; the true wall, a little outside or inside
// its polyline, is crossed in a step nearby: the first step, counting from the last knot inside
// the true wall, whose end lies outside it (or where the profile grazes beyond it).
std::optional<MeniscusWall::Crossing> MeniscusWall::settle(const YoungLaplaceProfile& g, double z0,
                                                           std::size_t i, std::size_t c,
                                                           double t) const {
    const auto& s = g.knot_s();
    const auto& x = g.knots();
    auto h = [&](std::size_t k) { return signed_distance({x[k].r, x[k].zeta + z0}, c, t); };
    std::size_t j = i;
    double hj = h(j);
    while (!(hj > 0.0) && j > 0)
        hj = h(--j);
    if (!(hj > 0.0))
        return std::nullopt;
    double before = HUGE_VAL;
    for (std::size_t k = j; k + 1 < x.size() && k < j + max_settle_steps; ++k) {
        const double next = h(k + 1);
        if (!(next > 0.0))
            return refine(g, z0, s[k], s[k + 1], c, t);
        if (k > 0 && hj <= before && hj <= next)
            if (auto cr = graze(g, z0, s[k - 1], s[k + 1], c, t))
                return cr;
        before = hj;
        hj = next;
    }
    return std::nullopt;
}

double MeniscusWall::distance_at(const YoungLaplaceProfile& g, double z0, double s, std::size_t& c,
                                 double& t) const {
    const ProfileState x = g.at(s);
    return signed_distance({x.r, x.zeta + z0}, c, t);
}

std::optional<MeniscusWall::Crossing> MeniscusWall::refine(const YoungLaplaceProfile& g, double z0,
                                                           double a, double b, std::size_t c,
                                                           double t) const {
    auto h = [&](double s) { return distance_at(g, z0, s, c, t); };
    const double ha = h(a), hb = h(b);
    if (!(ha > 0.0) || !(hb <= 0.0)) {
        // Both ends on one side: a chord across a corner of the wall polyline only, or a
        // profile crossing twice in the step; the crossing of the true curves, if any, is the
        // graze's.
        return ha > 0.0 && hb > 0.0 ? graze(g, z0, a, b, c, t) : std::nullopt;
    }
    std::uintmax_t iterations = newton_iterations;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        h, a, b, ha, hb,
        [](double u, double v) {
            return std::abs(v - u) <= newton_step * std::max(1.0, std::abs(u));
        },
        iterations);
    const double s = hi; // the outside end: on the wall to the bracket's width
    h(s);
    return Crossing{c, t, s, point(c, t)};
}

std::optional<MeniscusWall::Crossing> MeniscusWall::graze(const YoungLaplaceProfile& g, double z0,
                                                          double a, double b, std::size_t c,
                                                          double t) const {
    auto h = [&](double s) { return distance_at(g, z0, s, c, t); };
    constexpr int bits = std::numeric_limits<double>::digits;
    std::uintmax_t iterations = newton_iterations;
    const auto [s_min, h_min] = boost::math::tools::brent_find_minima(h, a, b, bits, iterations);
    if (!(h_min <= 0.0))
        return std::nullopt;
    return refine(g, z0, a, s_min, c, t);
}

} // namespace slosh::mesh
