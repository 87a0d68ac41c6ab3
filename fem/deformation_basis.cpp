#include "fem/deformation_basis.hpp"

#include <deque>
#include <stdexcept>

namespace slosh::fem {

namespace {

using W = BeamStructure;

// The element's stiffness in its end rotations relative to the chord (phi_1, phi_2): the 4 x 4
// element stiffness is B^T k B with B the rows of phi_1 and phi_2 in (w1, theta1, w2, theta2)
// (asserted in the tests for both element kinds).
Eigen::Matrix2d chord_stiffness(double L, double EI, double phi) {
    Eigen::Matrix2d k;
    k << 4 + phi, 2 - phi, 2 - phi, 4 + phi;
    return EI / ((1 + phi) * L) * k;
}

} // namespace

DeformationBasis::DeformationBasis(const BeamStructure& s) : m_dofs(s.dof_count()) {
    const int n = s.node_count();
    if (n < 1)
        throw std::invalid_argument("deformation basis: the structure has no node");
    // Edges: elements first (index e), then springs (index elements + k), in their order.
    struct Edge {
        bool element;
        int a, b; // elements: lower, upper
        double length;
        Eigen::Matrix2d stiffness;
    };
    std::vector<Edge> edges;
    for (const auto& e : s.elements()) {
        const double L = s.node_z(e.upper) - s.node_z(e.lower);
        const double phi = shear_parameter(L, e.bending_stiffness, e.shear_stiffness);
        edges.push_back({true, e.lower, e.upper, L, chord_stiffness(L, e.bending_stiffness, phi)});
    }
    for (const auto& p : s.springs()) {
        Eigen::Matrix2d k = Eigen::Matrix2d::Zero();
        k(0, 0) = p.translational;
        k(1, 1) = p.rotational;
        edges.push_back({false, p.a, p.b, 0.0, k});
    }
    std::vector<std::vector<int>> at(n);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        at[edges[i].a].push_back(static_cast<int>(i));
        at[edges[i].b].push_back(static_cast<int>(i));
    }
    // Breadth-first from node 0 (held in S): each edge that reaches a new node is a tree edge.
    std::vector<bool> reached(n, false), used(edges.size(), false);
    std::deque<int> queue{0};
    reached[0] = true;
    int coordinate = 0;
    while (!queue.empty()) {
        const int p = queue.front();
        queue.pop_front();
        for (int i : at[p]) {
            const Edge& e = edges[i];
            const int c = e.a == p ? e.b : e.a;
            if (used[i] || reached[c])
                continue;
            used[i] = true;
            reached[c] = true;
            queue.push_back(c);
            const Kind kind =
                !e.element ? Kind::spring : (p == e.a ? Kind::element_up : Kind::element_down);
            m_steps.push_back({kind, p, c, coordinate, e.length, e.stiffness});
            coordinate += 2;
        }
    }
    for (int i = 0; i < n; ++i)
        if (!reached[i])
            throw std::runtime_error("coupled modes: node " + std::to_string(i) + " (z " +
                                     std::to_string(s.node_z(i)) +
                                     " m) is not connected to node 0 by elements or springs (an "
                                     "unconnected part: a zero-frequency motion besides the two "
                                     "rigid-body modes)");
    for (std::size_t i = 0; i < edges.size(); ++i)
        if (!used[i])
            m_closing.push_back(
                {edges[i].element, edges[i].a, edges[i].b, edges[i].length, edges[i].stiffness});
}

Eigen::MatrixXd DeformationBasis::expand(const Eigen::MatrixXd& Y) const {
    if (Y.rows() != size())
        throw std::invalid_argument("deformation basis: expand of the wrong size");
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(m_dofs, Y.cols());
    for (const Step& t : m_steps) {
        const auto wp = X.row(W::w_dof(t.parent)), tp = X.row(W::theta_dof(t.parent));
        const auto y1 = Y.row(t.coordinate), y2 = Y.row(t.coordinate + 1);
        switch (t.kind) {
        case Kind::element_up: { // parent lower: chord slope theta_1 - phi_1
            const Eigen::RowVectorXd chord = tp - y1;
            X.row(W::w_dof(t.child)) = wp + t.length * chord;
            X.row(W::theta_dof(t.child)) = chord + y2;
            break;
        }
        case Kind::element_down: { // parent upper: chord slope theta_2 - phi_2
            const Eigen::RowVectorXd chord = tp - y2;
            X.row(W::w_dof(t.child)) = wp - t.length * chord;
            X.row(W::theta_dof(t.child)) = chord + y1;
            break;
        }
        case Kind::spring:
            X.row(W::w_dof(t.child)) = wp + y1;
            X.row(W::theta_dof(t.child)) = tp + y2;
            break;
        }
    }
    return X;
}

Eigen::MatrixXd DeformationBasis::reduce(const Eigen::MatrixXd& X) const {
    if (X.rows() != m_dofs)
        throw std::invalid_argument("deformation basis: reduce of the wrong size");
    // The adjoint of expand, the steps in reverse: a child's accumulated load is final once every
    // step below it in the tree has passed it to the child.
    Eigen::MatrixXd G = X, Y(size(), X.cols());
    for (auto it = m_steps.rbegin(); it != m_steps.rend(); ++it) {
        const Step& t = *it;
        const Eigen::RowVectorXd gw = G.row(W::w_dof(t.child)), gt = G.row(W::theta_dof(t.child));
        G.row(W::w_dof(t.parent)) += gw;
        switch (t.kind) {
        case Kind::element_up:
            G.row(W::theta_dof(t.parent)) += t.length * gw + gt;
            Y.row(t.coordinate) = -t.length * gw - gt;
            Y.row(t.coordinate + 1) = gt;
            break;
        case Kind::element_down:
            G.row(W::theta_dof(t.parent)) += -t.length * gw + gt;
            Y.row(t.coordinate + 1) = t.length * gw - gt;
            Y.row(t.coordinate) = gt;
            break;
        case Kind::spring:
            G.row(W::theta_dof(t.parent)) += gt;
            Y.row(t.coordinate) = gw;
            Y.row(t.coordinate + 1) = gt;
            break;
        }
    }
    return Y;
}

Eigen::MatrixXd DeformationBasis::stiffness() const {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(size(), size());
    for (const Step& t : m_steps)
        K.block<2, 2>(t.coordinate, t.coordinate) = t.stiffness;
    if (m_closing.empty())
        return K;
    // A loop's closing edge: its deformations from the rows of S of its nodes' coordinates.
    auto row = [this](int dof) -> Eigen::RowVectorXd {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(m_dofs);
        e(dof) = 1;
        return reduce(e).transpose();
    };
    for (const Closing& c : m_closing) {
        const Eigen::RowVectorXd wa = row(W::w_dof(c.lower)), ta = row(W::theta_dof(c.lower));
        const Eigen::RowVectorXd wb = row(W::w_dof(c.upper)), tb = row(W::theta_dof(c.upper));
        Eigen::MatrixXd B(2, size());
        if (c.element) {
            const Eigen::RowVectorXd chord = (wb - wa) / c.length;
            B.row(0) = ta - chord;
            B.row(1) = tb - chord;
        } else {
            B.row(0) = wb - wa;
            B.row(1) = tb - ta;
        }
        K += B.transpose() * c.stiffness * B;
    }
    return K;
}

} // namespace slosh::fem
