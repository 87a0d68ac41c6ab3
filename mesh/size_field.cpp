#include "mesh/size_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace slosh::mesh {

namespace {
constexpr double far_depth = 3.0;  // in free-surface radii
constexpr double far_growth = 1.5; // below 1.84 (see SizeField::operator())
constexpr double max_exponent = 30.0;
// The grading's mu is this fraction of the smallest that keeps the rate: Babuska, Kellogg and
// Pitkaranta's size ~ rho^(1 - mu) needs mu < (pi/alpha)/p strictly (mu equal to it loses a
// logarithm). Measured at the overhang's 270-degree corner, P2, six meshes: orders 3.0 to 3.9 and
// errors 1.8e-5 to 1.9e-8 with the limit itself; 3.4 to 4.0 and 1.3e-5 to 6.6e-9 with 0.75, for
// 4 % more unknowns.
constexpr double grading_margin = 0.75;
// Graded neighbourhood of a wall corner, in free-surface radii: a fixed neighbourhood keeps the
// graded rate (Babuska-Kellogg-Pitkaranta); a quarter of a keeps its cost at a few times that of
// the ungraded mesh (a whole a made the lip tank's mesh ten times larger).
constexpr double corner_reach = 0.25;
// Exponents at or below this are ungraded corners (integer pi/alpha gives exactly 0).
constexpr double no_grading = 1e-12;
// Points of a curved free surface the depth is interpolated between, at least.
constexpr int meniscus_samples = 256;
} // namespace

SizeField::SizeField(const LiquidRegion& g, const MeshOptions& o) {
    const double a = g.surface_radius();
    m_h = g.fill_height;
    m_global = o.global_size * a;
    m_surface = o.surface_size * a;
    // Thin pools (an annulus between a wall and a convex bulkhead, a nearly empty dome) need a
    // few elements across each annular free surface and across their depth, whatever a is.
    constexpr double across_annulus = 8.0, across_depth = 2.0;
    double zmin = g.fill_height;
    for (const auto& loop : g.loops)
        for (const auto& piece : loop)
            for (int k = 0; k <= 16; ++k)
                zmin = std::min(zmin, piece.curve->point(k / 16.0).z);
    for (auto [r0, r1] : g.free_surface)
        if (r0 > 0.0)
            m_surface = std::min(m_surface, (r1 - r0) / across_annulus);
    // A curved surface (the meniscus): its height over r, for the depth, sampled at the
    // curve's own density.
    double lowest_surface = g.fill_height;
    if (g.meniscus) {
        const int samples = std::max(meniscus_samples, 4 * g.meniscus->sampling_hint());
        std::vector<Point> p;
        for (int k = 0; k <= samples; ++k)
            p.push_back(g.meniscus->point(static_cast<double>(k) / samples));
        std::sort(p.begin(), p.end(), [](Point p0, Point p1) { return p0.r < p1.r; });
        for (const Point q : p) {
            m_surface_r.push_back(q.r);
            m_surface_z.push_back(q.z);
            lowest_surface = std::min(lowest_surface, q.z);
        }
    }
    m_surface = std::min(m_surface, (lowest_surface - zmin) / across_depth);
    m_global = std::max(m_global, m_surface);
    m_grading = o.grading;
    m_min = o.min_size * a;
    m_reach = a;
    m_scale = o.scale;
    m_order = std::max(1, o.element_order);
    // Singular points: every vertex of the section's boundary between two pieces that are walls
    // or free surface (not the axis, a symmetry line). Near a corner of interior angle alpha
    // between Neumann walls, or a wall and the free surface, the potential behaves like
    // rho^(pi/alpha) (Grisvard, "Elliptic Problems in Nonsmooth Domains", 1985, sec. 5.1);
    // degree-p elements keep their eigenvalue rate 2p when the mesh is graded as
    // size ~ rho^(1 - mu) with mu below (pi/alpha)/p (Babuska-Kellogg-Pitkaranta grading).
    // An integer pi/alpha (90 degrees, a straight continuation) is a smooth corner.
    for (const auto& loop : g.loops) {
        const std::size_t n = loop.size();
        for (std::size_t i = 0; i < n; ++i) {
            const auto& in = loop[i];
            const auto& out = loop[(i + 1) % n];
            if (in.tag == BoundaryTag::axis || out.tag == BoundaryTag::axis)
                continue;
            const bool contact =
                in.tag == BoundaryTag::free_surface || out.tag == BoundaryTag::free_surface;
            if (in.tag == BoundaryTag::free_surface && out.tag == BoundaryTag::free_surface)
                continue;
            const Point p = in.curve->end();
            const Point d_in = in.curve->derivative(1.0), d_out = out.curve->derivative(0.0);
            // The loop is counter-clockwise (liquid on the left): the interior angle is pi minus
            // the turning angle from the incoming to the outgoing direction.
            const double turn = std::atan2(d_in.r * d_out.z - d_in.z * d_out.r,
                                           d_in.r * d_out.r + d_in.z * d_out.z);
            const double alpha = pi - turn;
            const double lambda = pi / alpha;
            constexpr double integer_exponent = 1e-6;
            // A corner smooth enough for the order (lambda >= p) needs no grading.
            const double ratio = lambda / std::max(1, o.element_order);
            const double mu =
                std::abs(lambda - std::round(lambda)) < integer_exponent || ratio >= 1.0
                    ? 1.0
                    : grading_margin * ratio;
            m_contacts.push_back(
                {p, alpha, 1.0 - mu, 0.0, contact ? a : corner_reach * a, contact});
        }
    }
    for (auto& c : m_contacts)
        c.base = smooth_size(c.p);
    build_index();
}

