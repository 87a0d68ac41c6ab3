#include "mesh/mesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "mesh/seed_rows.hpp"
#include "mesh/segment_grid.hpp"

namespace slosh::mesh {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Each vertex carries its index in the TriMesh: a std::map from handles took a fifth of the
// meshing time at 1e6 triangles (a cache miss a level of the tree).
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using CPoint = CDT::Point;

// CGAL's size criteria with the uniform bound replaced by the local size field: a triangle is
// imperatively bad when its longest edge exceeds the size at its centroid.
class LocalSizeCriteria : public virtual CGAL::Delaunay_mesh_criteria_2<CDT>,
                          public CGAL::Delaunay_mesh_size_criteria_2<CDT> {
    using Shape = CGAL::Delaunay_mesh_criteria_2<CDT>;
    using Sized = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

public:
    using Quality = Sized::Quality;

    LocalSizeCriteria(double shape_bound, const SizeField& size)
        : Shape(shape_bound), Sized(shape_bound, 0.0), m_size(&size) {}

    class Is_bad : public Sized::Is_bad {
    public:
        Is_bad(double shape_bound, const SizeField* size, const Kernel& kernel)
            : Sized::Is_bad(shape_bound, 0.0, kernel), m_size(size) {}

        CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
            return Sized::Is_bad::operator()(q);
        }

        CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& fh, Quality& q) const {
            const CPoint& pa = fh->vertex(0)->point();
            const CPoint& pb = fh->vertex(1)->point();
            const CPoint& pc = fh->vertex(2)->point();
            const double a = CGAL::squared_distance(pb, pc), b = CGAL::squared_distance(pc, pa),
                         c = CGAL::squared_distance(pa, pb);
            const double longest = std::max({a, b, c});
            const double second = a + b + c - longest - std::min({a, b, c});
            const Point centroid{(pa.x() + pb.x() + pc.x()) / 3.0, (pa.y() + pb.y() + pc.y()) / 3.0};
            const double h = (*m_size)(centroid);
            q.second = longest / (h * h);
            if (q.size() > 1.0) {
                q.first = 1.0;
                return CGAL::Mesh_2::IMPERATIVELY_BAD;
            }
            const double area2 = 2.0 * CGAL::area(pa, pb, pc);
            q.first = area2 * area2 / (longest * second);
            return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
        }

    private:
        const SizeField* m_size;
    };

    Is_bad is_bad_object() const { return Is_bad(this->bound(), m_size, this->traits); }

private:
    const SizeField* m_size;
};

// Sizes and counts in messages span many decades: %g, never %f ("0.000000 m") or an integer
// cast (which overflows for an infinite estimate).
std::string short_g(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

// Parameters in [lo, hi] along a piece at which to place boundary vertices, spaced by the size
// field and at most max_step apart in parameter; lo and hi are stations.
std::vector<double> boundary_stations(const Curve& c, const SizeField& size, double lo, double hi,
                                      double max_step) {
    std::vector<double> t = {lo};
    double s = lo;
    constexpr int max_stations = 1000000;
    // The size at a parameter below hi: at hi itself (a row, a contact line) a graded field is
    // at its smallest, and asking there walked the last stretch in steps of the minimum size.
    auto step = [&](double at) {
        return std::min(max_step, size(c.point(at)) / std::max(norm(c.derivative(at)), 1e-300));
    };
    // A chord must follow its curve: the sagitta stays below this fraction of the chord, so that
    // the curved (isoparametric) elements along the wall cannot fold over.
    constexpr double max_sagitta = 0.05;
    auto sagitta_ok = [&](double a, double b) {
        const Point p = c.point(a), q = c.point(b), m = c.point(0.5 * (a + b));
        return distance(m, 0.5 * (p + q)) <= max_sagitta * distance(p, q);
    };
    while (static_cast<int>(t.size()) < max_stations) {
        // Midpoint rule for the size integral, asked inside the interval. Near a graded end the
        // rest of the piece is soon within one size: it ends at hi, and CGAL grades the elements
        // there from the field at their centroids.
        double dt = step(std::min(s + 0.5 * step(s), 0.5 * (s + hi)));
        while (dt > 1e-9 && !sagitta_ok(s, std::min(hi, s + dt)))
            dt *= 0.5;
        if (s + dt >= hi)
            break;
        s += dt;
        t.push_back(s);
    }
    // Merge a short last gap into its neighbour, then end at hi.
    if (t.size() > 1 && hi - t.back() < 0.5 * (t.back() - t[t.size() - 2]))
        t.pop_back();
    t.push_back(hi);
    return t;
}

// Stations along a whole piece: a vertex on every breakpoint (a tabulated wall's rows, where the
// wall is only C1: an element across a row would lose the order its polynomial map gives).
// Between two rows closer than the size field asks for, the wall's edge is the row interval
// itself at scale 1, and the scale divides it: refined meshes (the error estimate's, --tol, a
// convergence study) refine there too. Without this the elements at closely spaced rows (the
// LWT LO2 table's 1 in rows at 204 and 205 in, whose 0.01 in rounding makes the wall wiggle)
// kept their size while the rest of the mesh was refined, and the error stalled.
std::vector<double> boundary_stations(const Curve& c, const SizeField& size, double scale) {
    // A row within this parameter distance of a piece end (a fill at a row) is that end.
    constexpr double same_station = 1e-6;
    std::vector<double> at = {0.0};
    for (double b : c.breakpoints())
        if (b - at.back() > same_station && 1.0 - b > same_station)
            at.push_back(b);
    at.push_back(1.0);
    std::vector<double> t = {0.0};
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
        const double row_step = at.size() > 2 ? scale * (at[k + 1] - at[k]) : 1.0;
        const auto part = boundary_stations(c, size, at[k], at[k + 1], row_step);
        t.insert(t.end(), part.begin() + 1, part.end());
    }
    return t;
}

