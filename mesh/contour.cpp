#include "mesh/text_stream.hpp"
#include "mesh/contour.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slosh::mesh {

namespace {
// Relative to the tank size: two ends closer than this are the same point, a radius below
// -this is negative (roundoff in user data such as 1e-15 is accepted).
constexpr double relative_geometry_tolerance = 1e-9;

// Accepted tank sizes, in metres (max_coordinate: contour.hpp).
constexpr double min_tank_size = 1e-6;

std::string fmt_point(Point p) {
    slosh::mesh::TextStream os;
    os.precision(10);
    os << "(r=" << p.r << " m, z=" << p.z << " m)";
    return os.str();
}

std::string fmt_length(double v) {
    slosh::mesh::TextStream os;
    os.precision(6);
    os << v << " m";
    return os.str();
}

// Pieces of the polyline the checks run on: a straight segment is its own polyline (16 pieces
// each made a 1e5-point contour 1.6e6 edges); a curve gets at least 16.
int check_pieces(const Curve& c) {
    constexpr int min_curve_pieces = 16;
    return c.kind() == "line" ? 1 : std::max(min_curve_pieces, c.sampling_hint());
}

double cross(Point a, Point b) { return a.r * b.z - a.z * b.r; }

// Proper or touching intersection of segments p0p1 and q0q1.
bool segments_intersect(Point p0, Point p1, Point q0, Point q1, double eps) {
    auto orient = [](Point a, Point b, Point c) { return cross(b - a, c - a); };
    const double d1 = orient(q0, q1, p0), d2 = orient(q0, q1, p1);
    const double d3 = orient(p0, p1, q0), d4 = orient(p0, p1, q1);
    const double s = eps * eps;
    if (((d1 > s && d2 < -s) || (d1 < -s && d2 > s)) && ((d3 > s && d4 < -s) || (d3 < -s && d4 > s)))
        return true;
    // Touching or collinear overlap: an end of one segment on the other (a wall lying along the
    // axis, a cusp folding back onto the contour).
    auto on = [eps](Point p, Point a, Point b) {
        const Point d = b - a;
        const double len2 = d.r * d.r + d.z * d.z;
        const double t = len2 > 0 ? std::clamp(((p.r - a.r) * d.r + (p.z - a.z) * d.z) / len2, 0.0, 1.0) : 0.0;
        return distance(p, a + t * d) <= eps;
    };
    return on(p0, q0, q1) || on(p1, q0, q1) || on(q0, p0, p1) || on(q1, p0, p1);
}
} // namespace

std::vector<Point> sample(const Curve& c, int pieces) {
    std::vector<Point> p(static_cast<std::size_t>(pieces) + 1);
    for (int k = 0; k <= pieces; ++k) p[k] = c.point(static_cast<double>(k) / pieces);
    return p;
}

void Contour::add(CurvePtr segment, std::string label) {
    m_segments.push_back(std::move(segment));
    m_labels.push_back(std::move(label));
}

std::string Contour::name(std::size_t i) const {
    std::string s = "segment " + std::to_string(i + 1) + " (" + m_segments[i]->kind();
    if (!m_labels[i].empty()) s += ", " + m_labels[i];
    return s + ")";
}

