#pragma once
// Deflection shapes of the beam that carries a tank (the vehicle's generalized coordinates q_a):
// lateral displacement W_a(z) and section rotation Theta_a(z) per unit q_a, so that a wall point
// at (r, theta_c, z) moves by W e_x - Theta r cos(theta_c) e_z (coupling note, section 1).
#include <functional>
#include <string>
#include <vector>

namespace slosh::fem {

/// Where a shape comes from (the report's named terms need the beam ends and the Y_j).
enum class ShapeKind { translation, rotation, beam_lower, beam_upper, hermite, tabulated };

struct DeflectionShape {
    std::string name;
    ShapeKind kind = ShapeKind::translation;
    /// Whether q_a is an angle (unit rad, W in m/rad) or a length (unit m, W dimensionless).
    bool angular = false;
    std::function<double(double)> W;     // lateral displacement per unit q_a
    std::function<double(double)> Theta; // section rotation per unit q_a (Euler-Bernoulli: W')
    /// The Lockheed report's eq. 3.2 rotates a layer of liquid with the chord of the beam only:
    /// its rotation per unit q_a (constant; zero for the fundamental deflection functions Y_j).
    double layer_rotation = 0;
    std::string unit() const { return angular ? "rad" : "m"; }
};

/// Rigid translation: W = 1, Theta = 0.
DeflectionShape rigid_translation(const std::string& name = "translation");

/// Rigid rotation about the height z_ref: W = z - z_ref, Theta = 1.
DeflectionShape rigid_rotation(double z_ref, const std::string& name = "rotation");

/// The report's beam-end coordinates of a beam from z_lower of length L: u^l (W = 1 - s) and
/// u^r (W = s), s = (z - z_lower)/L, both rotating with the chord (Theta = -1/L, 1/L).
DeflectionShape beam_end(bool upper, double z_lower, double length, const std::string& name);

/// The four Hermite cubic shapes of a beam element from z1 to z2, in the order w1, theta1,
/// w2, theta2 (Theta = W').
std::vector<DeflectionShape> hermite_element(double z1, double z2, const std::string& prefix);

/// A tabulated deflection function Y(z) (rows in ascending z, at least two): cubic Hermite
/// interpolation with the slopes dY given, or, when dY is empty, three-point finite-difference
/// slopes; Theta is the interpolant's derivative. Constant continuation outside the rows is
/// refused: the caller checks that the table spans the liquid. Throws std::invalid_argument.
DeflectionShape tabulated_shape(const std::string& name, std::vector<double> z,
                                std::vector<double> Y, std::vector<double> dY);

} // namespace slosh::fem