double SizeField::smooth_size(Point p) const {
    const double depth = std::max(0.0, surface_height(p.r) - p.z);
    // Far below the surface every mode has decayed (the slowest, m = 1 n = 1, like
    // exp(-1.84 d/a)); the error there scales like size^(2p) exp(-3.68 d/a), so the cap may grow
    // like exp(far_growth d/a) with far_growth < 1.84/p without that error growing with depth.
    const double far = std::max(0.0, depth / m_reach - far_depth);
    const double cap = m_global * std::exp(std::min(far_growth / m_order * far, max_exponent));
    return std::min(cap, m_surface * (1.0 + m_grading * depth / m_reach));
}

double SizeField::surface_height(double r) const {
    if (m_surface_r.empty())
        return m_h;
    const auto it = std::upper_bound(m_surface_r.begin(), m_surface_r.end(), r);
    if (it == m_surface_r.begin())
        return m_surface_z.front();
    if (it == m_surface_r.end())
        return m_surface_z.back();
    const auto k = static_cast<std::size_t>(it - m_surface_r.begin());
    const double r0 = m_surface_r[k - 1], r1 = m_surface_r[k];
    const double w = r1 > r0 ? (r - r0) / (r1 - r0) : 0.0;
    return m_surface_z[k - 1] + w * (m_surface_z[k] - m_surface_z[k - 1]);
}

// Each singular point grades the size from the smooth field's value there, within `reach`.
double SizeField::graded(double s, const ContactPoint& c, Point p) const {
    const double rho = distance(p, c.p);
    if (rho >= c.reach)
        return s;
    return std::min(s, std::max(m_min, c.base * std::pow(rho / c.reach, c.exponent)));
}

namespace {
// Rounding margin of the shortcuts below (hypot, pow, log2 and the arithmetic are within a few
// ulps): a shortcut that skipped a point a rounding too early would change the size.
constexpr double shortcut_slack = 1e-9;
} // namespace

// graded() without its hypot and pow where they cannot lower s: beyond the reach (squared
// distances), or where the grading's linear bound already reaches s (rho / reach below 1 to an
// exponent below 1 is at least rho / reach). Otherwise graded() itself, so the value is the scan's.
double SizeField::graded_fast(double s, const ContactPoint& c, Point p) const {
    const double dr = p.r - c.p.r, dz = p.z - c.p.z;
    const double d2 = dr * dr + dz * dz;
    if (d2 * (1.0 - shortcut_slack) >= c.reach * c.reach)
        return s;
    if (c.exponent <= 1.0 &&
        (1.0 - shortcut_slack) * std::max(m_min, c.base * std::sqrt(d2) / c.reach) >= s)
        return s;
    return graded(s, c, p);
}

double SizeField::graded_radius(const ContactPoint& c, double size) const {
    // graded(): m_scale * max(m_min, base (rho / reach)^exponent) < size inverted (the floor
    // only raises the size); at or beyond the reach the grading gives nothing smaller.
    if (!(c.exponent > no_grading) || !(size < m_scale * c.base))
        return c.reach;
    return c.reach * std::pow(size / (m_scale * c.base), 1.0 / c.exponent);
}

double SizeField::graded_radius_bound(const ContactPoint& c, double size) const {
    // graded_radius's pow has a base below 1 and a power 1 / exponent of at least 1 (exponents of
    // at most 1): at most its base, and reach times it at most reach times the base, give or take
    // a few ulps, which the factor covers.
    if (!(c.exponent > no_grading) || !(size < m_scale * c.base) || !(c.exponent <= 1.0))
        return c.reach;
    return std::min(c.reach, c.reach * (size / (m_scale * c.base)) * (1.0 + 1e-9));
}

double SizeField::by_scan(Point p) const {
    double s = smooth_size(p);
    for (const auto& c : m_contacts)
        if (c.exponent > no_grading)
            s = graded(s, c, p);
    return m_scale * s;
}

namespace {
// Points in a leaf of the tree: few, since a node's log2 bound costs less than a point's hypot and
// pow (zigzag_wall 8e4: 4.0 s CPU with 4, 4.2 with 8, 4.6 with 16, 5.7 with 32); more than one,
// so the tree's nodes stay fewer than the points.
constexpr std::size_t leaf_points = 4;
// A node's lower bound is compared with this relative margin: hypot and pow are rounded, and a
// bound a rounding above a member's value must not skip it (the result would then differ from
// the scan's).
constexpr double bound_slack = 1e-9;
} // namespace

