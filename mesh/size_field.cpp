#include "mesh/size_field.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::mesh {

namespace {
constexpr double far_depth = 3.0;    // in free-surface radii
constexpr double far_growth = 1.5;   // below 1.84 (see SizeField::operator())
constexpr double max_exponent = 30.0;
// Graded neighbourhood of a wall corner, in free-surface radii: a fixed neighbourhood keeps the
// graded rate (Babuska-Kellogg-Pitkaranta); a quarter of a keeps its cost at a few times that of
// the ungraded mesh (a whole a made the lip tank's mesh ten times larger).
constexpr double corner_reach = 0.25;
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
            for (int k = 0; k <= 16; ++k) zmin = std::min(zmin, piece.curve->point(k / 16.0).z);
    for (auto [r0, r1] : g.free_surface)
        if (r0 > 0.0) m_surface = std::min(m_surface, (r1 - r0) / across_annulus);
    m_surface = std::min(m_surface, (g.fill_height - zmin) / across_depth);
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
    // size ~ rho^(1 - mu) with mu = min(1, (pi/alpha)/p) (Babuska-Kellogg-Pitkaranta grading).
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
            const double mu = std::abs(lambda - std::round(lambda)) < integer_exponent
                                  ? 1.0
                                  : std::min(1.0, lambda / std::max(1, o.element_order));
            m_contacts.push_back({p, alpha, 1.0 - mu, 0.0, contact ? a : corner_reach * a, contact});
        }
    }
    for (auto& c : m_contacts)
        c.base = smooth_size(c.p);
}

double SizeField::smooth_size(Point p) const {
    const double depth = std::max(0.0, m_h - p.z);
    // Far below the surface every mode has decayed (the slowest, m = 1 n = 1, like
    // exp(-1.84 d/a)); the error there scales like size^(2p) exp(-3.68 d/a), so the cap may grow
    // like exp(far_growth d/a) with far_growth < 1.84/p without that error growing with depth.
    const double far = std::max(0.0, depth / m_reach - far_depth);
    const double cap = m_global * std::exp(std::min(far_growth / m_order * far, max_exponent));
    return std::min(cap, m_surface * (1.0 + m_grading * depth / m_reach));
}

double SizeField::operator()(Point p) const {
    double s = smooth_size(p);
    // Each singular point grades the size from the smooth field's value there, within `reach`.
    for (const auto& c : m_contacts) {
        if (c.exponent <= 1e-12) continue;
        const double rho = distance(p, c.p);
        if (rho >= c.reach) continue;
        s = std::min(s, std::max(m_min, c.base * std::pow(rho / c.reach, c.exponent)));
    }
    return m_scale * s;
}

} // namespace slosh::mesh
