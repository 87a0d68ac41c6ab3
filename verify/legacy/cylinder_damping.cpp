#include "verify/legacy/cylinder_damping.hpp"

#include <cmath>

#include "verify/legacy/bessel.hpp"

namespace slosh::verify {

double cylinder_wall_factor(int m, int n, double radius, double depth) {
    // Psi = J_m(k r) cosh(k z) / cosh(k h), k = e_mn / R, J_m'(k R) = 0. With
    // int_0^R J_m(k r)^2 r dr = (R^2/2)(1 - m^2/e^2) J_m(e)^2 = D J_m(e)^2 (J_m(e)^2 cancels):
    //   side wall: R [k^2 int_0^h sinh^2 + (m/R)^2 int_0^h cosh^2] / cosh^2(k h),
    //   bottom:    int_0^R (Psi_r^2 + m^2 Psi^2/r^2) r dr = k^2 D / cosh^2(k h) (by parts, the
    //              boundary term vanishing with J_m'(e) = 0),
    //   energy:    kappa D, kappa = k tanh(k h).
    // sinh(2x) / (2 cosh^2 x) = tanh x keeps every term finite for deep fills.
    const double e = bessel_derivative_root(m, n), R = radius, h = depth;
    const double k = e / R, t = std::tanh(k * h), c = std::cosh(k * h);
    const double sech2 = 1.0 / (c * c);
    const double sinh2 = 0.5 * (t / k - h * sech2), cosh2 = 0.5 * (t / k + h * sech2);
    const double D = 0.5 * R * R * (1.0 - double(m * m) / (e * e));
    const double wall = R * (k * k * sinh2 + double(m * m) / (R * R) * cosh2);
    const double bottom = k * k * D * sech2;
    return (wall + bottom) / (k * t * D);
}

} // namespace slosh::verify
