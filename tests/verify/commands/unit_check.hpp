#pragma once
// The strict unit checker of the command-line outputs (issue 13), one file for every test that
// checks units: every number of a text, CSV, JSON or VTK output carries a unit of the system
// asked for, or is a quantity this file declares unitless (a count, an index, an order m or n, a
// ratio or factor named as such). The lists below are the checker's own, written from the issue
// and the user guide ("Units", "Column names"), not read from the tool: a column the tool
// declares dimensionless but this file does not list still fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "verify/tables/column_names.hpp"

namespace slosh::test::units {

// ---- text ----------------------------------------------------------------------------------

/// Unit tokens of text output in a system (and those of both: time, frequency, angle, percent,
/// memory).
inline std::set<std::string> text_units(const std::string& system) {
    // (g0: standard gravity, an acceleration unit of both systems; degrees: an angle.)
    std::set<std::string> u = {"Hz", "rad/s", "s", "ms", "rad", "%", "MiB", "g0", "degrees"};
    if (system == "us")
        u.insert({"in", "ft", "ft^3", "slug", "lbf", "slug ft^2", "ft/s^2", "lb/ft^3", "1/in",
                  "slug in", "slug in^2", "lbf/in", "lbf in", "slug/in", "ft^2/s", "lbf/ft",
                  "in/in"});
    else
        u.insert({"m", "m^3", "kg", "N", "kg m^2", "m/s^2", "kg/m^3", "1/m", "kg m", "N/m", "N m",
                  "kg/m", "m^2/s", "m/m"});
    return u;
}

// Words after a number that make it a count; words before a number that make it an index, an
// order or a named dimensionless quantity.
inline const std::set<std::string> counts_after = {
    "triangles", "unknowns", "segments", "rows", "left", "layers", "volume", "modes", "nodes",
    "elements", "threads", "runs", "thread", "fills", "table", "slosh", "recomputed", "readable",
    "of", "times", "functions", "unreadable", "relative", "pi",
    // singular counts ("1 row", "1 mode") and the vehicle report's ("5 of 8 frequencies")
    "row", "mode", "frequencies", "tanks", "beams", "spring",
    "bending"}; // ("2 pi r dz": a constant factor of a formula)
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
                                                   "NSTS",
                                                   "section",
                                                   "sections"};
// ("/": a constant divisor in a formula, "T = qdot^T A qdot / 2"; "|Psi|": a mode shape
// scaled to max |Psi| = 1.)
inline const std::set<std::string> dimensionless_before = {"lambda", "h/R", "difference", "ratio",
                                                           "factor", "/",   "|Psi|"};
// Words joining the numbers of a list or a range that takes the unit after its last number
// ("1 / 5 / 10 %", "1.5 and 2.25 times", "from 151 to 251 in", "42.41 against 52.33 slug").
// Numbers side by side are a list too: their commas are stripped ("569, 1167, 1842 unknowns").
// "0.3346 ± 0.0000046 Hz": a value and its error bar share the unit after the bar.
inline const std::set<std::string> list_joins = {"/",       "and",    "to", "..",
                                                 "against", "\u00b1", "+/-"};

// Numbers of running text carry thousands separators ("15,060 lbf").
inline const std::regex
    number_re(R"(^[-+]?(\d{1,3}(,\d{3})+(\.\d*)?|\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");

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

