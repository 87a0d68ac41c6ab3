#include "verify/legacy/damping_correlations.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slosh::verify {

namespace {
// The constants of the correlations as printed (NASA SP-106, chapter 4).
constexpr double stephens_coefficient = 5.23, mikishev_coefficient = 4.98, mikishev_bottom = 0.318;
constexpr double first_root = 1.84; // e_11 to the digits the correlations print
constexpr double sphere_coefficient = 0.131, sphere_exponent = 0.359, sphere_slope = 0.46;
constexpr double sphere_scale = 1e4;
constexpr double miles_coefficient = 2.83, miles_decay = 4.6;

void require_positive(double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string(what) + " must be positive and finite");
}

double viscous_scale(double nu, double R, double g) {
    require_positive(nu, "kinematic viscosity");
    require_positive(R, "radius");
    require_positive(g, "axial acceleration");
    return std::sqrt(nu) * std::pow(R, -0.75) * std::pow(g, -0.25);
}
} // namespace

double stephens_cylinder_decrement(double nu, double R, double g, double h) {
    const double s = viscous_scale(nu, R, g);
    require_positive(h, "depth");
    const double x = h / R;
    return stephens_coefficient * s * std::pow(std::tanh(first_root * x), -0.25) *
           (1.0 + 2.0 * (1.0 - x) / std::sinh(2.0 * first_root * x));
}

double mikishev_cylinder_decrement(double nu, double R, double g, double h) {
    const double s = viscous_scale(nu, R, g);
    require_positive(h, "depth");
    const double x = h / R;
    return mikishev_coefficient * s *
           (1.0 + (mikishev_bottom / std::sinh(first_root * x)) *
                      ((1.0 - x) / std::cosh(first_root * x) + 1.0));
}

double mikishev_sphere_decrement(double nu, double R, double g, double h) {
    viscous_scale(nu, R, g);
    require_positive(h, "depth");
    const double B =
        sphere_scale * nu * std::pow(R, -1.5) / std::sqrt(g) / (2.0 * std::numbers::sqrt2);
    const double x = h / R, base = sphere_coefficient * std::pow(B, sphere_exponent);
    if (x <= 1.0)
        return base / x;
    return base * (1.0 + sphere_slope * (2.0 - x)) / ((1.0 + sphere_slope) * (2.0 - x));
}

double miles_ring_baffle_decrement(double d, double w, double R, double eta) {
    require_positive(R, "radius");
    require_positive(w, "baffle width");
    if (d <= 0)
        return 0.0; // a baffle above the surface does not damp
    const double alpha = (w / R) * (2.0 - w / R);
    const double delta = miles_coefficient * std::exp(-miles_decay * d / R) * std::pow(alpha, 1.5);
    return eta > 0 ? delta * std::sqrt(eta / R) : delta;
}

double damping_ratio_of_decrement(double delta) {
    return delta / (2.0 * std::numbers::pi);
}

} // namespace slosh::verify
