#pragma once
// Fill levels from the command line: a list, a range, the rows of the case's table, or the
// case's own list.
#include <string>
#include <vector>

#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct FillChoice {
    std::string fills; // "10 in,20 in", or volumes, masses, percents: "50 %,1000 ft^3"
    std::string range; // "10 in:500 in:10 in", all three of one quantity
    bool table_rows = false;
    bool case_default = false; // allow the case's [fill] heights when nothing is given
};

/// Fill heights in metres (fills given as volume, mass or percent solved for their height);
/// throws InputError naming the option for empty or malformed input.
std::vector<double> select_fills(const TankCase& tank, const FillChoice& c);

/// One fill level given as a height, liquid volume, liquid mass or percent of capacity: its
/// height in metres. `field` names the option in error messages.
double select_fill(const TankCase& tank, const std::string& text, const std::string& field);

} // namespace slosh::verify
