#pragma once
// Fill levels from the command line: a list, a range, the rows of the case's table, or the
// case's own list.
#include <string>
#include <vector>

#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

struct FillChoice {
    std::string fills;      // "10 in,20 in"
    std::string range;      // "10 in:500 in:10 in"
    bool table_rows = false;
    bool case_default = false; // allow the case's [fill] heights when nothing is given
};

/// Fill heights in metres; throws InputError naming the option for empty or malformed input.
std::vector<double> select_fills(const TankCase& tank, const FillChoice& c);

} // namespace slosh::verify
