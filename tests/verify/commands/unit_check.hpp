#pragma once
// The strict unit checker of the command-line outputs (issue 13), one file for every test that
// checks units: every number of a text, CSV, JSON or VTK output carries a unit of the system
// asked for, or is a quantity this file declares unitless (a count, an index, an order m or n, a
// ratio or factor named as such). The lists below are the checker's own, written from the issue
// and the user guide ("Units", "Column names"), not read from the tool: a column the tool
// declares dimensionless but this file does not list still fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "verify/report/column_names.hpp"

namespace slosh::test::units {

// ---- text ----------------------------------------------------------------------------------

/// Unit tokens of text output in a system (and those of both: time, frequency, angle, percent,
/// memory).
inline std::set<std::string> text_units(const std::string& system) {
    std::set<std::string> u = {"Hz", "rad/s", "s", "ms", "rad", "%", "MiB"};
    if (system == "us")
        u.insert({"in", "ft", "ft^3", "slug", "lbf", "slug ft^2", "ft/s^2", "lb/ft^3", "1/in",
                  "slug in", "slug in^2", "lbf/in", "lbf in", "slug/in", "ft^2/s", "slug ft",
                  "lbf/ft", "lbf ft"});
    else
        u.insert({"m", "m^3", "kg", "N", "kg m^2", "m/s^2", "kg/m^3", "1/m", "kg m", "N/m", "N m",
                  "kg/m", "m^2/s"});
    return u;
}

// Words after a number that make it a count; words before a number that make it an index, an
// order or a named dimensionless quantity.
inline const std::set<std::string> counts_after = {
    "triangles", "unknowns", "segments",   "rows",     "left", "layers", "volume",
    "modes",     "nodes",    "elements",   "threads",  "runs", "thread", "fills",
    "table",     "slosh",    "recomputed", "readable", "of",   "times",  "functions"};
inline const std::set<std::string> index_before = {"mode",
                                                   "row",
                                                   "line",
                                                   "segment",
                                                   "layer",
                                                   "m",
                                                   "n",
                                                   "order",
                                                   "eq.",
                                                   "eqs.",
                                                   "P",
                                                   "modes",
                                                   "first",
                                                   "note",
                                                   "out-of-tolerance",
                                                   "volume-contour",
                                                   "NSTS"};
// ("/": a constant divisor in a formula, "T = qdot^T A qdot / 2").
inline const std::set<std::string> dimensionless_before = {"lambda", "h/R",    "difference",
                                                           "ratio",  "factor", "/"};
// Words joining the numbers of a list or a range that takes the unit after its last number
// ("1 / 5 / 10 %", "1.5 and 2.25 times", "from 151 to 251 in").
inline const std::set<std::string> list_joins = {"/", "and", "to", ".."};

inline const std::regex number_re(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");

inline bool is_number(const std::string& t) {
    return std::regex_match(t, number_re);
}

/// A table cell's value: a number, a range "a..b", or a number marked uncertain "164.16?".
inline bool is_value(const std::string& t) {
    if (is_number(t))
        return true;
    if (!t.empty() && t.back() == '?')
        return is_number(t.substr(0, t.size() - 1));
    const auto dots = t.find("..");
    return dots != std::string::npos && is_number(t.substr(0, dots)) &&
           is_number(t.substr(dots + 2));
}

inline std::string strip(std::string t) {
    while (!t.empty() && std::string("(,;:").find(t.front()) != std::string::npos)
        t.erase(0, 1);
    while (!t.empty() && std::string("),;:").find(t.back()) != std::string::npos)
        t.pop_back();
    return t;
}

inline std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> t;
    for (std::string w; in >> w;) {
        // A bracketed unit with a space ("[kg m^2]") is one token.
        if (w.front() == '[')
            for (std::string more; w.back() != ']' && in >> more;)
                w += " " + more;
        t.push_back(strip(w));
    }
    return t;
}

/// A bracketed column unit ([u], [1/u], [-] dimensionless, [a] relative to the free-surface
/// radius) is one of the system's.
inline bool column_unit_ok(const std::string& u, const std::set<std::string>& units) {
    return u == "-" || u == "a" || units.count(u) ||
           (u.rfind("1/", 0) == 0 && units.count(u.substr(2)));
}

// Header words of a numeric column without brackets: indices and counts.
inline const std::set<std::string> index_columns = {"m",     "n",         "P",       "mode",
                                                    "layer", "triangles", "unknowns"};

inline bool bracketed(const std::string& t) {
    return t.size() > 2 && t.front() == '[' && t.back() == ']';
}

/// The numeric columns of a table header: each bracketed unit ("kappa [1/m]": the words before
/// it name the column), each index or count column, each unit on its own ("%": a difference in
/// percent), and, under a block title "<quantity> [<unit>]", every other word (a method whose
/// values are in the block's unit). Fails on a unit of the other system.
inline int header_columns(const std::vector<std::string>& header, bool block,
                          const std::set<std::string>& units, const std::string& what) {
    int columns = 0;
    for (std::size_t k = 0; k < header.size(); ++k) {
        const std::string& h = header[k];
        if (bracketed(h)) {
            ++columns;
            const std::string u = h.substr(1, h.size() - 2);
            EXPECT_TRUE(column_unit_ok(u, units)) << what << ": column unit [" << u << "]";
            continue;
        }
        if (k + 1 < header.size() && bracketed(header[k + 1]))
            continue; // a word of the next column's name
        if (index_columns.count(h) || units.count(h) || block)
            ++columns;
    }
    return columns;
}

/// Fails on a number with no unit (or a unit of the other system); returns the numbers checked.
/// A number is followed by a unit of the system, or is a count or an index (the word says
/// which), or sits in a table row under a header that names each numeric column's unit in
/// brackets. `skip` matches lines quoted from a published table (table-order, its own units).
inline int check_text(const std::string& text, const std::string& system, const std::string& what,
                      const std::regex& skip = std::regex("^$a")) {
    const auto units = text_units(system);
    std::istringstream in(text);
    std::vector<std::string> header; // the last table header: column names with [unit]
    bool block = false;              // under a block title "<quantity> [<unit>]"
    bool unit_column = false;        // under a header with a "unit" column: the unit is in the row
    bool dimensionless = false;      // under a title that says "(dimensionless"
    int checked = 0;
    bool title = true;
    for (std::string line; std::getline(in, line);) {
        // The first line is the case's name and description, free text from the case file.
        if (std::exchange(title, false))
            continue;
        if (std::regex_search(line, skip))
            continue;
        const auto t = tokens(line);
        if (t.empty()) {
            header.clear(), block = unit_column = dimensionless = false;
            continue;
        }
        // "findings: baffle 14; decay 13;": counts of each kind of finding.
        if (line.rfind("findings:", 0) == 0) {
            for (const auto& w : t)
                checked += is_number(w);
            continue;
        }
        if (line.find("(dimensionless") != std::string::npos) {
            dimensionless = true;
            continue;
        }
        if (dimensionless) {
            for (const auto& w : t)
                checked += is_number(w);
            continue;
        }
        if (line.find('[') == std::string::npos && std::count(t.begin(), t.end(), "unit") == 1 &&
            std::none_of(t.begin(), t.end(), is_number)) {
            unit_column = true;
            continue;
        }
        if (unit_column) {
            // A row of a long table: its unit (one or two tokens) before its numbers.
            bool has_unit = false;
            for (std::size_t k = 0; k < t.size(); ++k)
                has_unit = has_unit || units.count(t[k]) ||
                           (k + 1 < t.size() && units.count(t[k] + " " + t[k + 1]));
            int numbers = 0;
            for (const auto& w : t)
                numbers += is_number(w);
            EXPECT_TRUE(has_unit || numbers == 0)
                << what << " (" << system << "): no unit of the system in the row: " << line;
            checked += numbers;
            continue;
        }
        if (t.size() == 2 && !is_number(t[0]) && bracketed(t[1])) {
            block = true;
            const std::string u = t[1].substr(1, t[1].size() - 2);
            EXPECT_TRUE(column_unit_ok(u, units)) << what << ": block unit [" << u << "]";
            continue;
        }
        int numbers = 0, missing = 0; // a missing value is printed "-"
        for (const auto& w : t)
            numbers += is_value(w), missing += w == "-";
        const bool row = numbers > 0 && static_cast<std::size_t>(numbers) * 2 >= t.size() &&
                         !header.empty() && line.find('[') == std::string::npos;
        if (row) {
            const int columns = header_columns(header, block, units, what + " (" + system + ")");
            EXPECT_EQ(numbers + missing, columns)
                << what << ": row '" << line << "' under a header with " << columns
                << " unit columns";
            checked += numbers;
            continue;
        }
        if (line.find('[') != std::string::npos)
            header = t;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (!is_number(t[i]))
                continue;
            ++checked;
            // A list "1 / 5 / 10 %" takes the unit after its last number.
            std::size_t last = i;
            while (last + 2 < t.size() && list_joins.count(t[last + 1]) && is_number(t[last + 2]))
                last += 2;
            const std::string next = last + 1 < t.size() ? t[last + 1] : "";
            const std::string two = last + 2 < t.size() ? next + " " + t[last + 2] : "";
            const std::string prev = i > 0 ? t[i - 1] : "";
            const bool ok =
                units.count(next) || units.count(two) || counts_after.count(next) ||
                index_before.count(prev) || dimensionless_before.count(prev) ||
                (prev == "=" && i > 1 &&
                 (index_before.count(t[i - 2]) || dimensionless_before.count(t[i - 2])));
            EXPECT_TRUE(ok) << what << " (" << system << "): '" << t[i]
                            << "' has no unit of the system in: " << line;
        }
    }
    return checked;
}