// Markdown emphasis and code marks ("*...*", "`...`") and a sentence's full stop ("in.") are
// punctuation too; "eq." keeps its stop (an index word), a range ".." its dots.
inline std::string strip(std::string t) {
    while (!t.empty() && std::string("(,;:*`").find(t.front()) != std::string::npos)
        t.erase(0, 1);
    while (!t.empty() && (std::string("),;:*`").find(t.back()) != std::string::npos ||
                          (t.back() == '.' && !index_before.count(t) &&
                           (t.size() < 2 || t[t.size() - 2] != '.'))))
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

/// Whether the number t[i] of running text has its unit: a unit of the system after it (after
/// the last number of a list "1 / 5 / 10 %"), a count word after it, or an index or
/// dimensionless word before it ("mode 2", "lambda = 1.3").
inline bool number_has_unit(const std::vector<std::string>& t, std::size_t i,
                            const std::set<std::string>& units) {
    std::size_t last = i, first = i;
    for (;;) {
        if (last + 1 < t.size() && is_number(t[last + 1]))
            last += 1;
        else if (last + 2 < t.size() && list_joins.count(t[last + 1]) && is_number(t[last + 2]))
            last += 2;
        else
            break;
    }
    for (;;) {
        if (first >= 1 && is_number(t[first - 1]))
            first -= 1;
        else if (first >= 2 && list_joins.count(t[first - 1]) && is_number(t[first - 2]))
            first -= 2;
        else
            break;
    }
    const std::string next = last + 1 < t.size() ? t[last + 1] : "";
    const std::string two = last + 2 < t.size() ? next + " " + t[last + 2] : "";
    const std::string prev = first > 0 ? t[first - 1] : "";
    const std::string before = first > 1 ? t[first - 2] : "";
    // A heading's number ("## 5. Values") and the element orders "p - 1", "p + 1".
    const bool heading = !prev.empty() && prev.front() == '#';
    const bool element_order = (prev == "-" || prev == "+") && before == "p";
    // The zero of an equation ("(omega^2 A - B) x = 0") is zero in any unit.
    const bool zero_side = prev == "=" && first == last && std::stod(t[first]) == 0;
    return units.count(next) || units.count(two) || counts_after.count(next) ||
           index_before.count(prev) || dimensionless_before.count(prev) || heading ||
           element_order || zero_side ||
           (prev == "=" && (index_before.count(before) || dimensionless_before.count(before)));
}

/// Every number of the words `t` (of `line`) by number_has_unit; returns the numbers checked.
inline int check_words(const std::vector<std::string>& t, const std::set<std::string>& units,
                       const std::string& what, const std::string& line) {
    int checked = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!is_number(t[i]))
            continue;
        ++checked;
        EXPECT_TRUE(number_has_unit(t, i, units))
            << what << ": '" << t[i] << "' has no unit of the system in: " << line;
    }
    return checked;
}

// ---- Markdown tables (report.md; report.html's tables through html_text) ----

/// Header names of table columns whose numbers are dimensionless by name: indices, counts,
/// orders of convergence, and relative differences named as such.
inline const std::set<std::string> unitless_headers = {"row",
                                                       "source line",
                                                       "m",
                                                       "n",
                                                       "mode",
                                                       "layer",
                                                       "triangles",
                                                       "unknowns",
                                                       "observed order",
                                                       "theoretical order",
                                                       "relative",
                                                       "inferred baffle"};

/// A column of a markdown table as its header names it: a bracketed unit ("h [in]"; a number
/// in parentheses in its cells takes the unit in parentheses after the bracket, "diff [slug]
/// (%)"), a unit column ("unit": the row's other numbers take that row's unit), a dimensionless
/// name (unitless_headers), or text (a number there needs its own unit after it, as in running
/// text).
struct MdColumn {
    enum Kind { text, with_unit, unitless, unit_column } kind = text;
    std::string name, paren_unit;
};

inline std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// The cells of a markdown table line "| a | b |".
inline std::vector<std::string> md_cells(const std::string& line) {
    std::string l = trim(line);
    if (!l.empty() && l.front() == '|')
        l.erase(0, 1);
    if (!l.empty() && l.back() == '|')
        l.pop_back();
    std::vector<std::string> cells;
    std::istringstream in(l);
    for (std::string c; std::getline(in, c, '|');)
        cells.push_back(trim(c));
    return cells;
}

inline bool md_separator(const std::vector<std::string>& cells) {
    return std::all_of(cells.begin(), cells.end(), [](const std::string& c) {
        return !c.empty() && c.find_first_not_of("-:") == std::string::npos;
    });
}