struct Chord {
    Point a, b;
    CurvePtr curve;
    double ta, tb;
    BoundaryTag tag;
};

double projection(Point p, const Chord& c) {
    const Point d = c.b - c.a;
    return ((p.r - c.a.r) * d.r + (p.z - c.a.z) * d.z) / (d.r * d.r + d.z * d.z);
}

// The chords bucketed on a uniform grid (cells of the mean chord length, each chord in every
// cell its padded box touches): a boundary edge's owner is sought among the chords near its
// mid-point, not among all of them (quadratic: minutes for a thin layer's 4e4 chords).
class ChordGrid {
  public:
    ChordGrid(const std::vector<Chord>& chords, double pad) : m_pad(pad) {
        double total = 0;
        for (const auto& c : chords)
            total += distance(c.a, c.b);
        m_cell = std::max(total / static_cast<double>(std::max<std::size_t>(1, chords.size())),
                          4.0 * pad);
        for (std::size_t i = 0; i < chords.size(); ++i) {
            const auto& c = chords[i];
            const long r0 = cell(std::min(c.a.r, c.b.r) - pad),
                       r1 = cell(std::max(c.a.r, c.b.r) + pad);
            const long z0 = cell(std::min(c.a.z, c.b.z) - pad),
                       z1 = cell(std::max(c.a.z, c.b.z) + pad);
            for (long r = r0; r <= r1; ++r)
                for (long z = z0; z <= z1; ++z)
                    m_cells[{r, z}].push_back(i);
        }
    }
    const std::vector<std::size_t>& near(Point p) const {
        static const std::vector<std::size_t> none;
        const auto it = m_cells.find({cell(p.r), cell(p.z)});
        return it == m_cells.end() ? none : it->second;
    }

  private:
    long cell(double x) const { return static_cast<long>(std::floor(x / m_cell)); }
    double m_pad, m_cell = 1;
    std::map<std::pair<long, long>, std::vector<std::size_t>> m_cells;
};

// The boundary chords bucketed (mesh/segment_grid.hpp), for the question "is any chord within d
// of p": the interior seeds keep clear of the boundary.
class ClearanceGrid {
  public:
    explicit ClearanceGrid(const std::vector<Chord>& chords)
        : m_chords(&chords), m_grid(segments_of(chords), max_cells_a_side) {}
    bool any_within(Point p, double d) const {
        return m_grid.any_in_box({p.r - d, p.z - d}, {p.r + d, p.z + d}, [&](std::size_t i) {
            const Chord& c = (*m_chords)[i];
            const double s = std::clamp(projection(p, c), 0.0, 1.0);
            return distance(p, c.a + s * (c.b - c.a)) < d;
        });
    }

    /// The corners of the chords' bounding box.
    Point lo() const { return m_grid.lo(); }
    Point hi() const { return m_grid.hi(); }

  private:
    static constexpr double max_cells_a_side = 1024;
    static std::vector<Segment> segments_of(const std::vector<Chord>& chords) {
        std::vector<Segment> s;
        s.reserve(chords.size());
        for (const auto& c : chords)
            s.push_back({c.a, c.b});
        return s;
    }
    const std::vector<Chord>* m_chords;
    SegmentGrid m_grid;
};

