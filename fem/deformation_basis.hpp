#pragma once
// The free-free structure in deformation coordinates (docs/theory.md, "Conditioning of the beam
// model"). The nodal coordinates x (w in m, theta in rad) of a structure whose elements and
// springs connect every node are
//
//     x = R a + S y
//
// with a the rigid translation and rotation (R: BeamStructure::rigid_modes) and y the
// deformations of the edges of a spanning tree rooted at node 0 (S: node 0 held): per element its
// end rotations relative to the chord, phi_1 = theta_1 - (w_2 - w_1)/L and
// phi_2 = theta_2 - (w_2 - w_1)/L (rad), per spring the relative displacement and rotation of its
// two nodes. The strain energy is a sum over the edges of their own deformations, so the
// stiffness in y is formed from the element and spring data without cancellation: per element
// EI / ((1 + phi) L) [4 + phi, 2 - phi; 2 - phi, 4 + phi], per spring diag(k_t, k_r), exact to
// the rounding of those entries. The assembled K in x has the same energies only as differences
// of terms of size EI / L^3 times the nodal values, a cancellation that grows like the element
// count to the fourth power and loses the lowest frequencies of a finely divided beam
// (1e-4 relative at 400 elements).
#include <vector>

#include <Eigen/Dense>

#include "fem/beam.hpp"

namespace slosh::fem {

class DeformationBasis {
  public:
    /// Throws std::runtime_error when an element or spring does not reach some node (an
    /// unconnected part: a third zero-frequency motion).
    explicit DeformationBasis(const BeamStructure& structure);

    /// Rows of x (the structure's nodal coordinates) and of y (deformations).
    int dof_count() const { return m_dofs; }
    int size() const { return m_dofs - rigid_count; }

    /// X = S Y, column by column (Y has size() rows).
    Eigen::MatrixXd expand(const Eigen::MatrixXd& Y) const;
    /// S^T X (X has dof_count() rows): the adjoint of expand.
    Eigen::MatrixXd reduce(const Eigen::MatrixXd& X) const;
    /// S^T K S of the structure's elements and springs, formed from their own data.
    Eigen::MatrixXd stiffness() const;

    static constexpr int rigid_count = 2;

  private:
    enum class Kind { element_up, element_down, spring };
    // One edge of the tree, in breadth-first order: the child node's coordinates from the
    // parent's and the edge's two deformations (y rows `coordinate`, `coordinate` + 1).
    struct Step {
        Kind kind;
        int parent, child, coordinate;
        double length; // m: the element's length (elements)
        Eigen::Matrix2d stiffness;
    };
    // An edge that closes a loop: its deformations are combinations of the tree's (rows of S).
    struct Closing {
        bool element;
        int lower, upper; // nodes (elements: lower, upper; springs: a, b)
        double length;
        Eigen::Matrix2d stiffness;
    };
    int m_dofs = 0;
    std::vector<Step> m_steps;
    std::vector<Closing> m_closing;
};

} // namespace slosh::fem
