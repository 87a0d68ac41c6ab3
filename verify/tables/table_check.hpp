#pragma once
// Validation of a slosh parameter table: every row recomputed from its own volume and radius
// with the equivalent-cylinder model, compared with the NSTS 08209 thinning tolerances, and
// every finding explained.
#include <limits>
#include <string>
#include <vector>

#include "verify/tables/csv_table.hpp"

namespace slosh::verify {

struct Finding {
    std::string kind;    // garbled, unreadable, non-monotone, out-of-tolerance, systematic,
                         // volume-contour, note
    int row = 0;         // 0 for table-wide findings
    int line = 0;        // line of the CSV file (0 for table-wide findings)
    std::string column;
    /// NaN where the finding has no such number (written as an empty field).
    double table_value = std::numeric_limits<double>::quiet_NaN(), recomputed = table_value,
           difference = table_value, tolerance = table_value;
    std::string reason;
};

/// The unit of a finding's table_value, recomputed, difference and tolerance: that of its
/// column ("1": dimensionless; the systematic slosh-mass factor is a ratio).
std::string finding_unit(const Finding& f);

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

/// The tolerances of the table at csv_path: the slosh-mass tolerance is the propellant's (LO2 or
/// LH2, from the file name, as the tables/ files are named).
Tolerances table_tolerances(const std::string& csv_path);

/// Checks a slosh table; its `.meta.toml` beside it gives the density and the propellant
/// (LO2 or LH2, which sets the slosh-mass tolerance).
TableCheck check_table(const std::string& csv_path);

/// The findings as CSV (slosh check-table --format csv, the report's data/table_findings.csv):
/// numbers a finding does not have, and the row and line of table-wide findings, are empty.
std::string findings_csv(const TableCheck& c);

} // namespace slosh::verify
