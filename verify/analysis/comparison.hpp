#pragma once
// The FEM analog against the legacy methods, fill by fill: equivalent cylinder, published table,
// Bessel-series Ritz method (shared by slosh compare and slosh report).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "verify/analysis/sweep.hpp"

namespace slosh::verify {

struct Triple {
    double lambda = std::numeric_limits<double>::quiet_NaN();
    double mass = std::numeric_limits<double>::quiet_NaN(); // kg
    double xcg = std::numeric_limits<double>::quiet_NaN();  // m below the surface
};

/// Where a fill meets a printed row of the published table (fills between rows have row 0).
struct TableRowRef {
    int row = 0;         // 1-based data row of the table
    int source_line = 0; // line of the reference text the row was transcribed from
    /// The table's liquid volume at the row (m^3), and the change of the liquid volume that the
    /// table's own thinning tolerances allow there: the wall moved by the radius tolerance below
    /// the surface and the surface by the height tolerance, 2 pi dr int r dz + pi r(h)^2 dh.
    double volume = std::numeric_limits<double>::quiet_NaN();
    double volume_tolerance = std::numeric_limits<double>::quiet_NaN();
};

struct ComparisonRow {
    double h, volume, radius;
    Triple fem, fem_error, cylinder, table, ritz;
    double table_gnc = std::numeric_limits<double>::quiet_NaN();
    TableRowRef table_row;
};

/// Rows for sweep results (run with bessel_series = true); the table is the case's, if any.
std::vector<ComparisonRow> compare_fills(const TankCase& tank,
                                         const std::vector<FillResult>& results);

/// A named output column of the comparison (column_names.hpp: the unit is in the name).
struct ComparisonColumn {
    std::string name;
    std::function<double(const ComparisonRow&)> value;
};

/// The columns of `slosh compare --format csv|json` and the report's data/comparison.csv, in
/// the case's units (imperial for cases in in or ft, as the NSTS 08209 tables).
std::vector<ComparisonColumn> comparison_columns(const TankCase& tank);

/// The rows as CSV: a missing value (no table at that fill, no printed row) is an empty field.
std::string comparison_csv(const std::vector<ComparisonColumn>& columns,
                           const std::vector<ComparisonRow>& rows);

/// 100 (legacy - fem) / fem.
double percent(double legacy, double fem);

/// Fill ranges (in the unit L, named lu) where |diff| exceeds threshold, merged over consecutive
/// rows.
std::string exceedance_ranges(const std::vector<ComparisonRow>& rows,
                              const std::function<double(const ComparisonRow&)>& diff,
                              double threshold, double L, const std::string& lu);

/// Formats a number with `digits` significant digits, "-" when not finite.
std::string short_number(double v, int digits = 6);

} // namespace slosh::verify
