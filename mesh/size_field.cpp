#include "mesh/size_field.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::mesh {

namespace {
constexpr double far_depth = 3.0;    // in free-surface radii
constexpr double far_growth = 1.5;   // below 1.84 (see SizeField::operator())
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
            const double mu = std::abs(lambda - std::round(lambda)) < integer_exponent || ratio >= 1.0
                                  ? 1.0
                                  : grading_margin * ratio;
            m_contacts.push_back({p, alpha, 1.0 - mu, 0.0, contact ? a : corner_reach * a, contact});
        }
    }
    for (auto& c : m_contacts)
        c.base = smooth_size(c.p);
    build_index();
}

void SizeField::build_index() {
    std::vector<std::size_t> graded_points;
    for (std::size_t i = 0; i < m_contacts.size(); ++i)
        if (m_contacts[i].exponent > no_grading) graded_points.push_back(i);
    if (graded_points.empty()) return; // m_nr = 0: no query looks further than the smooth field
    m_grid_lo = {1e300, 1e300};
    m_grid_hi = {-1e300, -1e300};
    double smallest_reach = 1e300;
    for (std::size_t i : graded_points) {
        const auto& c = m_contacts[i];
        m_grid_lo = {std::min(m_grid_lo.r, c.p.r - c.reach), std::min(m_grid_lo.z, c.p.z - c.reach)};
        m_grid_hi = {std::max(m_grid_hi.r, c.p.r + c.reach), std::max(m_grid_hi.z, c.p.z + c.reach)};
        smallest_reach = std::min(smallest_reach, c.reach);
    }
    // Cells of the smallest reach keep a corner's candidates to its neighbours; the cap on cells
    // a side bounds the grid of a tall section with a small surface radius.
    constexpr double cells_side_cap = 512.0;
    m_cell = std::max(smallest_reach, std::max(m_grid_hi.r - m_grid_lo.r, m_grid_hi.z - m_grid_lo.z) /
                                          cells_side_cap);
    m_nr = static_cast<long>(std::floor((m_grid_hi.r - m_grid_lo.r) / m_cell)) + 1;
    m_nz = static_cast<long>(std::floor((m_grid_hi.z - m_grid_lo.z) / m_cell)) + 1;
    auto cell_of = [&](double x, double lo, long n) {
        return std::clamp(static_cast<long>(std::floor((x - lo) / m_cell)), 0L, n - 1);
    };
    // Two passes: count, then fill the compressed rows.
    std::vector<std::size_t> count(static_cast<std::size_t>(m_nr * m_nz) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i : graded_points) {
            const auto& c = m_contacts[i];
            const long r0 = cell_of(c.p.r - c.reach, m_grid_lo.r, m_nr),
                       r1 = cell_of(c.p.r + c.reach, m_grid_lo.r, m_nr);
            const long z0 = cell_of(c.p.z - c.reach, m_grid_lo.z, m_nz),
                       z1 = cell_of(c.p.z + c.reach, m_grid_lo.z, m_nz);
            for (long r = r0; r <= r1; ++r)
                for (long z = z0; z <= z1; ++z) {
                    const auto k = static_cast<std::size_t>(r * m_nz + z);
                    if (pass == 0)
                        ++count[k + 1];
                    else
                        m_cell_items[count[k]++] = i;
                }
        }
        if (pass == 0) {
            for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
            m_cell_start = count;
            m_cell_items.resize(count.back());
        }
    }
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

// Each singular point grades the size from the smooth field's value there, within `reach`.
double SizeField::graded(double s, const ContactPoint& c, Point p) const {
    const double rho = distance(p, c.p);
    if (rho >= c.reach) return s;
    return std::min(s, std::max(m_min, c.base * std::pow(rho / c.reach, c.exponent)));
}

double SizeField::graded_radius(const ContactPoint& c, double size) const {
    // graded(): m_scale * max(m_min, base (rho / reach)^exponent) < size inverted (the floor
    // only raises the size); at or beyond the reach the grading gives nothing smaller.
    if (!(c.exponent > no_grading) || !(size < m_scale * c.base))
        return c.reach;
    return c.reach * std::pow(size / (m_scale * c.base), 1.0 / c.exponent);
}

double SizeField::by_scan(Point p) const {
    double s = smooth_size(p);
    for (const auto& c : m_contacts)
        if (c.exponent > no_grading) s = graded(s, c, p);
    return m_scale * s;
}

double SizeField::operator()(Point p) const {
    double s = smooth_size(p);
    // Outside the box of the graded neighbourhoods no singular point reaches; inside, the
    // point's cell lists every one whose neighbourhood could.
    if (m_nr > 0 && p.r >= m_grid_lo.r && p.r <= m_grid_hi.r && p.z >= m_grid_lo.z &&
        p.z <= m_grid_hi.z) {
        const long r = std::min(static_cast<long>(std::floor((p.r - m_grid_lo.r) / m_cell)), m_nr - 1);
        const long z = std::min(static_cast<long>(std::floor((p.z - m_grid_lo.z) / m_cell)), m_nz - 1);
        const auto k = static_cast<std::size_t>(r * m_nz + z);
        for (std::size_t j = m_cell_start[k]; j < m_cell_start[k + 1]; ++j)
            s = graded(s, m_contacts[m_cell_items[j]], p);
    }
    return m_scale * s;
}

} // namespace slosh::mesh
