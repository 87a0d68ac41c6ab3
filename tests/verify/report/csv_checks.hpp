#pragma once
// Strict reading of a CSV the tool wrote: RFC 4180 rows of equal length (verify::read_csv),
// every column name declared (verify/tables/column_names.hpp) and given once (a reader keys
// columns by name: pandas renames a repeated one), every numeric field a finite number or empty.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "verify/tables/column_names.hpp"
#include "verify/tables/csv_table.hpp"

namespace slosh::test {

inline bool finite_number(const std::string& s) {
    try {
        std::size_t pos = 0;
        const double v = std::stod(s, &pos);
        return pos == s.size() && std::isfinite(v);
    } catch (const std::exception&) {
        return false;
    }
}

inline void expect_strict_csv(const std::string& path) {
    verify::CsvTable t;
    ASSERT_NO_THROW(t = verify::read_csv(path)) << path;
    ASSERT_FALSE(t.header.empty()) << path;
    for (std::size_t k = 0; k < t.header.size(); ++k)
        for (std::size_t j = 0; j < k; ++j)
            EXPECT_NE(t.header[j], t.header[k])
                << path << ": column '" << t.header[k] << "' is named twice (columns " << j + 1
                << " and " << k + 1 << ")";
    for (std::size_t k = 0; k < t.header.size(); ++k) {
        const auto u = verify::column_unit(t.header[k]);
        EXPECT_NE(u.kind, verify::ColumnKind::undeclared)
            << path << ": column '" << t.header[k] << "' has no unit";
        if (u.kind == verify::ColumnKind::text)
            continue;
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            const std::string& f = t.rows[i][k];
            EXPECT_TRUE(f.empty() || finite_number(f)) << path << ":" << t.lines[i] << ": column "
                                                       << t.header[k] << " holds '" << f << "'";
        }
    }
}

} // namespace slosh::test
