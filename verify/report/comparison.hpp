#pragma once
// The FEM analog against the legacy methods, fill by fill: equivalent cylinder, published table,
// Bessel-series Ritz method (shared by slosh compare and slosh report).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "verify/report/sweep.hpp"

namespace slosh::verify {

struct Triple {
    double lambda = std::numeric_limits<double>::quiet_NaN();
    double mass = std::numeric_limits<double>::quiet_NaN(); // kg
    double xcg = std::numeric_limits<double>::quiet_NaN();  // m below the surface
};

struct ComparisonRow {
    double h, volume, radius;
    Triple fem, fem_error, cylinder, table, ritz;
    double table_gnc = std::numeric_limits<double>::quiet_NaN();
};

/// Rows for sweep results (run with bessel_series = true); the table is the case's, if any.
std::vector<ComparisonRow> compare_fills(const TankCase& tank, const std::vector<FillResult>& results);

/// 100 (legacy - fem) / fem.
double percent(double legacy, double fem);

/// Fill ranges (in the unit L, named lu) where |diff| exceeds threshold, merged over consecutive rows.
std::string exceedance_ranges(const std::vector<ComparisonRow>& rows,
                              const std::function<double(const ComparisonRow&)>& diff, double threshold, double L,
                              const std::string& lu);

/// Formats a number with `digits` significant digits, "-" when not finite.
std::string short_number(double v, int digits = 6);

} // namespace slosh::verify
