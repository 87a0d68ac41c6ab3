#include "verify/analysis/fill_modes.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace slosh::verify {

std::vector<ModeValues> fill_modes(const TankCase& tank, const fem::SloshProblem& problem,
                                   double fill, double axial_acceleration, bool damping,
                                   double wave_amplitude) {
    const double a = problem.region().surface_radius();
    const std::vector<ModeDamping> zeta = damping
                                              ? mode_damping(tank, problem, fill, wave_amplitude)
                                              : std::vector<ModeDamping>(problem.modes().size());
    std::vector<ModeValues> out;
    for (std::size_t k = 0; k < problem.modes().size(); ++k) {
        const auto& md = problem.modes()[k];
        ModeValues v;
        v.m = md.m;
        v.n = md.n;
        v.kappa = md.kappa;
        v.lambda = std::sqrt(md.kappa * a);
        v.omega = std::sqrt(md.kappa * axial_acceleration);
        v.frequency = v.omega / (2.0 * std::numbers::pi);
        v.residual = md.residual;
        v.damping = zeta[k];
        for (double x : {v.kappa, v.lambda, v.omega, v.frequency, v.residual})
            if (!std::isfinite(x))
                throw fem::NumericalError("mode m=" + std::to_string(md.m) +
                                          " n=" + std::to_string(md.n) + " is not finite");
        out.push_back(v);
    }
    return out;
}

} // namespace slosh::verify
