#pragma once
// A free-free beam structure for the coupled vehicle modes (coupling note, section 5): Hermite
// cubic Euler-Bernoulli elements with consistent mass, or, where a shear stiffness kGA is given,
// the shear-deformable (Timoshenko) cubic element, lumped masses with rotary inertia, and
// translational/rotational springs between nodes. Each node carries two coordinates: the lateral
// displacement w (m) and the section rotation theta (rad; theta = w' without shear), in that
// order.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace slosh::fem {

/// The shear-deformation parameter phi = 12 EI / (kGA L^2) of an element (-): 0 for a shear
/// stiffness kGA (N) of +infinity (Euler-Bernoulli).
double shear_parameter(double length, double bending_stiffness, double shear_stiffness);

/// Stiffness of a uniform cubic element of length L (m), bending stiffness EI (N m^2) and shear
/// parameter phi (shear_parameter), coordinates (w1, theta1, w2, theta2). phi = 0: the Hermite
/// Euler-Bernoulli element; phi > 0: the shear-deformable (Timoshenko) two-node element whose
/// interpolation solves the static Timoshenko equations exactly (Friedman and Kosmatka, "An
/// improved two-node Timoshenko beam finite element", Computers & Structures 47(3), 1993).
Eigen::Matrix4d beam_element_stiffness(double length, double bending_stiffness,
                                       double shear_parameter = 0);

/// The interpolation of a uniform element of length L (m) and shear parameter phi at
/// s = (z - z1) / L in [0, 1]: w(z) = sum_k w[k] q_k and the section rotation
/// theta(z) = sum_k theta[k] q_k for the coordinates q = (w1, theta1, w2, theta2). phi > 0: the
/// shapes of Friedman and Kosmatka (1993), which solve the static Timoshenko equations (the shear
/// strain w' - theta is constant along the element and theta is not w'); phi = 0: the Hermite
/// cubics and theta = w'. The mass (beam_element_mass) integrates these shapes, and anything
/// attached to the beam between nodes moves with them.
struct ElementShapes {
    double w[4], theta[4];
};
ElementShapes beam_element_shapes(double length, double shear_parameter, double s);

/// Consistent mass of a uniform element: mass per length mu (kg/m) for the lateral motion and
/// rotary inertia per length j (kg m: the section's mass moment of inertia per unit length) for
/// the section rotation, in the same interpolation as the stiffness (phi = 0: the Hermite
/// cubics; phi > 0: the shear-deformable shapes of the same paper).
Eigen::Matrix4d beam_element_mass(double length, double mass_per_length,
                                  double rotary_inertia_per_length = 0, double shear_parameter = 0);

/// The dense mass M and stiffness K of a beam structure (T = qdot^T M qdot / 2, U = q^T K q / 2).
class BeamStructure {
  public:
    /// A node at height z (m) on beam `beam`; returns its index. Its coordinates are
    /// w_dof(node) and theta_dof(node).
    int add_node(double z, int beam = 0);
    /// A uniform element between two nodes, the lower one first. It belongs to the upper node's
    /// beam (at a rigid joint the lower node is the top node of the beam below). A shear
    /// stiffness kGA (N) of +infinity (the default) makes it an Euler-Bernoulli element.
    void add_element(int lower, int upper, double mass_per_length, double bending_stiffness,
                     double rotary_inertia_per_length = 0,
                     double shear_stiffness = std::numeric_limits<double>::infinity());
    /// A lumped mass (kg) with pitch inertia about its own centre (kg m^2), at a node.
    void add_lumped_mass(int node, double mass, double pitch_inertia);
    /// Springs between two nodes: translational (N/m) on w, rotational (N m/rad) on theta.
    void add_spring(int a, int b, double translational, double rotational);

    static int w_dof(int node) { return 2 * node; }
    static int theta_dof(int node) { return 2 * node + 1; }
    int node_count() const { return static_cast<int>(m_z.size()); }
    int dof_count() const { return 2 * node_count(); }
    double node_z(int node) const { return m_z.at(node); }
    int node_beam(int node) const { return m_beam.at(node); }

    struct Element {
        int lower, upper, beam;
        double mass_per_length, bending_stiffness, rotary_inertia_per_length, shear_stiffness;
    };
    const std::vector<Element>& elements() const { return m_elements; }
    struct Spring {
        int a, b;
        double translational, rotational;
    };
    const std::vector<Spring>& springs() const { return m_springs; }
    struct Lumped {
        int node;
        double mass, inertia; // kg, kg m^2 (pitch, about its own centre)
    };
    const std::vector<Lumped>& lumped_masses() const { return m_lumped; }

    /// The assembled matrices (dof_count square).
    Eigen::MatrixXd mass() const;
    Eigen::MatrixXd stiffness() const;
    /// Rigid translation (w = 1) and rotation about z_ref (w = z - z_ref, theta = 1), as two
    /// columns: the null space of K when the structure is connected.
    Eigen::MatrixXd rigid_modes(double z_ref) const;

  private:
    void check_node(int node, const char* what) const;
    std::vector<double> m_z;
    std::vector<int> m_beam;
    std::vector<Element> m_elements;
    std::vector<Lumped> m_lumped;
    std::vector<Spring> m_springs;
};

/// Elastic modes of the free-free problem (omega^2 M - K) x = 0 with the rigid-body motions
/// (columns of `rigid`, K rigid = 0) projected out: the problem is solved on the M-orthogonal
/// complement of the rigid motions, so a rigid-body mode can never appear among the elastic ones.
struct ElasticModes {
    Eigen::VectorXd omega2;    // (rad/s)^2, ascending, all positive
    Eigen::MatrixXd shapes;    // columns, x^T M x = 1, x^T M rigid = 0
    double rigid_residual = 0; // |K rigid| / (|K| |rigid|), Frobenius norms
};

/// |K rigid| / (|K| |rigid|) (Frobenius norms); throws std::runtime_error when it is above the
/// round-off of assembly (a wrong rigid motion, or a spring between nodes at different heights).
double check_rigid_modes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& rigid);

/// A general-purpose solver for any (M, K, rigid); its accuracy is limited by K's conditioning
/// (the lowest omega^2 of a finely divided beam to about machine epsilon times the element count
/// to the fourth power): CoupledVehicle::modes solves in deformation coordinates instead
/// (fem/deformation_basis.hpp).
/// Throws std::runtime_error when `rigid` is not in the null space of K (relative residual above
/// rigid_tolerance) or when the complement still holds a zero or negative frequency (a mechanism:
/// an unconnected part or a missing spring) or when the dense solver fails.
ElasticModes elastic_modes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                           const Eigen::MatrixXd& rigid);

} // namespace slosh::fem
