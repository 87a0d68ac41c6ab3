#pragma once
// Validation of a slosh parameter table: every row recomputed from its own volume and radius
// with the equivalent-cylinder model, compared with the NSTS 08209 thinning tolerances, and
// every finding explained.
#include <string>
#include <vector>

#include "verify/tables/csv_table.hpp"

namespace slosh::verify {

struct Finding {
    std::string kind;    // garbled, unreadable, non-monotone, out-of-tolerance, systematic,
                         // volume-contour, note
    int row = 0;         // 0 for table-wide findings
    int line = 0;        // line of the CSV file
    std::string column;
    double table_value = 0, recomputed = 0, difference = 0, tolerance = 0;
    std::string reason;
};

struct TableCheck {
    std::string table, title;
    double density = 0;           // lb/ft^3 printed
    double implied_density = 0;   // from a systematic slosh-mass factor, or the printed one
    int rows = 0, checked = 0;
    std::vector<Finding> findings;
    int count(const std::string& kind) const;
};

struct Tolerances {
    double radius = 0.2, height = 0.1, lambda = 0.001, slosh_mass = 2.0, xcg = 0.1; // NSTS 08209 3.3.1.2
};

/// Checks a slosh table; its `.meta.toml` beside it gives the density and the propellant
/// (LO2 or LH2, which sets the slosh-mass tolerance).
TableCheck check_table(const std::string& csv_path);

} // namespace slosh::verify
