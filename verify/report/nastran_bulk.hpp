#pragma once
// The propellant's matrices and its spring-mass analog as NASTRAN bulk data, so that a vehicle
// model can include the liquid either as direct matrix input (DMIG, selected in case control
// with M2GG/K2GG) or as concentrated masses and scalar springs (CONM2, CELAS2).
//
// Card layouts: Autodesk Nastran Reference Guide, Section 4 "Bulk Data", entries DMIG (Direct
// Matrix Input at Points), CONM2, CELAS2, GRID, RBE2, SPOINT; large-field format as in Altair
// OptiStruct Reference Guide, "Bulk Data Guidelines" (fields of 16 characters, '*' after the
// entry name and in column 1 of each continuation line, first and last field of a line 8
// characters).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fem/analog.hpp"
#include "fem/deflection_shape.hpp"

namespace slosh::verify {

/// A degree of freedom: a grid point's component 1..6, or a scalar point (component 0).
struct NastranDof {
    int point = 0;
    int component = 0;
};

/// Identification numbers of the cards. The tank grid is the vehicle model's (not defined in
/// the output); scalar points, the analog's grid points and the elements are numbered upward
/// from their first ids.
struct NastranIds {
    int tank_grid = 1000;
    int first_spoint = 1001;
    int first_grid = 1101;
    int first_element = 1201;
};

/// Where each coordinate lives: the first rigid translation on the tank grid's component 1 (x),
/// the first rigid rotation on its component 5 (rotation about y, which moves a point at height
/// z by (z - z_ref) in x: the coupling note's W = z - z_ref, Theta = 1), every other shape and
/// every slosh coordinate on a scalar point.
std::vector<NastranDof> nastran_dofs(const std::vector<fem::DeflectionShape>& shapes,
                                     int slosh_coordinates, const NastranIds& ids);

/// Height of the tank grid (m, the case's z): the first rotation's centre, or `fallback_z` when
/// no shape is a rotation.
double tank_grid_height(const std::vector<fem::DeflectionShape>& shapes, double fallback_z);

struct NastranMatrices {
    std::vector<std::string> header; // comment lines (without "$ ")
    std::vector<std::string> labels, units;
    std::vector<NastranDof> dofs;
    Eigen::MatrixXd A, B; // all coordinates, SI (kg, m, rad; N)
    Eigen::MatrixXd B_g;  // the shapes' block only
};

/// DMIG* (large field, double precision, symmetric: form 6, upper triangle by columns) entries
/// MLIQ = A, KLIQ = B and KGLIQ = B_g, SPOINT entries for the scalar points, and a comment
/// header naming each coordinate's degree of freedom. Throws std::runtime_error on a value that
/// is not finite.
std::string nastran_matrices(const NastranMatrices& m, const NastranIds& ids);

/// The analog (fem::MechanicalAnalog) on the tank grid at `tank_z` (m): the fixed mass as a
/// CONM2 on the tank grid, offset to its height, with its pitch inertia I_0 about x and y; per
/// slosh mass a grid point carrying a CONM2, free in x and y and rigid with the tank otherwise
/// (RBE2), and a CELAS2 in x and in y to an attachment grid point rigid with the tank (RBE2).
std::string nastran_analog(const fem::MechanicalAnalog& analog, double tank_z,
                           const std::vector<std::string>& header, const NastranIds& ids);

/// A real in a 16-character field with 10 significant digits ("-1.234567890E+03"); fewer
/// digits only when the exponent needs three.
std::string nastran_real16(double v);

} // namespace slosh::verify
