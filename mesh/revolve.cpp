#include "mesh/revolve.hpp"

#include <cmath>
#include <stdexcept>

#include "mesh/curve.hpp"

namespace slosh::mesh {

VtuGrid revolved_grid(const TriMesh& mesh, int segments, const std::vector<RevolvedField>& fields,
                      double length_unit) {
    if (segments < 3) throw std::invalid_argument("revolved mesh: at least 3 segments");
    const std::size_t nv = mesh.vertices.size();
    for (const auto& f : fields)
        if (f.values.size() != nv) throw std::invalid_argument("revolved mesh: field '" + f.name + "' has the wrong length");
    VtuGrid g;
    // Point (vertex v, segment k) has index k * nv + v.
    for (int k = 0; k < segments; ++k) {
        const double th = two_pi * k / segments;
        for (const auto& v : mesh.vertices)
            g.points.push_back({v[0] * std::cos(th) / length_unit,
                                v[0] * std::sin(th) / length_unit, v[1] / length_unit});
    }
    for (int k = 0; k < segments; ++k) {
        const auto a = static_cast<std::int64_t>(k) * static_cast<std::int64_t>(nv);
        const auto b =
            static_cast<std::int64_t>((k + 1) % segments) * static_cast<std::int64_t>(nv);
        for (const auto& t : mesh.triangles) {
            for (int i : t)
                g.connectivity.push_back(a + i);
            for (int i : t)
                g.connectivity.push_back(b + i);
            g.offsets.push_back(static_cast<std::int64_t>(g.connectivity.size()));
            g.types.push_back(vtk_wedge);
        }
    }
    for (const auto& f : fields) {
        std::vector<double> v;
        v.reserve(nv * static_cast<std::size_t>(segments));
        for (int k = 0; k < segments; ++k) {
            const double c = std::cos(f.m * two_pi * k / segments);
            for (double x : f.values)
                v.push_back(x * c);
        }
        g.point_data.emplace_back(f.name, std::move(v));
    }
    return g;
}

} // namespace slosh::mesh