// ---- CSV and JSON columns, VTK array names -------------------------------------------------

/// Column-name unit suffixes of a system (the user guide's "Column names"), and those of both:
/// time, frequency, angular frequency, percent.
inline std::set<std::string> suffixes(const std::string& system) {
    std::set<std::string> u = {"hz", "percent", "s", "rad_per_s"};
    if (system == "us")
        u.insert({"in", "ft3", "slug", "slug_ft2", "slug_in", "lbf_per_ft", "ft_per_s2", "per_in",
                  "per_in2", "lb_per_ft3", "ft2_per_s", "lbf_per_g", "lbf_ft_per_g"});
    else
        u.insert({"m", "m3", "kg", "kg_m2", "kg_m", "n_per_m", "m_per_s2", "per_m", "per_m2",
                  "kg_per_m3", "m2_per_s", "n_per_g", "n_m_per_g"});
    return u;
}

/// Names of numeric columns or keys without a unit: counts, indices, orders m and n, frequency
/// factors lambda (NSTS 08209 3.3.1.2), normalised mode shapes, observed orders, and ratios,
/// shares, residuals and tolerances named as such.
inline const std::regex unitless(
    "^(m|n|mode|layer|line|order|element_order|triangles|unknowns|modes_kept|([a-z_]*_)?rows|"
    "nodes|elements|points|cells|segments)$|"
    "^([a-z_]*_)?(row|source_line)$|^(observed|theoretical)_order$|"
    "^([a-z_]*_)?lambda(_[a-z0-9]+)*$|^psi_m[0-9]+_n[0-9]+$|"
    "^(.*_)?(ratio|shares?|residual|tolerance)(_[a-z]+)*$");