/// A header cell's column; fails on a bracketed or parenthesised unit of the other system.
/// Numbers in the header itself ("pass (tol. 2 slug)") are checked as running text by the
/// caller.
inline MdColumn md_column(const std::string& header, const std::set<std::string>& units,
                          const std::string& what) {
    MdColumn c;
    c.name = header;
    const auto open = header.find('['), close = header.find(']');
    if (open != std::string::npos && close != std::string::npos && close > open) {
        c.kind = MdColumn::with_unit;
        const std::string u = header.substr(open + 1, close - open - 1);
        EXPECT_TRUE(column_unit_ok(u, units))
            << what << ": column '" << header << "': unit [" << u << "]";
    } else if (header == "unit") {
        c.kind = MdColumn::unit_column;
    } else if (unitless_headers.count(header)) {
        c.kind = MdColumn::unitless;
    }
    const auto from = close == std::string::npos ? 0 : close;
    const auto po = header.find('(', from), pc = header.find(')', from);
    if (po != std::string::npos && pc != std::string::npos && pc > po) {
        const std::string u = header.substr(po + 1, pc - po - 1);
        if (column_unit_ok(u, units))
            c.paren_unit = u;
    }
    return c;
}

/// A data row of a markdown table under `columns`: every number takes its unit from its
/// column (or from the row's unit cell, or its parenthesised unit); a number under a header
/// without a unit fails unless a unit of the system follows it in its cell. A missing value is
/// "-". Returns the numbers checked.
inline int check_md_row(const std::vector<MdColumn>& columns, const std::vector<std::string>& cells,
                        const std::set<std::string>& units, const std::string& what,
                        const std::string& line) {
    EXPECT_EQ(cells.size(), columns.size())
        << what << ": row with " << cells.size() << " cells under " << columns.size()
        << " columns: " << line;
    std::string row_unit;
    for (std::size_t k = 0; k < cells.size() && k < columns.size(); ++k)
        if (columns[k].kind == MdColumn::unit_column)
            row_unit = cells[k];
    int checked = 0;
    for (std::size_t k = 0; k < cells.size() && k < columns.size(); ++k) {
        const MdColumn& c = columns[k];
        std::istringstream in(cells[k]);
        std::vector<std::string> raw, t;
        for (std::string w; in >> w;)
            raw.push_back(w), t.push_back(strip(w));
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (!is_value(t[i]) || c.kind == MdColumn::unit_column)
                continue;
            ++checked;
            const bool paren = raw[i].front() == '(';
            bool ok = false;
            if (paren && !c.paren_unit.empty())
                ok = true;
            else if (c.kind == MdColumn::with_unit || c.kind == MdColumn::unitless)
                ok = !paren || c.kind == MdColumn::unitless;
            else if (c.kind == MdColumn::unit_column)
                ok = true;
            else
                ok = is_number(t[i]) && number_has_unit(t, i, units);
            if (!ok && !row_unit.empty() && !paren)
                ok = row_unit == "-" || row_unit == "1" || column_unit_ok(row_unit, units);
            EXPECT_TRUE(ok) << what << ": '" << t[i] << "' in column '" << c.name
                            << "' has no unit of the system (header or row unit '" << row_unit
                            << "'): " << line;
        }
    }
    return checked;
}

