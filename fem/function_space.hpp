#pragma once
// Continuous Lagrange space of order p over a TriMesh: node positions, element nodes, and the
// element geometry: affine, or isoparametric of order p where an edge follows a curved wall
// (nodes placed by edge blending, Zlamal 1973, so that interior edges stay straight).
#include <array>
#include <span>
#include <vector>

#include "fem/lagrange_triangle.hpp"
#include "mesh/nodal_mesh.hpp"
#include "mesh/tri_mesh.hpp"

namespace slosh::fem {

struct SurfaceEdge {
    /// The p + 1 nodes: end v0, end v1, then the interior nodes from v0 to v1.
    std::array<int, max_order + 1> dofs{};
    mesh::BoundaryTag tag;
};

/// A point of a boundary edge's (isoparametric) geometry at parameter t in [0, 1], with the edge's
/// shape functions there. Along the counter-clockwise boundary the outward normal is
/// (dz, -dr)/ds, so n_r ds = dz dt and n_z ds = -dr dt.
struct EdgePoint {
    double r, z, dr, dz; // position and d/dt
    std::array<double, max_order + 1> N;
    /// sum_k N_k u[dofs_k] for a nodal vector u.
    template <class Vector> double value(const SurfaceEdge& e, const Vector& u, int order) const {
        double v = 0;
        for (int k = 0; k <= order; ++k)
            v += N[k] * u[e.dofs[k]];
        return v;
    }
};

/// The dof pairs that share an element, i.e. the non-zeros of every matrix assembled over the
/// elements, column by column: column j has the rows rows[start[j]] .. rows[start[j + 1] - 1],
/// ascending (compressed sparse column).
struct DofCoupling {
    std::vector<int> start, rows;
};

class FunctionSpace {
  public:
    FunctionSpace(const mesh::TriMesh& mesh, int order);

    int order() const { return m_order; }
    int size() const { return static_cast<int>(m_nodes.size()); }
    int nodes_per_element() const { return m_nloc; }
    std::size_t element_count() const { return m_curved.size(); }
    const std::vector<std::array<double, 2>>& nodes() const { return m_nodes; }
    std::span<const int> element(std::size_t e) const {
        return {m_elements.data() + e * m_nloc, static_cast<std::size_t>(m_nloc)};
    }
    /// Whether element e needs the isoparametric geometry map (a curved boundary edge).
    bool curved(std::size_t e) const { return m_curved[e]; }
    const std::vector<SurfaceEdge>& boundary() const { return m_boundary; }
    /// Dofs on the axis r = 0, where Psi = 0 for m >= 1.
    const std::vector<int>& axis_dofs() const { return m_axis; }
    /// Dofs on the free surface F.
    const std::vector<int>& surface_dofs() const { return m_surface; }
    /// Tank size for relative tolerances.
    double length_scale() const { return m_length; }
    /// The mesh vertices are nodes 0 .. vertex_count - 1.
    int vertex_count() const { return m_vertices; }
    /// The geometry of boundary edge e at parameter t.
    EdgePoint edge_point(const SurfaceEdge& e, double t) const;
    /// Every node of every element and boundary edge, for the mesh files of the order solved.
    mesh::NodalMesh nodal_mesh() const;
    /// Curved elements given straight edges because their curved map would fold over.
    int straightened() const { return m_straightened; }
    /// Sparsity of the element matrices, built once with the space and shared by every order m.
    const DofCoupling& coupling() const { return m_coupling; }

  private:
    int m_order, m_nloc, m_vertices;
    std::vector<std::array<double, 2>> m_nodes;
    std::vector<int> m_elements;
    std::vector<bool> m_curved;
    std::vector<SurfaceEdge> m_boundary;
    std::vector<int> m_axis, m_surface;
    double m_length = 1;
    int m_straightened = 0;
    DofCoupling m_coupling;
};

} // namespace slosh::fem
