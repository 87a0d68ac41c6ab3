#include "verify/legacy/equivalent_cylinder.hpp"

#include <cmath>
#include <numbers>

namespace slosh::verify {

EquivalentCylinder equivalent_cylinder(double V, double R, double rho) {
    // Constants as printed in NSTS 08209 section 3.3.1.2 (rounded forms of 2/(e(e^2-1)) = 0.4545,
    // e = 1.841, 2/e = 1.086, e/2 = 0.9205).
    constexpr double cubic_inches_per_ft3 = 12.0 * 12.0 * 12.0;
    EquivalentCylinder c{};
    const double Mt = V * rho / nsts_g0_ft_per_s2;
    c.height = V * cubic_inches_per_ft3 / (std::numbers::pi * R * R);
    const double x = c.height / R;
    c.slosh_mass = x > 0 ? 0.4545 * Mt / x * std::tanh(1.84 * x) : 0.0;
    c.xcg = 1.086 * R * std::tanh(0.9205 * x);
    c.lambda = std::sqrt(1.841 * std::tanh(1.841 * x));
    return c;
}

} // namespace slosh::verify