/// Long formats: the value columns whose unit is the same row's `unit` column.
inline const std::regex row_unit_columns("^(coarse|medium|fine|richardson_error_of_fine|"
                                         "table_value|recomputed|difference|tolerance|fem|"
                                         "fem_error|report_method|value|"
                                         "(fem|report)_(cumulative|layer|moment_cumulative)|"
                                         "shape|mode_[0-9]+)$");

/// Fails on a numeric column that has neither a unit suffix of the system nor a place in the
/// unitless list, and on any name outside the tool's column scheme; a text column (a CSV's
/// kind, unit, reason) passes unless `numeric` (a JSON key holding a number). Returns the names
/// checked.
inline int check_names(const std::vector<std::string>& names, const std::string& system,
                       const std::string& what, bool numeric = false) {
    const auto allowed = suffixes(system);
    for (const auto& n : names) {
        const verify::ColumnUnit u = verify::column_unit(n);
        EXPECT_NE(u.kind, verify::ColumnKind::undeclared)
            << what << ": '" << n << "' is outside the column scheme";
        if (u.kind == verify::ColumnKind::undeclared ||
            (u.kind == verify::ColumnKind::text && !numeric))
            continue;
        if (std::regex_match(n, unitless) || std::regex_match(n, row_unit_columns))
            continue;
        EXPECT_EQ(u.kind, verify::ColumnKind::with_unit) << what << ": '" << n << "' has no unit";
        if (u.kind == verify::ColumnKind::with_unit)
            EXPECT_TRUE(allowed.count(u.unit))
                << what << ": '" << n << "' is in " << u.unit << ", not in " << system;
    }
    return static_cast<int>(names.size());
}

// Row and line numbers of a table (1 and up).
inline const std::regex index_columns_re("^([a-z_]*_)?(row|line|source_line)$");

