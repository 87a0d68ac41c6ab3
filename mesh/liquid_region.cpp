#include "mesh/liquid_region.hpp"
#include "mesh/text_stream.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace slosh::mesh {

namespace {

// Heights in messages: the geometry is in metres (SI) inside the tool.
std::string num(double v) {
    slosh::mesh::TextStream os;
    os.precision(10);
    os << v << " m";
    return os.str();
}

// Gauss-Legendre 10 points on [-1, 1] (half, symmetric), per sub-interval of each piece.
constexpr std::array<double, 5> gl_x = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                        0.8650633666889845, 0.9739065285171717};
constexpr std::array<double, 5> gl_w = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                        0.1494513491505806, 0.0666713443086881};

// Integrals along the boundary of f_k(r, z) dz, counter-clockwise, for every f_k at once: the
// boundary curves are evaluated once for all of them.
template <std::size_t N, class F>
std::array<double, N> boundary_integrals_dz(const LiquidRegion& g, F f) {
    std::array<double, N> total{};
    for (const auto& loop : g.loops)
        for (const auto& piece : loop) {
            const int parts = std::max(8, piece.curve->sampling_hint());
            for (int k = 0; k < parts; ++k) {
                const double a = static_cast<double>(k) / parts, h = 1.0 / parts;
                for (std::size_t q = 0; q < gl_x.size(); ++q)
                    for (double sgn : {-1.0, 1.0}) {
                        const double t = a + 0.5 * h * (1.0 + sgn * gl_x[q]);
                        const Point p = piece.curve->point(t), d = piece.curve->derivative(t);
                        const std::array<double, N> v = f(p.r, p.z);
                        for (std::size_t i = 0; i < N; ++i)
                            total[i] += 0.5 * h * gl_w[q] * v[i] * d.z;
                    }
            }
        }
    return total;
}

// The first and second moments: int r^2/2 dz and int r^2 z/2 dz.
std::array<double, 2> volume_moments(const LiquidRegion& g) {
    return boundary_integrals_dz<2>(g, [](double r, double z) {
        return std::array<double, 2>{0.5 * r * r, 0.5 * r * r * z};
    });
}

struct Run {
    std::vector<BoundaryPiece> pieces;
    Point entry, exit;
};

} // namespace

double LiquidRegion::surface_radius() const {
    double a = 0.0;
    for (auto [r0, r1] : free_surface)
        a = std::max(a, r1);
    return a;
}

// int_Omega r dA = contour integral of r^2/2 dz (Green, counter-clockwise).
double LiquidRegion::volume() const {
    return two_pi * boundary_integrals_dz<1>(*this, [](double r, double) {
               return std::array<double, 1>{0.5 * r * r};
           })[0];
}

double LiquidRegion::centroid_z() const {
    return integrals().centroid_z;
}

RegionIntegrals LiquidRegion::integrals() const {
    const auto [v, m] = volume_moments(*this);
    return {two_pi * v, m / v};
}

