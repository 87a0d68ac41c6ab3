#include "fem/function_space.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

namespace slosh::fem {

namespace {
using Key = std::pair<int, int>;
Key key(int a, int b) {
    return a < b ? Key{a, b} : Key{b, a};
}
// The point of a boundary edge's curve whose projection on the chord v0 -> v1 lies at fraction
// s. Edge nodes placed this way are evenly spread even where the curve's own parameter is not
// (a tabulated wall parametrised by z that runs nearly horizontal), which keeps curved elements
// from folding over. The curve is a graph over its chord (sagitta < 5 % of the chord, see the
// mesher), so the projection is monotone in t and bisection converges.
mesh::Point curve_at_chord_fraction(const mesh::BoundaryEdge& e, double s) {
    const mesh::Point a = e.curve->point(e.t0), b = e.curve->point(e.t1);
    const mesh::Point d = b - a;
    const double dd = d.r * d.r + d.z * d.z;
    auto fraction = [&](double t) {
        const mesh::Point p = e.curve->point(t) - a;
        return (p.r * d.r + p.z * d.z) / dd;
    };
    double lo = e.t0, hi = e.t1;
    constexpr int bisections = 60;
    for (int k = 0; k < bisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (fraction(mid) < s)
            lo = mid;
        else
            hi = mid;
    }
    return e.curve->point(0.5 * (lo + hi));
}

// Column j couples to every node of every element that contains j. Most columns belong to one
// element (its interior nodes) or two (the nodes inside an edge): their rows are the element's
// sorted nodes, or the union of two such lists, with no sort of their own (the coupling was
// 0.44 of a small P5 problem's set-up); the vertices' columns gather and sort.
DofCoupling element_coupling(const std::vector<int>& elements, int nloc, int n) {
    const std::size_t count = elements.size() / static_cast<std::size_t>(nloc);
    const auto stride = static_cast<std::ptrdiff_t>(nloc);
    std::vector<int> first(static_cast<std::size_t>(n) + 1, 0), of; // dof -> elements (CSR)
    for (int g : elements)
        ++first[g + 1];
    for (int i = 0; i < n; ++i)
        first[i + 1] += first[i];
    of.resize(elements.size());
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (std::size_t e = 0; e < count; ++e)
        for (int a = 0; a < nloc; ++a)
            of[fill[elements[e * nloc + a]]++] = static_cast<int>(e);
    std::vector<int> sorted(elements);
    for (std::size_t e = 0; e < count; ++e) {
        const auto begin = sorted.begin() + static_cast<std::ptrdiff_t>(e) * stride,
                   end = begin + stride;
        std::sort(begin, end);
        // A repeated node would be a repeated row (a degenerate triangle the mesher never makes).
        if (const auto twice = std::adjacent_find(begin, end); twice != end)
            throw std::invalid_argument("element " + std::to_string(e) + " has node " +
                                        std::to_string(*twice) + " twice");
    }
    auto nodes_of = [&](int e) { return sorted.begin() + static_cast<std::ptrdiff_t>(e) * stride; };
    DofCoupling c;
    c.start.assign(static_cast<std::size_t>(n) + 1, 0);
    c.rows.reserve(elements.size() * static_cast<std::size_t>(nloc) / 2);
    std::vector<int> seen(n, -1);
    for (int j = 0; j < n; ++j) {
        const int k0 = first[j], k1 = first[j + 1];
        if (k1 - k0 == 1) {
            c.rows.insert(c.rows.end(), nodes_of(of[k0]), nodes_of(of[k0]) + stride);
        } else if (k1 - k0 == 2) {
            std::set_union(nodes_of(of[k0]), nodes_of(of[k0]) + stride, nodes_of(of[k0 + 1]),
                           nodes_of(of[k0 + 1]) + stride, std::back_inserter(c.rows));
        } else {
            const std::size_t begin = c.rows.size();
            for (int k = k0; k < k1; ++k)
                for (int a = 0; a < nloc; ++a) {
                    const int i = elements[static_cast<std::size_t>(of[k]) * nloc + a];
                    if (seen[i] != j)
                        seen[i] = j, c.rows.push_back(i);
                }
            std::sort(c.rows.begin() + static_cast<std::ptrdiff_t>(begin), c.rows.end());
        }
        c.start[j + 1] = static_cast<int>(c.rows.size());
    }
    return c;
}

} // namespace

FunctionSpace::FunctionSpace(const mesh::TriMesh& mesh, int order)
    : m_order(order), m_nloc(node_count(order)),
      m_vertices(static_cast<int>(mesh.vertices.size())) {
    const LagrangeTriangle& fe = lagrange(order);
    const int p = order;
    double rmax = 0, zmin = 1e300, zmax = -1e300;
    for (const auto& v : mesh.vertices)
        rmax = std::max(rmax, v[0]), zmin = std::min(zmin, v[1]), zmax = std::max(zmax, v[1]);
    m_length = std::max(rmax, zmax - zmin);
    const double straight = 1e-13 * m_length;

    m_nodes = mesh.vertices;
    // Edge interior nodes, numbered from the lower vertex index to the higher.
    std::map<Key, int> edge_start;
    auto edge_nodes = [&](int a, int b) {
        auto [it, fresh] = edge_start.try_emplace(key(a, b), static_cast<int>(m_nodes.size()));
        if (fresh)
            m_nodes.resize(m_nodes.size() + (p - 1));
        return it->second;
    };
    std::map<Key, std::size_t> boundary_of;
    for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
        boundary_of[key(mesh.boundary[i].v0, mesh.boundary[i].v1)] = i;
    auto is_curved = [&](const mesh::BoundaryEdge& b) {
        const auto& a = mesh.vertices[b.v0];
        const auto& c = mesh.vertices[b.v1];
        return std::hypot(b.mid[0] - 0.5 * (a[0] + c[0]), b.mid[1] - 0.5 * (a[1] + c[1])) >
               straight;
    };

    const auto& lat = fe.lattice();
    m_elements.resize(mesh.triangles.size() * m_nloc);
    m_curved.assign(mesh.triangles.size(), false);
    for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
        const auto& t = mesh.triangles[e];
        std::array<std::array<double, 2>, 3> X;
        for (int k = 0; k < 3; ++k)
            X[k] = mesh.vertices[t[k]];
        // Curved local edges (a -> b) with their curve oriented from a to b.
        struct Bent {
            int a, b;
            const mesh::BoundaryEdge* edge;
            bool forward;
        };
        std::vector<Bent> bent;
        if (p > 1)
            for (int k = 0; k < 3; ++k) {
                const int a = k, b = (k + 1) % 3;
                auto it = boundary_of.find(key(t[a], t[b]));
                if (it == boundary_of.end())
                    continue;
                const auto& be = mesh.boundary[it->second];
                if (be.curve && is_curved(be))
                    bent.push_back({a, b, &be, be.v0 == t[a]});
            }
        m_curved[e] = !bent.empty();
        auto map = [&](const std::array<double, 3>& l) {
            std::array<double, 2> x{0, 0};
            for (int k = 0; k < 3; ++k)
                for (int d = 0; d < 2; ++d)
                    x[d] += l[k] * X[k][d];
            for (const auto& bnd : bent) {
                const double w = l[bnd.a] + l[bnd.b];
                if (w <= 0.0)
                    continue;
                const double s = l[bnd.b] / w;
                const mesh::Point c = curve_at_chord_fraction(*bnd.edge, bnd.forward ? s : 1.0 - s);
                const double cr[2] = {c.r, c.z};
                for (int d = 0; d < 2; ++d)
                    x[d] += w * (cr[d] - ((1 - s) * X[bnd.a][d] + s * X[bnd.b][d]));
            }
            return x;
        };
        for (int a = 0; a < m_nloc; ++a) {
            const auto& id = lat[a];
            int g;
            int zeros = 0, at_vertex = -1;
            for (int k = 0; k < 3; ++k) {
                zeros += id[k] == 0;
                if (id[k] == p)
                    at_vertex = k;
            }
            if (at_vertex >= 0) {
                g = t[at_vertex];
            } else if (zeros == 1) {
                // On local edge (ea -> eb); q = p * l_eb.
                int ea = 0;
                for (int k = 0; k < 3; ++k)
                    if (id[k] == 0)
                        ea = (k + 1) % 3;
                const int eb = (ea + 1) % 3;
                const int q = id[eb];
                const int start = edge_nodes(t[ea], t[eb]);
                const int pos = t[ea] < t[eb] ? q : p - q;
                g = start + pos - 1;
            } else {
                g = static_cast<int>(m_nodes.size());
                m_nodes.emplace_back();
            }
            m_elements[e * m_nloc + a] = g;
            if (g >= m_vertices) {
                const std::array<double, 3> l{id[0] / double(p), id[1] / double(p),
                                              id[2] / double(p)};
                m_nodes[g] = map(l);
            }
        }
    }

