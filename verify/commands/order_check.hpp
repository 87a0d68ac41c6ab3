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

/// Throws InputError naming `option` for a count of modes outside 1..max_ritz_modes, with the
/// reason.
void check_ritz_modes(int modes, const char* option = "--modes");

} // namespace slosh::verify
