#pragma once
#include <functional>

#include "../support.hpp"
#include "fem/assembly.hpp"
#include "fem/beam.hpp"
#include "fem/function_space.hpp"
#include "fem/quadrature.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/mesher.hpp"

namespace slosh::test {

inline mesh::TriMesh mesh_of(const mesh::BoundaryLoop& loop, double fill, double size, double grading = 0.0) {
    mesh::MeshOptions o;
    o.surface_size = size;
    o.global_size = grading == 0.0 ? size : 4 * size;
    o.grading = grading;
    return mesh::triangulate(mesh::clip(loop, fill), o);
}

/// The problem's modes set up and solved: each kappa_n and a pointer to its mode shape (into the
/// problem, which must outlive them), as the propellant matrices take them.
struct SolvedModes {
    std::vector<double> kappa;
    std::vector<const Eigen::VectorXd*> psi;
};
inline SolvedModes solved_modes(fem::SloshProblem& p) {
    p.setup();
    p.solve();
    SolvedModes out;
    for (const auto& m : p.modes())
        out.kappa.push_back(m.kappa), out.psi.push_back(&m.psi);
    return out;
}

/// m = 1 settings of a preset with `modes` slosh modes (what the propellant matrices take).
inline fem::ProblemSettings m1_settings(const std::string& preset, int modes) {
    fem::ProblemSettings s = fem::preset(preset);
    s.orders = {1};
    s.modes = modes;
    return s;
}

/// A uniform beam of `elements` Euler-Bernoulli elements from z = 0 to `length`.
inline fem::BeamStructure uniform_beam(int elements, double length, double mu, double EI) {
    fem::BeamStructure b;
    for (int i = 0; i <= elements; ++i)
        b.add_node(length * i / elements);
    for (int i = 0; i < elements; ++i)
        b.add_element(i, i + 1, mu, EI);
    return b;
}

/// Nodal interpolant of f.
inline Eigen::VectorXd interpolate(const fem::FunctionSpace& V, const std::function<double(double, double)>& f) {
    Eigen::VectorXd u(V.size());
    for (int i = 0; i < V.size(); ++i) u[i] = f(V.nodes()[i][0], V.nodes()[i][1]);
    return u;
}

/// b_i = int_boundary (grad u . n) N_i r ds, on the (straight) boundary edges of the mesh.
inline Eigen::VectorXd boundary_flux(const fem::FunctionSpace& V,
                                     const std::function<std::array<double, 2>(double, double)>& grad) {
    const int p = V.order();
    const auto g = fem::gauss_legendre(p + 4);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(V.size());
    for (const auto& e : V.boundary()) {
        const auto& a = V.nodes()[e.dofs[0]];
        const auto& c = V.nodes()[e.dofs[1]];
        const double dr = c[0] - a[0], dz = c[1] - a[1], len = std::hypot(dr, dz);
        const double nr = dz / len, nz = -dr / len; // outward: the interior is on the left
        for (std::size_t q = 0; q < g.x.size(); ++q) {
            double N[fem::max_order + 1], dN[fem::max_order + 1];
            fem::lagrange_edge(p, g.x[q], N, dN);
            const double r = a[0] + g.x[q] * dr, z = a[1] + g.x[q] * dz;
            const auto gu = grad(r, z);
            const double w = g.w[q] * len * r * (gu[0] * nr + gu[1] * nz);
            for (int k = 0; k <= p; ++k) b[e.dofs[k]] += w * N[k];
        }
    }
    return b;
}

} // namespace slosh::test
