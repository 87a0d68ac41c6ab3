#pragma once
// The damping of each solved mode for a tank case: the Stokes layer on the wetted wall when the
// liquid's kinematic viscosity is given, and the drag of the case's ring baffles below the free
// surface (docs/theory.md, "Damping").
#include <string>
#include <vector>

#include "fem/damping.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct ModeDamping {
    double wall = 0;    // damping ratio from the wall's Stokes layer (0 without a viscosity)
    double baffles = 0; // damping ratio from the submerged baffles
    double total() const { return wall + baffles; }
};

/// The baffles of the case in the liquid of this problem, inner radii resolved from widths on
/// its wetted wall; those at or above the fill are left out. Throws InputError naming the case
/// line of a baffle that does not fit inside the wall.
std::vector<fem::RingBaffle> submerged_baffles(const TankCase& tank,
                                               const fem::SloshProblem& problem, double fill);

/// Damping of every mode of the solved problem, in the order of problem.modes().
/// `wave_amplitude` (m) at the wall for the baffle drag; 0 for the amplitude-free form.
std::vector<ModeDamping> mode_damping(const TankCase& tank, const fem::SloshProblem& problem,
                                      double fill, double wave_amplitude);

/// "stokes-layer", "stokes-layer+baffles", "baffles" or "none": what the damping columns hold.
std::string damping_method(const TankCase& tank);

} // namespace slosh::verify