    // A curved element must map one to one: check the Jacobian at a fine set of points.
    const LagrangeTriangle& geo = fe;
    constexpr int probe = 8;
    bool folded = false;
    // Places the non-vertex nodes of element e on the affine map of its vertices.
    auto straighten = [&](std::size_t e) {
        const auto& lattice_nodes = fe.lattice();
        for (int a = 3; a < m_nloc; ++a) {
            const int g = m_elements[e * m_nloc + a];
            std::array<double, 2> x{0, 0};
            for (int k = 0; k < 3; ++k)
                for (int d = 0; d < 2; ++d)
                    x[d] +=
                        lattice_nodes[a][k] / double(p) * m_nodes[m_elements[e * m_nloc + k]][d];
            m_nodes[g] = x;
        }
        m_curved[e] = false;
    };
    for (std::size_t e = 0; e < m_curved.size(); ++e) {
        if (!m_curved[e])
            continue;
        for (int i = 0; i <= probe; ++i)
            for (int j = 0; i + j <= probe; ++j) {
                const std::array<double, 3> l{1.0 - double(i + j) / probe, double(i) / probe,
                                              double(j) / probe};
                const ShapeValues s = geo.shape(l);
                double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
                for (int a = 0; a < s.n; ++a) {
                    const auto& x = m_nodes[m_elements[e * m_nloc + a]];
                    j11 += s.dxi[a] * x[0], j12 += s.deta[a] * x[0];
                    j21 += s.dxi[a] * x[1], j22 += s.deta[a] * x[1];
                }
                if (!(j11 * j22 - j12 * j21 > 0.0))
                    folded = true;
            }
        // A curved element that would fold over (a thin sliver in a sharp corner of a curved
        // wall) keeps straight edges instead: locally second-order geometry, but valid.
        if (folded) {
            straighten(e);
            ++m_straightened;
        }
        folded = false;
    }