std::uint32_t SizeField::build_node(std::size_t begin, std::size_t end) {
    Node n;
    n.begin = static_cast<std::uint32_t>(begin);
    n.end = static_cast<std::uint32_t>(end);
    n.lo = {HUGE_VAL, HUGE_VAL};
    n.hi = {-HUGE_VAL, -HUGE_VAL};
    for (std::size_t k = begin; k < end; ++k) {
        const auto& c = m_graded[k];
        n.lo = {std::min(n.lo.r, c.p.r), std::min(n.lo.z, c.p.z)};
        n.hi = {std::max(n.hi.r, c.p.r), std::max(n.hi.z, c.p.z)};
        n.base_min = std::min(n.base_min, c.base);
        n.reach_max = std::max(n.reach_max, c.reach);
        n.exponent_max = std::max(n.exponent_max, c.exponent);
    }
    n.log2_base_min = std::log2(n.base_min);
    n.log2_reach_max = std::log2(n.reach_max);
    const auto at = static_cast<std::uint32_t>(m_nodes.size());
    m_nodes.push_back(n);
    if (end - begin <= leaf_points)
        return at;
    // Split at the median of the wider side: a balanced tree, whose depth bounds the query's stack.
    const bool by_r = n.hi.r - n.lo.r >= n.hi.z - n.lo.z;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(m_graded.begin() + static_cast<std::ptrdiff_t>(begin),
                     m_graded.begin() + static_cast<std::ptrdiff_t>(mid),
                     m_graded.begin() + static_cast<std::ptrdiff_t>(end),
                     [by_r](const ContactPoint& a, const ContactPoint& b) {
                         return by_r ? a.p.r < b.p.r : a.p.z < b.p.z;
                     });
    const std::uint32_t left = build_node(begin, mid);
    const std::uint32_t right = build_node(mid, end);
    m_nodes[at].left = left;
    m_nodes[at].right = right;
    return at;
}

void SizeField::build_index() {
    for (const auto& c : m_contacts)
        if (c.exponent > no_grading)
            m_graded.push_back(c);
    m_log2_min = std::log2(m_min);
    if (m_graded.empty())
        return; // no node: no query looks further than the smooth field
    m_nodes.reserve(2 * (m_graded.size() / leaf_points + 1));
    build_node(0, m_graded.size());
}

// No member of n gives p a size whose log2 is below this: each is at least the node's distance
// from p, its reach at most the node's largest, its exponent at most the largest (rho/reach below
// 1 raised to a larger power is smaller) and its base at least the smallest. Beyond the largest
// reach no member grades p at all. In log2 space the bound costs one log2 (of the squared
// distance) where it cost a hypot and a pow; the margin covers the rounding of each term, so the
// bound stays below every member's value and the size stays the scan's.
double SizeField::log2_lower_bound(const Node& n, Point p) const {
    const double dr = std::max({n.lo.r - p.r, 0.0, p.r - n.hi.r});
    const double dz = std::max({n.lo.z - p.z, 0.0, p.z - n.hi.z});
    const double d2 = dr * dr + dz * dz;
    if (d2 * (1.0 - bound_slack) >= n.reach_max * n.reach_max)
        return HUGE_VAL;
    // d2 = 0 gives -inf here (the exponent is positive): the floor decides.
    const double t = n.log2_base_min + n.exponent_max * (0.5 * std::log2(d2) - n.log2_reach_max);
    const double b = std::max(m_log2_min, t);
    return b - bound_slack * (1.0 + std::abs(b) + 2.0 * std::abs(n.log2_base_min));
}

double SizeField::operator()(Point p) const {
    double s = smooth_size(p);
    if (m_nodes.empty())
        return m_scale * s;
    // Depth-first, the child of the smaller bound first: the size found there is near the final
    // one and prunes its sibling, which waits on the stack with its bound (s may have fallen
    // below it meanwhile). Ordering by distance instead left most of a zigzag's nodes unpruned:
    // the corners that decide a size are not the nearest (the smooth field grows with depth).
    struct Pending {
        std::uint32_t node;
        double bound;
    };
    std::array<Pending, max_depth> stack;
    std::size_t top = 0;
    double log2_s = std::log2(s); // the bounds' space
    stack[top++] = {0, log2_lower_bound(m_nodes[0], p)};
    while (top > 0) {
        const Pending next = stack[--top];
        if (!(next.bound < log2_s))
            continue;
        const Node& n = m_nodes[next.node];
        if (n.left == 0) {
            const double before = s;
            for (std::uint32_t k = n.begin; k < n.end; ++k)
                s = graded_fast(s, m_graded[k], p);
            if (s != before)
                log2_s = std::log2(s);
            continue;
        }
        const Pending a{n.left, log2_lower_bound(m_nodes[n.left], p)};
        const Pending b{n.right, log2_lower_bound(m_nodes[n.right], p)};
        const bool a_first = a.bound <= b.bound;
        stack[top++] = a_first ? b : a;
        stack[top++] = a_first ? a : b;
    }
    return m_scale * s;
}

} // namespace slosh::mesh
