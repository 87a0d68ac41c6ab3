#pragma once
// The modes of one solved fill as `slosh modes` and the Python module's modes() give them: per
// mode kappa, lambda = sqrt(kappa a), omega = sqrt(kappa a_x), the frequency and the
// eigen-residual, checked finite, and each mode's damping when the case has any.
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/analysis/mode_damping.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct ModeValues {
    int m = 0, n = 0;
    double kappa = 0;     // 1/m
    double lambda = 0;    // sqrt(kappa a), a the free-surface radius
    double omega = 0;     // rad/s: sqrt(kappa a_x)
    double frequency = 0; // Hz
    double residual = 0;  // the eigen-solution's relative residual
    ModeDamping damping;  // zero unless asked for
};

/// Every mode of the solved `problem` (filled to `fill`, m) in its order, at the axial
/// acceleration `axial_acceleration` (m/s^2); with `damping`, each one's damping ratios
/// (mode_damping, the baffles' drag at `wave_amplitude`, m; 0: the amplitude-free form). Throws
/// fem::NumericalError naming the mode when a value is not finite.
std::vector<ModeValues> fill_modes(const TankCase& tank, const fem::SloshProblem& problem,
                                   double fill, double axial_acceleration, bool damping,
                                   double wave_amplitude);

} // namespace slosh::verify