/// The text of an HTML document as check_text reads it: tags dropped, entities decoded, each
/// table row a markdown row ("| a | b |", a separator after a row of <th>), paragraphs and
/// blocks on lines of their own. <pre> blocks (the case file and the table's provenance quoted
/// as given), <head>, <script> and <style> are left out.
inline std::string html_text(const std::string& html) {
    static const std::set<std::string> skipped = {"pre", "head", "script", "style"};
    static const std::set<std::string> blocks = {"p",   "li",     "ul",         "ol",  "br",
                                                 "div", "figure", "figcaption", "body"};
    std::string out;
    // A new line, and a blank line (the end of a markdown table), each at most once.
    auto line = [&] {
        if (!out.empty() && out.back() != '\n')
            out += '\n';
    };
    auto blank = [&] {
        line();
        if (out.size() < 2 || out.compare(out.size() - 2, 2, "\n\n") != 0)
            out += '\n';
    };
    bool header_row = false;
    for (std::size_t i = 0; i < html.size();) {
        if (html[i] == '<') {
            const auto close = html.find('>', i);
            if (close == std::string::npos)
                break;
            std::string tag = html.substr(i + 1, close - i - 1);
            const bool end = !tag.empty() && tag.front() == '/';
            if (end)
                tag.erase(0, 1);
            const std::string name = tag.substr(0, tag.find_first_of(" \t/"));
            i = close + 1;
            if (!end && skipped.count(name)) {
                const auto e = html.find("</" + name, i);
                i = e == std::string::npos ? html.size() : html.find('>', e) + 1;
                line();
            } else if (name == "table") {
                blank();
            } else if (name == "tr") {
                line();
                if (!end)
                    out += "| ";
                else if (std::exchange(header_row, false))
                    out += "| --- |\n";
            } else if (name == "th" || name == "td") {
                if (end)
                    out += " | ";
                else if (name == "th")
                    header_row = true;
            } else if (name.size() == 2 && name.front() == 'h' && std::isdigit(name[1])) {
                line(); // a heading, as in markdown ("## 5. Values")
                if (!end)
                    out += "## ";
            } else if (blocks.count(name)) {
                line();
            }
            continue;
        }
        if (html[i] == '&') {
            bool done = false;
            for (const auto& [entity, text] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                               {"&gt;", ">"},
                                               {"&amp;", "&"},
                                               {"&plusmn;", "+/-"},
                                               {"&nbsp;", " "}})
                if (html.compare(i, entity.size(), entity) == 0) {
                    out += text, i += entity.size(), done = true;
                    break;
                }
            if (done)
                continue;
        }
        // Line breaks of the source are spaces (HTML's); lines come from the blocks.
        const char c = html[i++] == '\n' ? ' ' : html[i - 1];
        if (c != ' ' || (!out.empty() && out.back() != '\n'))
            out += c;
    }
    return out;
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
    std::vector<MdColumn> md; // the columns of the markdown table being read
    bool fenced = false;      // inside a fenced block (a file quoted as given)
    for (std::string line; std::getline(in, line);) {
        // The first line is the case's name and description, free text from the case file.
        if (std::exchange(title, false))
            continue;
        if (line.rfind("```", 0) == 0) {
            fenced = !fenced;
            continue;
        }
        if (fenced || std::regex_search(line, skip))
            continue;
        if (const std::string l = trim(line); !l.empty() && l.front() == '|') {
            const auto cells = md_cells(l);
            const std::string w = what + " (" + system + ")";
            if (md.empty()) {
                for (const auto& c : cells) {
                    md.push_back(md_column(c, units, w));
                    checked += check_words(tokens(c), units, w, line);
                }
            } else if (!md_separator(cells)) {
                checked += check_md_row(md, cells, units, w, line);
            }
            continue;
        }
        md.clear();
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
        checked += check_words(t, units, what + " (" + system + ")", line);
    }
    return checked;
}

// ---- gnuplot figure scripts ----

/// A gnuplot script's axis labels (`set xlabel '...'`, ylabel, x2label, y2label, zlabel,
/// cblabel): every one names its unit in brackets, a unit of the system or [-] (an explicitly
/// dimensionless quantity: every axis of the report's figures is numeric). Legend titles
/// (`title '...'`) are running text: a number there needs its unit or index word. Returns the
/// labels checked.
inline int check_gnuplot(const std::string& script, const std::string& system,
                         const std::string& what) {
    const auto units = text_units(system);
    const std::regex label_re(R"(set\s+(x|y|x2|y2|z|cb)label\s+'([^']*)')");
    const std::regex title_re(R"(title\s+'([^']*)')");
    int checked = 0;
    for (auto it = std::sregex_iterator(script.begin(), script.end(), label_re);
         it != std::sregex_iterator(); ++it, ++checked) {
        const std::string label = (*it)[2];
        const auto open = label.rfind('['), close = label.rfind(']');
        const bool has = open != std::string::npos && close != std::string::npos && close > open;
        EXPECT_TRUE(has && column_unit_ok(label.substr(open + 1, close - open - 1), units))
            << what << " (" << system << "): axis label without a unit of the system: '" << label
            << "'";
    }
    for (auto it = std::sregex_iterator(script.begin(), script.end(), title_re);
         it != std::sregex_iterator(); ++it) {
        const std::string title = (*it)[1];
        check_words(tokens(title), units, what + " (" + system + ") legend", title);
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
                                         "fem_error|fem_tank_relative|report_method|value|"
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