    std::set<int> axis, surface;
    for (const auto& b : mesh.boundary) {
        SurfaceEdge se;
        se.tag = b.tag;
        se.dofs[0] = b.v0;
        se.dofs[1] = b.v1;
        if (p > 1) {
            const int start = edge_start.at(key(b.v0, b.v1));
            for (int q = 1; q < p; ++q)
                se.dofs[1 + q] = start + (b.v0 < b.v1 ? q : p - q) - 1;
        }
        for (int k = 0; k <= p; ++k) {
            if (b.tag == mesh::BoundaryTag::axis)
                axis.insert(se.dofs[k]);
            if (b.tag == mesh::BoundaryTag::free_surface)
                surface.insert(se.dofs[k]);
        }
        m_boundary.push_back(se);
    }
    // A vertex touching the axis alone (a cone apex) is on the axis too.
    for (int i = 0; i < m_vertices; ++i)
        if (m_nodes[i][0] == 0.0)
            axis.insert(i);
    m_axis.assign(axis.begin(), axis.end());
    m_surface.assign(surface.begin(), surface.end());
    m_coupling = element_coupling(m_elements, m_nloc, size());
}

EdgePoint FunctionSpace::edge_point(const SurfaceEdge& e, double t) const {
    EdgePoint p{};
    double dN[max_order + 1];
    lagrange_edge(m_order, t, p.N.data(), dN);
    for (int k = 0; k <= m_order; ++k) {
        const auto& x = m_nodes[e.dofs[k]];
        p.r += p.N[k] * x[0], p.z += p.N[k] * x[1], p.dr += dN[k] * x[0], p.dz += dN[k] * x[1];
    }
    return p;
}

mesh::NodalMesh FunctionSpace::nodal_mesh() const {
    mesh::NodalMesh n;
    n.order = m_order;
    n.nodes = m_nodes;
    for (std::size_t e = 0; e < element_count(); ++e) {
        const auto nodes = element(e);
        n.triangles.emplace_back(nodes.begin(), nodes.end());
    }
    for (const auto& b : m_boundary) {
        n.lines.emplace_back(b.dofs.begin(), b.dofs.begin() + m_order + 1);
        n.line_tags.push_back(b.tag);
    }
    return n;
}

} // namespace slosh::fem
