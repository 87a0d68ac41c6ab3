#pragma once
// What a reviewer must know about each compared fill before reading its numbers: the region of
// the tank, whether the meshed liquid is the table's (volume), and whether the table's rows
// determine the wall where the FEM value depends on it (the contact-line slope).
#include <string>
#include <vector>

#include "verify/analysis/comparison.hpp"
#include "verify/analysis/tank_regions.hpp"

namespace slosh::verify {

/// A row is a geometry artefact where the tabulated wall turns by more than this between the
/// two intervals that meet at it: twice the largest turn elsewhere in the LWT LO2 table (6.5
/// degrees at the aft-dome/barrel junction, 119 in). The first-mode frequency follows the wall's
/// slope at the contact line, and across such a turn that slope is the interpolation's choice,
/// not the table's: at 589 and 590 in (turns of 15 and 29 degrees, slopes -0.75, -1.28 and
/// -6.29 in/in in the rows 588-591.1 in) the FEM lambda goes backwards, then jumps.
inline constexpr double wall_turn_limit_deg = 13.0;

struct RowAssessment {
    TankRegion region = TankRegion::barrel;
    /// |table volume - meshed volume| beyond the volume the table's tolerances allow there.
    bool volume_differs = false;
    /// Why the row is a geometry artefact; empty when it is not.
    std::string geometry_artefact;
    /// Left out of the headline numbers: a geometry artefact. (A different volume is marked, not
    /// left out: the wall is the table's own radius column.)
    bool flagged() const { return !geometry_artefact.empty(); }
};

/// One assessment per row. The geometry test needs a wall read from a table (tank.table_walls);
/// without one no row is a geometry artefact.
std::vector<RowAssessment> assess_rows(const TankCase& tank, const TankRegions& regions,
                                       const std::vector<ComparisonRow>& rows);

} // namespace slosh::verify