// Interior points laid in rows before the refinement, for large meshes. Refining from the
// boundary alone, CGAL keeps every bad face in an ordered queue: at 1e6 triangles most of the
// time went into that queue's comparisons and cache misses, and the cost per triangle grew four
// times from 1e4 (docs/verification.md, section 3.2). Seeded, the refinement queue holds only the
// faces of the band along the boundary and of the graded neighbourhoods.
//
// The rows run from the free surface down, a row (sqrt 3)/2 of its spacing below the previous,
// alternate rows shifted half a spacing: near-equilateral triangles whose edges are
// `seed_spacing` times the local size, which gives about the density CGAL's own refinement
// reaches (6 triangles per size^2, as the element estimate above counts). A row takes its spacing
// from the size on the vertical through the free surface's middle (the depth-graded field); a
// point where the local size is smaller (a contact line's grading) is left to the refinement, and
// so is the band within `seed_clearance` sizes of the boundary, which keeps every seed outside
// the diametral circle of the boundary chords (CGAL would split them).
constexpr double seed_spacing = 0.68, seed_clearance = 0.6, seed_min_size_ratio = 0.8;

// Around a graded singular point the size falls below the row's, and the rows leave those points
// to the refinement: on a sphere graded into its contact line, a third of the vertices. Finer
// levels of rows fill them: level k has rows `seed_level_ratio`^k times the row's size, only
// inside the discs where a contact's grading reaches its band, and takes the points whose size
// is in its band [q^k, q^(k-1)) times seed_min_size_ratio times the row's size, so that no point is
// a candidate on two levels. The refinement joins the levels and fills the innermost disc.
constexpr double seed_level_ratio = 0.75;
constexpr int seed_levels = 5;

std::vector<CPoint> interior_seeds(const std::vector<Chord>& chords, const SizeField& size,
                                   double r_mid) {
    const ClearanceGrid grid(chords);
    const double zlo = grid.lo().z, zhi = grid.hi().z;
    std::vector<ContactPoint> graded;
    for (const auto& c : size.contacts())
        if (c.exponent > 0 && c.reach > 0)
            graded.push_back(c);
    // Rows ask these instead of scanning every chord and every graded point (seed_rows.hpp).
    std::vector<Segment> segments;
    segments.reserve(chords.size());
    for (const auto& c : chords)
        segments.push_back({c.a, c.b});
    const RowCrossings crossings(segments);
    const GradedDiscs discs(graded, size);
    std::vector<CPoint> seeds;
    const double row_factor = 0.5 * std::sqrt(3.0);
    for (int level = 0; level <= (graded.empty() ? 0 : seed_levels); ++level) {
        const double fine = std::pow(seed_level_ratio, level);
        const double coarse = level == 0 ? HUGE_VAL : fine / seed_level_ratio;
        bool shifted = false;
        for (double z = zhi - seed_spacing * row_factor * fine * size(Point{r_mid, zhi}); z > zlo;
             shifted = !shifted) {
            const double row_size = fine * size(Point{r_mid, z});
            const double step = seed_spacing * row_size;
            const double band_lo = seed_min_size_ratio * row_size,
                         band_hi = seed_min_size_ratio * (coarse / fine) * row_size;
            std::vector<Span> spans = crossings.spans(z);
            if (level > 0)
                spans = discs.parts(spans, z, band_hi);
            for (const auto& [r0, r1] : spans)
                for (double r = r0 + (shifted ? 0.5 : 1.0) * step; r < r1;) {
                    const Point p{r, z};
                    const double h = size(p);
                    if (h >= band_lo && h < band_hi && !grid.any_within(p, seed_clearance * h))
                        seeds.emplace_back(r, z);
                    r += seed_spacing * std::max(h, band_lo);
                }
            z -= row_factor * step;
        }
    }
    return seeds;
}

} // namespace

