#pragma once
// The damping section of a case's report: the NSTS 08209 damping table the case names beside
// the damping slosh computes with the ring baffles that table implies (docs/theory.md,
// "Damping tables"): inferred heights from the table's rises, inferred widths from the size of
// each rise by Miles's relation, all labelled as inferred.
#include <string>

#include "fem/slosh_problem.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct ReportSection {
    std::string html, markdown; // empty when the case names no damping table
};

/// The section for `tank` (its `damping_table`), solving the first lateral mode with `settings`
/// at every readable height of the table inside the tank.
ReportSection damping_section(const TankCase& tank, const fem::ProblemSettings& settings);

} // namespace slosh::verify
