#include "mesh/quadratic_nodes.hpp"

#include <map>
#include <utility>

namespace slosh::mesh {

QuadraticNodes quadratic_nodes(const TriMesh& mesh) {
    QuadraticNodes q;
    q.nodes = mesh.vertices;
    std::map<std::pair<int, int>, int> edge_node;
    auto key = [](int a, int b) { return a < b ? std::pair{a, b} : std::pair{b, a}; };
    for (const auto& e : mesh.boundary) {
        auto [it, fresh] = edge_node.try_emplace(key(e.v0, e.v1), static_cast<int>(q.nodes.size()));
        if (fresh) q.nodes.push_back(e.mid);
        q.boundary_mid.push_back(it->second);
    }
    for (const auto& t : mesh.triangles) {
        std::array<int, 6> n{t[0], t[1], t[2], 0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            auto [it, fresh] = edge_node.try_emplace(key(a, b), static_cast<int>(q.nodes.size()));
            if (fresh)
                q.nodes.push_back({0.5 * (mesh.vertices[a][0] + mesh.vertices[b][0]),
                                   0.5 * (mesh.vertices[a][1] + mesh.vertices[b][1])});
            n[3 + k] = it->second;
        }
        q.triangles.push_back(n);
    }
    return q;
}

} // namespace slosh::mesh