TriMesh triangulate(const LiquidRegion& region, const MeshOptions& options) {
    const SizeField size(region, options);
    // Refuse meshes no run could finish (a fill a hair above the bottom makes a liquid layer far
    // thinner than its free surface is wide): estimate the element count as the integral of
    // 1/size^2 over the section, with the size taken at each depth on the vertical through the
    // middle of a free-surface interval (away from the graded contact lines). By Green's theorem
    // the integral of f(z) over the section is the contour integral of r f(z) dz.
    const auto& fs = region.free_surface.front();
    const double r_mid = 0.5 * (fs.first + fs.second);
    double triangles = 0;
    {
        double area = 0, cells = 0;
        for (const auto& loop : region.loops)
            for (const auto& piece : loop) {
                constexpr int samples = 64;
                for (int k = 0; k < samples; ++k) {
                    const Point a = piece.curve->point(double(k) / samples), b = piece.curve->point(double(k + 1) / samples);
                    const double s = size(Point{r_mid, 0.5 * (a.z + b.z)});
                    area += 0.5 * (a.r + b.r) * (b.z - a.z);
                    cells += 0.5 * (a.r + b.r) * (b.z - a.z) / (s * s);
                }
            }
        const double h = size(Point{r_mid, region.fill_height});
        // CGAL's triangles per size^2 under this field (its longest edges stay below the size):
        // 23,595 triangles for the 1e-3 m layer of the flat-bottom cylinder (area / h^2 = 4000).
        constexpr double triangles_per_size_squared = 6.0;
        triangles = triangles_per_size_squared * std::abs(cells);
        area = std::abs(area);
        // Degree-p Lagrange triangles carry about p^2/2 unknowns each (2.3 measured at p = 2). The
        // 1e-4 m layer at P3 (1.1e6 unknowns by this estimate) took more than 450 MB and a minute
        // and did not converge; no sensible discretisation of a tank needs a million unknowns.
        constexpr double max_unknowns = 1e6;
        const int p = std::max(1, options.element_order);
        const double unknowns = triangles * p * p / 2.0;
        if (!(unknowns < max_unknowns))
            throw MeshError("the liquid section would need about " + short_g(triangles) +
                            " triangles and " + short_g(unknowns) + " unknowns (element size " +
                            short_g(h) + " m over " + short_g(area) + " m^2, limit " +
                            short_g(max_unknowns) +
                            " unknowns): the fill is too close to the bottom or the top of the "
                            "tank for its free surface");
    }
    CDT cdt;
    std::vector<Chord> chords;
    for (const auto& loop : region.loops) {
        std::vector<std::pair<Point, std::pair<std::size_t, double>>> pts; // point, (piece, t)
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const auto t = boundary_stations(*loop[i].curve, size, options.scale);
            for (std::size_t k = 0; k + 1 < t.size(); ++k)
                pts.push_back({loop[i].curve->point(t[k]), {i, t[k]}});
        }
        std::vector<CDT::Vertex_handle> vh;
        // Each station is located from the previous one: without the hint CGAL walks from an
        // arbitrary face, quadratic in the stations (minutes for a thin layer's 4e4 stations).
        for (const auto& p : pts)
            vh.push_back(vh.empty() ? cdt.insert(CPoint(p.first.r, p.first.z))
                                    : cdt.insert(CPoint(p.first.r, p.first.z), vh.back()->face()));
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const std::size_t kn = (k + 1) % pts.size();
            const std::size_t piece = pts[k].second.first;
            // The chord ends at the next station, which is t = 1 of this piece when the next
            // station starts the following piece.
            const double tb = pts[kn].second.first == piece ? pts[kn].second.second : 1.0;
            cdt.insert_constraint(vh[k], vh[kn]);
            chords.push_back({pts[k].first, pts[kn].first, loop[piece].curve, pts[k].second.second,
                              tb, loop[piece].tag});
        }
    }

    // Below this many triangles (by the estimate above) the meshes are CGAL's own refinement from
    // the boundary: those of the report and of the coarse and medium sweeps of the LWT LO2 table
    // (every row and its estimates' meshes stay below it), which the verification results were
    // made with. Above it, seeded: 1.4 us a triangle at 8e3 where CGAL's refinement took 2.2 (its
    // queue of bad faces holds the whole section), within 1.3 times of the 1e6-triangle cost.
    constexpr double seeded_from_triangles = 8000;
    using Seeding = MeshOptions::Seeding;
    if (options.seeding == Seeding::always ||
        (options.seeding == Seeding::automatic && triangles >= seeded_from_triangles)) {
        const std::vector<CPoint> seeds = interior_seeds(chords, size, r_mid);
        // Spatially sorted by CGAL, each located from the last.
        cdt.insert(seeds.begin(), seeds.end());
    }
    CGAL::refine_Delaunay_mesh_2(cdt, LocalSizeCriteria(options.shape_bound, size));

    TriMesh mesh;
    mesh.fill_height = region.fill_height;
    mesh.surface_radius = region.surface_radius();
    // Vertices are numbered in the order the faces first reach them.
    constexpr int unnumbered = -1;
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
        v->info() = unnumbered;
    mesh.vertices.reserve(cdt.number_of_vertices());
    mesh.triangles.reserve(cdt.number_of_faces());
    auto id = [&](CDT::Vertex_handle v) {
        if (v->info() == unnumbered) {
            v->info() = static_cast<int>(mesh.vertices.size());
            mesh.vertices.push_back({v->point().x(), v->point().y()});
        }
        return v->info();
    };
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->is_in_domain()) continue;
        mesh.triangles.push_back({id(f->vertex(0)), id(f->vertex(1)), id(f->vertex(2))});
    }
    if (mesh.triangles.empty()) throw MeshError("meshing produced no triangles");

    // Boundary edges: find the original chord each constrained edge lies on; its parameters give
    // the true-curve positions of the edge's ends and of its mid-point.
    const double L = region.length_scale;
    const ChordGrid grid(chords, 1e-8 * L);
    std::vector<std::pair<bool, Point>> snapped(mesh.vertices.size(), {false, {}});
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->is_in_domain()) continue;
        for (int i = 0; i < 3; ++i) {
            if (!cdt.is_constrained(CDT::Edge(f, i))) continue;
            const int v0 = f->vertex(CDT::ccw(i))->info(), v1 = f->vertex(CDT::cw(i))->info();
            const Point p0{mesh.vertices[v0][0], mesh.vertices[v0][1]};
            const Point p1{mesh.vertices[v1][0], mesh.vertices[v1][1]};
            const Point m = 0.5 * (p0 + p1);
            const Chord* owner = nullptr;
            double best = 1e300;
            for (const std::size_t ci : grid.near(m)) {
                const Chord& c = chords[ci];
                const double s = projection(m, c);
                if (s < -1e-9 || s > 1.0 + 1e-9) continue;
                const double d = distance(m, c.a + s * (c.b - c.a));
                if (d < best) best = d, owner = &c;
            }
            if (owner == nullptr || best > 1e-8 * L)
                throw MeshError("boundary edge not on any input segment (internal meshing error)");
            const double s0 = projection(p0, *owner), s1 = projection(p1, *owner);
            const double t0 = owner->ta + s0 * (owner->tb - owner->ta);
            const double t1 = owner->ta + s1 * (owner->tb - owner->ta);
            const Point mid = owner->curve->point(0.5 * (t0 + t1));
            mesh.boundary.push_back({v0, v1, owner->tag, {mid.r, mid.z}, owner->curve, t0, t1});
            for (auto [v, t] : {std::pair{v0, t0}, std::pair{v1, t1}})
                if (!snapped[v].first) snapped[v] = {true, owner->curve->point(t)};
        }
    }
    for (std::size_t v = 0; v < snapped.size(); ++v)
        if (snapped[v].first) {
            // The axis is exactly r = 0 and the free surface exactly z = h.
            mesh.vertices[v] = {snapped[v].second.r, snapped[v].second.z};
        }
    // A flat surface is exactly z = h; a meniscus is its curve, where the vertices are already.
    const bool flat = region.meniscus == nullptr;
    for (const auto& e : mesh.boundary) {
        if (e.tag == BoundaryTag::axis) mesh.vertices[e.v0][0] = mesh.vertices[e.v1][0] = 0.0;
        if (e.tag == BoundaryTag::free_surface && flat)
            mesh.vertices[e.v0][1] = mesh.vertices[e.v1][1] = region.fill_height;
    }
    for (auto& e : mesh.boundary) {
        if (e.tag == BoundaryTag::axis) e.mid[0] = 0.0;
        if (e.tag == BoundaryTag::free_surface && flat)
            e.mid[1] = region.fill_height;
    }
    // Bad elements: inverted after snapping, or with an angle below what any input corner
    // explains (CGAL keeps angles near 20.7 degrees away from small input angles).
    constexpr double min_angle_degrees = 0.5;
    const double min_sine = std::sin(min_angle_degrees * pi / 180.0);
    for (const auto& t : mesh.triangles) {
        const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const double area2 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        // Built only for a message: formatting it for every triangle cost 2 % of the meshing.
        auto where = [&] { return "near (r=" + short_g(a[0]) + " m, z=" + short_g(a[1]) + " m)"; };
        if (!std::isfinite(area2)) throw MeshError("non-finite vertex " + where());
        if (!(area2 > 0.0))
            throw MeshError("inverted element " + where() + " after placing vertices on the wall; use a smaller mesh size");
        const double la = std::hypot(b[0] - c[0], b[1] - c[1]), lb = std::hypot(c[0] - a[0], c[1] - a[1]),
                     lc = std::hypot(a[0] - b[0], a[1] - b[1]);
        const double longest = std::max({la, lb, lc}), second = la + lb + lc - longest - std::min({la, lb, lc});
        if (area2 / (longest * second) < min_sine)
            throw MeshError("degenerate element (angle below 0.5 degrees) " + where() +
                            ": a cusp of the contour, or a wall meeting the free surface at a very small angle (nearly empty or nearly full)");
    }
    return mesh;
}

} // namespace slosh::mesh
