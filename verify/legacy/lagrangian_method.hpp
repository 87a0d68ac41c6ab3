#pragma once
// The Lockheed report's Lagrangian method (coupling note, section 3): every horizontal layer of
// liquid moves laterally with the beam section at its height and rotates with the beam chord
// (eq. 3.2), and the slosh potentials of eq. 3.3 are the ten-function Ritz modes of eq. 3.4
// (verify::bessel_series). T and P (eqs. 3.1, 3.7) become the named terms of eqs. 3.6, 3.8 and
// A.1-A.8, evaluated as volume and surface integrals over the FEM mesh, and assembled into A and
// B in the same coordinates as fem::propellant_matrices. OCR corrections: docs/theory.md.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/deflection_shape.hpp"
#include "fem/function_space.hpp"
#include "verify/legacy/bessel_series.hpp"

namespace slosh::verify {

/// One of the report's named terms (dimensionless, in the report's normalisation).
struct NamedTerm {
    std::string name;  // e.g. "V^pp", "ULB_1", "s^p_2", "S_12", "p_11"
    std::string where; // the equation that defines it
    double value;
};

struct LagrangianMethod {
    std::vector<fem::DeflectionShape> shapes;
    std::vector<double> kappa;              // 1/m, Ritz
    Eigen::MatrixXd coefficients;           // c_j^n (columns), psi_n = 1 at the contact line
    Eigen::MatrixXd A_qq, A_qx, A_xx, B_xx; // same units as fem::PropellantMatrices
    std::vector<NamedTerm> named;
    double surface_radius = 0;
    Eigen::MatrixXd A() const;
    Eigen::MatrixXd B() const;
};

/// The report's method on the liquid meshed by V, with `modes` Ritz modes.
LagrangianMethod lagrangian_method(const fem::FunctionSpace& V, double fill_height,
                                   double surface_radius, double density, double axial_acceleration,
                                   const std::vector<fem::DeflectionShape>& shapes, int modes);

} // namespace slosh::verify