inline std::vector<std::string> split_csv_line(const std::string& line) {
    std::vector<std::string> v;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
        if (c == '"')
            quoted = !quoted;
        else if (c == ',' && !quoted)
            v.push_back(std::exchange(cell, {}));
        else
            cell += c;
    }
    v.push_back(cell);
    return v;
}

/// A CSV's columns: the header by check_names, then every numeric cell's column is a declared
/// numeric one (a number under a text column fails); a long format's `unit` cells are units of
/// the system unless `table_units` (table-order outputs keep the table's units).
inline int check_csv(const std::string& csv, const std::string& system, const std::string& what,
                     bool table_units = false) {
    std::istringstream in(csv);
    std::string line;
    if (!std::getline(in, line)) {
        ADD_FAILURE() << what << ": empty CSV";
        return 0;
    }
    const auto names = split_csv_line(line);
    int checked = check_names(names, system, what);
    const auto units = text_units(system);
    for (int row = 2; std::getline(in, line); ++row) {
        const auto cells = split_csv_line(line);
        EXPECT_EQ(cells.size(), names.size()) << what << " line " << row;
        for (std::size_t k = 0; k < cells.size() && k < names.size(); ++k) {
            const bool unit_column = names[k] == "unit" || names[k].ends_with("_unit");
            // "1" and "-": dimensionless.
            if (unit_column && !table_units && !cells[k].empty() && cells[k] != "1" &&
                cells[k] != "-")
                EXPECT_TRUE(
                    units.count(cells[k]) ||
                    units.count(cells[k].substr(0, 2) == "1/" ? cells[k].substr(2) : cells[k]))
                    << what << " line " << row << ": unit '" << cells[k] << "' in " << system;
            if (unit_column || !is_number(cells[k]))
                continue;
            // Table rows and lines count from 1: a table-wide finding leaves them empty.
            EXPECT_FALSE(std::regex_match(names[k], index_columns_re) && std::stod(cells[k]) == 0)
                << what << " line " << row << ": " << names[k] << " 0 (a missing value is empty)";
            ++checked;
            EXPECT_NE(verify::column_unit(names[k]).kind, verify::ColumnKind::text)
                << what << " line " << row << ": number " << cells[k] << " in text column "
                << names[k];
        }
    }
    return checked;
}

/// Every key of a JSON document whose value is a number (or an array of numbers) by
/// check_names; a string "<number> <unit>" has a unit of the system. Keys in `free` hold text
/// as the user gave it (a fill "300 in") and are not checked. Returns the values checked.
inline int check_json(const nlohmann::json& j, const std::string& system, const std::string& what,
                      const std::set<std::string>& free = {"fill", "fill_given"}) {
    int checked = 0;
    const auto units = text_units(system);
    if (j.is_array()) {
        for (const auto& e : j)
            if (e.is_structured())
                checked += check_json(e, system, what, free);
        return checked;
    }
    if (!j.is_object())
        return 0;
    for (const auto& [key, v] : j.items()) {
        const bool numbers = v.is_number() || (v.is_array() && !v.empty() &&
                                               std::all_of(v.begin(), v.end(), [](const auto& e) {
                                                   return e.is_number() || e.is_null();
                                               }));
        if (numbers) {
            checked += check_names({key}, system, what + ": key", /*numeric=*/true);
            if (std::regex_match(key, row_unit_columns) && j.contains("unit") &&
                j.at("unit").is_string() && j.at("unit") != "1")
                EXPECT_TRUE(units.count(j.at("unit").get<std::string>()))
                    << what << ": " << key << " in " << j.at("unit") << ", not in " << system;
        } else if (v.is_string() && !free.count(key)) {
            const auto t = tokens(v.get<std::string>());
            if (t.size() == 2 && is_number(t[0])) {
                ++checked;
                EXPECT_TRUE(units.count(t[1])) << what << ": " << key << " = " << v;
            }
        } else if (v.is_structured()) {
            checked += check_json(v, system, what + "." + key, free);
        }
    }
    return checked;
}

/// The array names of a .vtu file (its XML header is text in either encoding).
inline std::vector<std::string> vtu_array_names(const std::string& vtu) {
    std::vector<std::string> names;
    const std::regex name_re("<DataArray[^>]* Name=\"([^\"]+)\"");
    const std::string head = vtu.substr(0, vtu.find("<AppendedData"));
    for (auto it = std::sregex_iterator(head.begin(), head.end(), name_re);
         it != std::sregex_iterator(); ++it)
        names.push_back((*it)[1]);
    return names;
}

} // namespace slosh::test::units
