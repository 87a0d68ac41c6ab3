#pragma once
// The mode data every VTK writer stores, under one naming scheme: point data
// phi_mM_nN_per_<L> (the mode shape Psi, normalised s(Psi, Psi) = 1) and eta_mM_nN_per_<L>2
// (free-surface elevation kappa Psi on F, zero elsewhere); field data kappa_mM_nN_per_<L>,
// lambda_mM_nN (dimensionless, sqrt(kappa a)) and f_mM_nN_hz. <L> is the output length unit.
#include <string>
#include <utility>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/cases/unit_system.hpp"

namespace slosh::verify {

struct ModeField {
    std::string name;
    int m = 0;                  // azimuthal order (the revolved writer multiplies by cos m theta)
    std::vector<double> values; // per node, in the output unit
};

struct ModeFields {
    std::vector<ModeField> point;
    std::vector<std::pair<std::string, std::vector<double>>> field;
};

/// The fields of every solved mode at the first `nodes` nodes of the space (all nodes, or the
/// mesh vertices), converted to `length` (Psi scales as 1/length, eta as 1/length^2).
ModeFields mode_fields(const fem::SloshProblem& p, double axial_acceleration,
                       const DisplayUnit& length, int nodes);

} // namespace slosh::verify
