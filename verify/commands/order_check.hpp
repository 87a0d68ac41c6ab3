#pragma once
// The azimuthal orders a command was asked for, checked against what its mesh resolves.
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel_series.hpp"

namespace slosh::verify {

/// Throws InputError naming `option` for an empty list, a negative order, or an order above
/// fem::max_resolved_order(settings) (the message gives the limit and why).
void check_orders(const std::vector<int>& orders, const fem::ProblemSettings& settings,
                  const char* option);

/// The report's ten-function basis (five odd powers, five Bessel functions) resolves five slosh
/// modes: its sixth eigenvalue and above are combinations that nearly vanish on the free surface,
/// kappa 60 to 1e13 1/m against the FEM's 18 to 35 1/m on cylinder-flat and the sphere (a
/// BesselSeries test holds it). Listing them as slosh coordinates would compare noise.
inline constexpr int max_ritz_modes = BesselSeriesOptions{}.deep;

/// Throws InputError for a --modes outside 1..max_ritz_modes, with the reason.
void check_ritz_modes(int modes);

} // namespace slosh::verify
