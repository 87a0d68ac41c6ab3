// Random contours, degenerate ones included (zero-length segments, near-tangent walls, cusps,
// nearly empty and nearly full fills, tiny free surfaces), through clipping, meshing and a small
// eigen-solve. Bytes drive the construction; coordinates are quantised so that coincidences
// (repeated points, collinear segments, exact tangencies) are frequent.
#include <cmath>
#include <vector>

#include "fuzz_support.hpp"
#include "mesh/contour.hpp"

namespace {
// An input ending in 0xff scales every coordinate by a power of ten from 1e-160 to 1e155 chosen
// by the byte before it (tank sizes that overflowed CGAL or never finished refining, issue 12);
// every other input, the seeds included, keeps scale 1.
constexpr uint8_t scaled_marker = 0xff;
double scale_of(const uint8_t* d, size_t n) {
    if (n < 2 || d[n - 1] != scaled_marker)
        return 1.0;
    constexpr int decades = 64, decade_step = 5, lowest = -160;
    return std::pow(10.0, (d[n - 2] % decades) * decade_step + lowest);
}

struct Bytes {
    const uint8_t* d;
    size_t n, i = 0;
    double scale = 1.0;
    uint8_t next() { return i < n ? d[i++] : 0; }
    double unit() { return next() / 255.0; }
    double coord() { return scale * 2.0 * unit(); } // [0, 2] in steps of 2/255, times the scale
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace slosh;
    Bytes b{data, size, 0, scale_of(data, size)};
    slosh::fuzz::expected_errors_only([&] {
        mesh::Contour c;
        mesh::Point p{b.next() % 3 == 0 ? 0.0 : b.coord(), b.coord() - b.scale};
        const int segments = 1 + b.next() % 6;
        for (int k = 0; k < segments; ++k) {
            const int type = b.next() % 4;
            if (type == 0 || type == 3) {
                const mesh::Point q{b.next() % 5 == 0 ? 0.0 : b.coord(), b.coord() - b.scale};
                c.add(std::make_shared<mesh::LineSegment>(p, q));
                p = q;
            } else if (type == 1) {
                // Circle or ellipse about a centre, to a point on it at a byte-chosen angle.
                const mesh::Point centre{b.coord(), b.coord() - b.scale};
                const double ar =
                    std::max(1e-3 * b.scale, std::hypot(p.r - centre.r, p.z - centre.z));
                const double az = b.next() % 2 ? ar : ar * (0.2 + b.unit());
                const double th0 = std::atan2((p.z - centre.z) / az, (p.r - centre.r) / ar);
                const double th1 = th0 + (b.unit() - 0.5) * 2 * mesh::two_pi;
                if (th1 == th0) continue;
                auto arc = std::make_shared<mesh::EllipticalArc>(centre, ar, az, th0, th1);
                c.add(arc);
                p = arc->end();
            } else {
                std::vector<double> z = {p.z}, r = {p.r};
                const int rows = 2 + b.next() % 5;
                for (int j = 0; j < rows; ++j) {
                    z.push_back(z.back() + b.scale * (0.01 + b.unit()));
                    r.push_back(b.next() % 7 == 0 ? 0.0 : b.coord());
                }
                auto t = std::make_shared<mesh::TabulatedCurve>(z, r);
                c.add(t);
                p = t->end();
            }
        }
        const auto loop = c.close();
        const double s = b.unit();
        const double h = loop.z_min + (loop.z_max - loop.z_min) * (s == 0 ? 1e-9 : s == 1 ? 1 - 1e-9 : s);
        fem::ProblemSettings ps;
        ps.element_order = 1 + b.next() % 2;
        ps.mesh.surface_size = 0.15;
        ps.mesh.global_size = 0.3;
        ps.mesh.min_size = 1e-2;
        ps.orders = {b.next() % 2};
        ps.modes = 2;
        fem::SloshProblem problem(loop, h, ps);
        problem.setup();
        if (problem.triangulation().triangles.size() > 20000) return; // keep each run short
        problem.solve();
        for (const auto& m : problem.modes())
            if (!std::isfinite(m.kappa) || !(m.kappa > 0)) __builtin_trap(); // must have been reported
    });
    return 0;
}