BoundaryLoop Contour::close() const {
    if (m_segments.empty()) throw ContourError("contour has no segments");

    // Scale and point checks on a fine polyline of every segment.
    std::vector<std::vector<Point>> polylines;
    double extent = 0.0;
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        auto p = sample(*m_segments[i], check_pieces(*m_segments[i]));
        for (const Point& q : p) {
            if (!std::isfinite(q.r) || !std::isfinite(q.z))
                throw ContourError(name(i) + ": non-finite coordinate");
            extent = std::max({extent, std::abs(q.r), std::abs(q.z)});
        }
        polylines.push_back(std::move(p));
    }
    double zmin = 1e300, zmax = -1e300;
    for (const auto& p : polylines)
        for (const Point& q : p) zmin = std::min(zmin, q.z), zmax = std::max(zmax, q.z);
    double rmax = 0.0;
    for (const auto& p : polylines)
        for (const Point& q : p) rmax = std::max(rmax, q.r);
    if (extent > max_coordinate)
        throw ContourError("coordinates up to " + fmt_length(extent) +
                           " are outside the accepted range: every "
                           "coordinate must lie within " +
                           fmt_length(max_coordinate) + " of the origin");
    const double L = std::max({rmax, zmax - zmin, extent * 1e-6});
    if (!(L > 0.0)) throw ContourError("contour has zero extent");
    if (L < min_tank_size)
        throw ContourError("tank size " + fmt_length(L) +
                           " is below the accepted range: the tank must be at least " +
                           fmt_length(min_tank_size) + " across");
    const double tol = relative_geometry_tolerance * L;

    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        for (const Point& q : polylines[i])
            if (q.r < -tol)
                throw ContourError(name(i) + ": negative radius at " + fmt_point(q));
        if (m_segments[i]->length() <= tol) throw ContourError(name(i) + ": zero length");
        if (i + 1 < m_segments.size()) {
            const Point e = m_segments[i]->end(), s = m_segments[i + 1]->start();
            if (distance(e, s) > tol)
                throw ContourError("gap between " + name(i) + " ending at " + fmt_point(e) +
                                   " and " + name(i + 1) + " starting at " + fmt_point(s));
        }
    }

    // Close the chain into a loop.
    BoundaryLoop loop;
    const Point first = m_segments.front()->start(), last = m_segments.back()->end();
    const bool closed = distance(first, last) <= tol;
    std::vector<std::string> loop_names;
    auto push = [&](CurvePtr c, BoundaryTag t, std::string n) {
        loop.curves.push_back({std::move(c), t});
        loop_names.push_back(std::move(n));
    };
    if (closed) {
        if (m_segments.size() < 2 && m_segments.front()->kind() == "line")
            throw ContourError("closed contour needs more than one straight segment");
        for (std::size_t i = 0; i < m_segments.size(); ++i)
            push(m_segments[i], BoundaryTag::wall, name(i));
    } else {
        const Point a0{0.0, first.z}, a1{0.0, last.z};
        if (first.r > tol) push(std::make_shared<LineSegment>(a0, first), BoundaryTag::wall, "bottom lid");
        for (std::size_t i = 0; i < m_segments.size(); ++i)
            push(m_segments[i], BoundaryTag::wall, name(i));
        if (last.r > tol) push(std::make_shared<LineSegment>(last, a1), BoundaryTag::wall, "top lid");
        if (std::abs(last.z - first.z) <= tol)
            throw ContourError("open contour starts and ends at the same height " + fmt_point(first) + " and " +
                               fmt_point(last) + ": it encloses nothing on the axis");
        push(std::make_shared<LineSegment>(a1, a0), BoundaryTag::axis, "axis");
    }

    // Self-crossing: no two non-adjacent polyline edges of the loop may intersect.
    struct Edge {
        Point a, b;
        std::size_t curve;
    };
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < loop.curves.size(); ++i) {
        const auto p = sample(*loop.curves[i].curve, check_pieces(*loop.curves[i].curve));
        for (std::size_t k = 0; k + 1 < p.size(); ++k) edges.push_back({p[k], p[k + 1], i});
    }
    // Sort and prune: edges in order of their lowest z; an edge can only meet those whose lowest
    // z is not above its highest z (plus the touching tolerance). O(n log n) for walls that rise
    // or fall steadily, where the pairwise test took 17 s at 1e4 points.
    const std::size_t ne = edges.size();
    auto zlo = [&](std::size_t k) { return std::min(edges[k].a.z, edges[k].b.z); };
    auto zhi = [&](std::size_t k) { return std::max(edges[k].a.z, edges[k].b.z); };
    std::vector<std::size_t> by_z(ne);
    for (std::size_t k = 0; k < ne; ++k)
        by_z[k] = k;
    std::sort(by_z.begin(), by_z.end(),
              [&](std::size_t p, std::size_t q) { return zlo(p) < zlo(q); });
    auto adjacent = [ne](std::size_t p, std::size_t q) {
        const std::size_t d = p > q ? p - q : q - p;
        return d <= 1 || d == ne - 1;
    };
    for (std::size_t u = 0; u < ne; ++u) {
        const std::size_t i = by_z[u];
        const double top = zhi(i) + tol;
        const double ri0 = std::min(edges[i].a.r, edges[i].b.r) - tol,
                     ri1 = std::max(edges[i].a.r, edges[i].b.r) + tol;
        for (std::size_t v = u + 1; v < ne && zlo(by_z[v]) <= top; ++v) {
            const std::size_t j = by_z[v];
            const auto& e = edges[j];
            if (adjacent(i, j) || std::max(e.a.r, e.b.r) < ri0 || std::min(e.a.r, e.b.r) > ri1)
                continue;
            if (segments_intersect(edges[i].a, edges[i].b, e.a, e.b, tol)) {
                const std::size_t lo = std::min(i, j), hi = std::max(i, j);
                const auto& near = edges[hi];
                throw ContourError("contour crosses or touches itself: " +
                                   loop_names[edges[lo].curve] + " and " + loop_names[near.curve] +
                                   " intersect near " + fmt_point(0.5 * (near.a + near.b)));
            }
        }
    }

    // Orientation: the interior must lie to the left (signed area > 0).
    double area2 = 0.0;
    for (const auto& e : edges) area2 += cross(e.a, e.b);
    if (std::abs(area2) <= tol * L) throw ContourError("contour encloses no area");
    if (area2 < 0.0) {
        std::reverse(loop.curves.begin(), loop.curves.end());
        for (auto& c : loop.curves) c.curve = std::make_shared<ReversedCurve>(c.curve);
    }
    loop.z_min = zmin;
    loop.z_max = zmax;
    loop.r_max = rmax;
    loop.length_scale = L;
    return loop;
}

} // namespace slosh::mesh
