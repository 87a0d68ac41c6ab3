#pragma once
// One naming scheme for every CSV/JSON column the tool writes (sweep, compare, check-table and
// the report's data/): a quantity's name ends with its unit (surface_height_in, slosh_mass_slug,
// frequency_1_hz, ..._diff_percent), or it is dimensionless by declaration here (the frequency
// factors lambda..., normalised mode shapes psi_m<m>_n<n>, observed orders, counts), or text. A
// missing value is an empty field (null in JSON), never a number.
#include <string>
#include <vector>

namespace slosh::verify {

enum class ColumnKind {
    with_unit,     // the name ends with a unit suffix
    dimensionless, // declared dimensionless (or a count)
    row_unit,      // long format: the unit is in the same row's "unit" column
    text,
    undeclared,
};

struct ColumnUnit {
    ColumnKind kind;
    std::string unit; // the suffix for with_unit, "1" for dimensionless, empty otherwise
};

/// The declared unit of a column name.
ColumnUnit column_unit(const std::string& name);

/// The CSV header line (with its newline) for these names; throws std::logic_error naming a
/// column that follows none of the rules or that is named twice, so that no writer can leave
/// the scheme.
std::string csv_header(const std::vector<std::string>& names);

} // namespace slosh::verify
