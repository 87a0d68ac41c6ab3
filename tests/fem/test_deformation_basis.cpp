// The structure in deformation coordinates (fem/deformation_basis.hpp): x = R a + S y is a change
// of coordinates, expand and reduce are adjoint, and the stiffness formed from the element and
// spring data is the assembled one in y, for Euler-Bernoulli and shear-deformable elements, tree
// and loop-closing springs.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fem/beam.hpp"
#include "fem/deformation_basis.hpp"

using namespace slosh;

namespace {

// Two beams on a spring joint, the upper one shear-deformable with rotary inertia and a lumped
// mass, and a second spring between the same nodes (an edge that closes a loop). Arbitrary
// test-only numbers of unlike sizes.
fem::BeamStructure two_beams() {
    fem::BeamStructure b;
    const int a0 = b.add_node(0.0, 0), a1 = b.add_node(0.7, 0), a2 = b.add_node(2.0, 0);
    const int c0 = b.add_node(2.0, 1), c1 = b.add_node(2.4, 1), c2 = b.add_node(3.9, 1);
    b.add_element(a0, a1, 30.0, 4e6);
    b.add_element(a1, a2, 25.0, 3e6);
    b.add_element(c0, c1, 10.0, 2e6, 0.3, 5e6);
    b.add_element(c1, c2, 12.0, 1e6, 0.2, 8e6);
    b.add_spring(a2, c0, 5e7, 2e7);
    b.add_spring(c0, a2, 1e6, 3e5);
    b.add_lumped_mass(c2, 40.0, 2.0);
    return b;
}

} // namespace

TEST(DeformationBasis, IsAChangeOfCoordinatesWithTheAssembledStiffness) {
    const fem::BeamStructure b = two_beams();
    const fem::DeformationBasis d(b);
    ASSERT_EQ(d.dof_count(), b.dof_count());
    ASSERT_EQ(d.size(), b.dof_count() - 2);
    const Eigen::MatrixXd S = d.expand(Eigen::MatrixXd::Identity(d.size(), d.size()));
    Eigen::MatrixXd RS(b.dof_count(), b.dof_count());
    RS << b.rigid_modes(1.1), S;
    // [R S] is invertible: its smallest singular value is not round-off.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(RS);
    constexpr double invertible = 1e-3; // the lengths of this structure are O(1) m
    EXPECT_GT(svd.singularValues().minCoeff(), invertible * svd.singularValues().maxCoeff());
    // reduce is the transpose of expand.
    const Eigen::MatrixXd X = Eigen::MatrixXd::Random(b.dof_count(), 3);
    constexpr double roundoff = 1e-13; // sums of a few O(1) products
    EXPECT_LT((d.reduce(X) - S.transpose() * X).norm(), roundoff * X.norm() * S.norm());
    // S^T K S: the element stiffnesses in their chord rotations, the springs in relative motion.
    const Eigen::MatrixXd K = b.stiffness(), Ky = S.transpose() * K * S;
    EXPECT_LT((d.stiffness() - Ky).norm(), roundoff * Ky.norm());
    // The rigid motions are free: K R = 0 and R is not in the span of S (node 0 held).
    EXPECT_LT((K * b.rigid_modes(1.1)).norm(), roundoff * K.norm());
}

TEST(DeformationBasis, AnUnconnectedPartIsAnError) {
    fem::BeamStructure b;
    const int a0 = b.add_node(0, 0), a1 = b.add_node(1, 0);
    const int c0 = b.add_node(1, 1), c1 = b.add_node(2, 1);
    b.add_element(a0, a1, 1, 1);
    b.add_element(c0, c1, 1, 1);
    EXPECT_THROW(fem::DeformationBasis{b}, std::runtime_error);
    b.add_spring(a1, c0, 1e3, 1e3);
    EXPECT_NO_THROW(fem::DeformationBasis{b});
}