LiquidRegion clip(const BoundaryLoop& loop, double h) {
    if (!std::isfinite(h))
        throw ContourError("fill height is not a finite number");
    const double tol = 1e-9 * loop.length_scale;
    // A height within the tolerance of an end but not on it is refused as that end: its digits
    // in full beside the tolerance, so that "3.9999999999 m" does not read as "4 m" only.
    auto beside = [tol](double given, double end) -> std::string {
        if (given == end || std::abs(given - end) >= tol)
            return "";
        slosh::mesh::TextStream os;
        os.precision(std::numeric_limits<double>::max_digits10);
        os << " (the fill " << given << " m lies within the geometric tolerance " << tol
           << " m of it)";
        return os.str();
    };
    if (h <= loop.z_min + tol)
        throw ContourError("fill height " + num(h) + " is at or below the tank bottom z=" +
                           num(loop.z_min) + beside(h, loop.z_min));
    if (h >= loop.z_max - tol)
        throw ContourError("fill height " + num(h) + " is at or above the tank top z=" +
                           num(loop.z_max) + beside(h, loop.z_max));

    // Split every curve at its level crossings; classify each part by its midpoint.
    struct Part {
        BoundaryPiece piece;
        bool below;
    };
    std::vector<Part> parts;
    for (const auto& lc : loop.curves) {
        std::vector<double> cuts = {0.0};
        // A crossing within the tolerance of an end of the curve is that end: cutting there would
        // leave a part too short to tell from a horizontal wall (a fill 1e-9 m beside the tangent
        // point of a hemispherical bottom and its cylinder).
        const Point start = lc.curve->start(), end = lc.curve->end();
        for (double t : lc.curve->level_crossings(h)) {
            const Point q = lc.curve->point(t);
            if (t > 1e-12 && t < 1.0 - 1e-12 && distance(q, start) > tol && distance(q, end) > tol)
                cuts.push_back(t);
        }
        cuts.push_back(1.0);
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double t0 = cuts[k], t1 = cuts[k + 1];
            const Point mid = lc.curve->point(0.5 * (t0 + t1));
            const Point p0 = lc.curve->point(t0), p1 = lc.curve->point(t1);
            if (std::abs(mid.z - h) <= tol && std::abs(p0.z - h) <= tol &&
                std::abs(p1.z - h) <= tol)
                throw ContourError("fill height " + num(h) +
                                   " lies on a horizontal wall: there is no free surface");
            CurvePtr c =
                (t0 == 0.0 && t1 == 1.0) ? lc.curve : std::make_shared<SubCurve>(lc.curve, t0, t1);
            parts.push_back({{c, lc.tag}, mid.z < h});
        }
    }

    // Rotate so that the sequence starts with an "above" part, then collect below-runs.
    const auto first_above =
        std::find_if(parts.begin(), parts.end(), [](const Part& p) { return !p.below; });
    if (first_above == parts.end())
        throw ContourError("fill height " + num(h) + " is above the tank");
    std::rotate(parts.begin(), first_above, parts.end());
    std::vector<Run> runs;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (!parts[i].below)
            continue;
        if (i == 0 || !parts[i - 1].below)
            runs.push_back({});
        runs.back().pieces.push_back(parts[i].piece);
    }
    if (runs.empty())
        throw ContourError("fill height " + num(h) + " is below the tank");
    for (auto& run : runs) {
        run.entry = run.pieces.front().curve->start();
        run.exit = run.pieces.back().curve->end();
        run.entry.z = run.exit.z = h; // they are on the level line up to roundoff
    }

    // Along z = h the liquid intervals are between consecutive crossings sorted by r; with the
    // interior on the left, the free surface runs from an exit (right end) to an entry (left).
    struct Crossing {
        double r;
        std::size_t run;
        bool entry;
    };
    std::vector<Crossing> xs;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        xs.push_back({runs[i].entry.r, i, true});
        xs.push_back({runs[i].exit.r, i, false});
    }
    std::sort(xs.begin(), xs.end(), [](const Crossing& a, const Crossing& b) { return a.r < b.r; });
    LiquidRegion g;
    g.fill_height = h;
    g.length_scale = loop.length_scale;
    std::map<std::size_t, std::size_t> next_run; // run whose exit leads to run (via free surface)
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        if (!xs[k].entry || xs[k + 1].entry)
            throw ContourError("fill height " + num(h) +
                               ": free surface topology not understood "
                               "(wall tangent to the surface?)");
        if (xs[k + 1].r - xs[k].r <= tol)
            throw ContourError("fill height " + num(h) + ": free surface of zero width");
        next_run[xs[k + 1].run] = xs[k].run;
        g.free_surface.emplace_back(xs[k].r, xs[k + 1].r);
    }
    std::vector<bool> used(runs.size(), false);
    for (std::size_t start = 0; start < runs.size(); ++start) {
        if (used[start])
            continue;
        std::vector<BoundaryPiece> out;
        std::size_t cur = start;
        while (!used[cur]) {
            used[cur] = true;
            for (auto& p : runs[cur].pieces)
                out.push_back(p);
            const std::size_t nxt = next_run.at(cur);
            out.push_back({std::make_shared<LineSegment>(runs[cur].exit, runs[nxt].entry),
                           BoundaryTag::free_surface});
            cur = nxt;
        }
        g.loops.push_back(std::move(out));
    }
    return g;
}

} // namespace slosh::mesh
