// Section 5 of the report: every compared fill against the table's own tolerances, in the
// documents and in data/table_rows.csv.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "verify/cases/units.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

// The table's tolerances (NSTS 08209 3.3.1.2: slug and in) in report units.
double Report::mass_tolerance() const {
    return m_tol.slosh_mass * slug_kg / m_u.M;
}

double Report::xcg_tolerance() const {
    return m_tol.xcg * inch_m / m_u.L;
}

std::vector<TableColumnSpec> Report::table_columns() const {
    const double L = m_u.L, M = m_u.M;
    return {{"lambda_fcs", "FCS lambda", "", 1.0, m_tol.lambda,
             [](const ComparisonRow& r) { return r.table.lambda; },
             [](const ComparisonRow& r) { return r.fem.lambda; },
             [](const ComparisonRow& r) { return r.fem_error.lambda; }},
            {"lambda_gnc", "GN&C lambda", "", 1.0, m_tol.lambda,
             [](const ComparisonRow& r) { return r.table_gnc; },
             [](const ComparisonRow& r) { return r.fem.lambda; },
             [](const ComparisonRow& r) { return r.fem_error.lambda; }},
            {"slosh_mass", "slosh mass", m_u.m, M, mass_tolerance(),
             [](const ComparisonRow& r) { return r.table.mass; },
             [](const ComparisonRow& r) { return r.fem.mass; },
             [](const ComparisonRow& r) { return r.fem_error.mass; }, slug_kg},
            {"slosh_xcg_from_surface", "slosh XCG (depth below the surface)", m_u.l, L,
             xcg_tolerance(), [](const ComparisonRow& r) { return r.table.xcg; },
             [](const ComparisonRow& r) { return r.fem.xcg; },
             [](const ComparisonRow& r) { return r.fem_error.xcg; }, inch_m}};
}

// Within the table's tolerance: |table - FEM| <= tolerance + the FEM's discretisation error.
bool Report::passes(const TableColumnSpec& c, const ComparisonRow& r) {
    return std::abs(c.table(r) - c.fem(r)) / c.scale <= c.tolerance + c.error(r) / c.scale;
}

// The decimals the table publishes a column with (the most of any of its rows), in report units.
std::size_t Report::table_decimals(const TableColumnSpec& c) const {
    std::size_t d = 0;
    for (const auto& r : m_rows)
        if (const double t = c.table(r); std::isfinite(t))
            d = std::max(d, published_decimals(t / c.table_unit));
    return decimals_in(d, c.table_unit, c.scale);
}

// A value of the table's column (or a difference from it) in report units `v`, with the
// table's own decimals.
std::string Report::table_value(const TableColumnSpec& c, double v) const {
    return at_decimals(v, table_decimals(c));
}

bool Report::has_table_values() const {
    return std::any_of(m_rows.begin(), m_rows.end(),
                       [](const ComparisonRow& r) { return std::isfinite(r.table.lambda); });
}

std::string Report::flag_text(std::size_t k) const {
    std::string f;
    if (m_assess[k].volume_differs)
        f = "volume";
    if (!m_assess[k].geometry_artefact.empty())
        f += std::string(f.empty() ? "" : "+") + "geometry";
    return f;
}

void Report::write_row_data() {
    const std::string L = m_u.l, V = m_u.imperial ? "ft3" : "m3";
    const double Vs = m_u.V;
    std::vector<std::string> names = {"table_row",
                                      "table_source_line",
                                      "surface_height_" + L,
                                      "region",
                                      "flag",
                                      "table_fluid_volume_" + V,
                                      "fluid_volume_" + V,
                                      "fluid_volume_diff_" + V,
                                      "table_fluid_volume_tolerance_" + V};
    const auto cols = table_columns();
    // The table's two lambda columns (FCS, GN&C) are compared with the one FEM lambda: its value
    // and error columns are written once, in the first group.
    std::vector<bool> with_fem;
    for (const auto& c : cols) {
        const std::string u =
            c.unit.empty() ? "" : "_" + (c.unit == "slug ft^2" ? std::string("slug_ft2") : c.unit);
        const std::string fem = c.key.starts_with("lambda") ? "lambda" : c.key;
        const bool first = std::find(names.begin(), names.end(), "fem_" + fem + u) == names.end();
        with_fem.push_back(first);
        names.push_back("table_" + c.key + u);
        if (first)
            names.push_back("fem_" + fem + u), names.push_back("fem_" + fem + "_error" + u);
        for (const std::string& n : {c.key + "_diff" + u, c.key + "_diff_percent",
                                     c.key + "_tolerance" + u, c.key + "_pass"})
            names.push_back(n);
    }
    slosh::mesh::TextStream o;
    o << csv_header(names);
    auto num = [](double v) { return std::isfinite(v) ? g(v, 10) : std::string(); };
    for (std::size_t k = 0; k < m_rows.size(); ++k) {
        const auto& r = m_rows[k];
        o << (r.table_row.row ? std::to_string(r.table_row.row) : "") << ","
          << (r.table_row.source_line ? std::to_string(r.table_row.source_line) : "") << ","
          << num(r.h / m_u.L) << "," << region_name(m_assess[k].region) << "," << flag_text(k)
          << "," << num(r.table_row.volume / Vs) << "," << num(r.volume / Vs) << ","
          << num((r.table_row.volume - r.volume) / Vs) << ","
          << num(r.table_row.volume_tolerance / Vs);
        for (std::size_t i = 0; i < cols.size(); ++i) {
            const auto& c = cols[i];
            const double t = c.table(r), f = c.fem(r);
            o << "," << num(t / c.scale);
            if (with_fem[i])
                o << "," << num(f / c.scale) << "," << num(c.error(r) / c.scale);
            o << "," << num((t - f) / c.scale) << "," << num(percent(t, f)) << ","
              << num(std::isfinite(t) ? c.tolerance : NAN) << ","
              << (std::isfinite(t) ? (passes(c, r) ? "pass" : "fail") : "");
        }
        o << "\n";
    }
    spit(m_stage / "data" / "table_rows.csv", o.str());
}

// The values at every fill, in an appendix. With a table: two tables, each narrow enough for a
// landscape page (identification, volumes and the two frequency factors; then the slosh mass and
// its depth), every row of both in data/table_rows.csv. Without one: the FEM's values alone.
void Report::row_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    const std::string L = m_u.l, V = m_u.v;
    const auto cols = table_columns();
    heading(h, md, "values");
    const bool table = has_table_values();
    if (!table) {
        h << "<p>One row per fill: the meshed liquid volume and the FEM values with their "
             "discretisation errors. Every value is also in <code>data/table_rows.csv</code>."
             "</p>\n<table id='fills'>\n<thead><tr><th>h ["
          << L << "]</th><th>region</th><th>V FEM [" << V << "]</th>";
        md << "| h [" << L << "] | region | V FEM [" << V << "] |";
        for (const auto& c : cols) {
            if (c.key == "lambda_gnc")
                continue; // one FEM lambda
            const std::string u = " [" + (c.unit.empty() ? std::string("-") : c.unit) + "]";
            const std::string name = c.key.starts_with("lambda") ? "lambda" : c.label;
            h << "<th>FEM " << escape(name) << u << " +/- error</th>";
            md << " FEM " << name << u << " | +/-" << u << " |";
        }
        h << "</tr></thead>\n";
        md << "\n|";
        for (std::size_t k = 0; k < 3 + 2 * (cols.size() - 1); ++k)
            md << " --- |";
        md << "\n";
        for (std::size_t k = 0; k < m_rows.size(); ++k) {
            const auto& r = m_rows[k];
            h << "<tr><td>" << g(r.h / m_u.L) << "</td><td>" << region_name(m_assess[k].region)
              << "</td><td>" << g(r.volume / m_u.V, 7) << "</td>";
            md << "| " << g(r.h / m_u.L) << " | " << region_name(m_assess[k].region) << " | "
               << g(r.volume / m_u.V, 7) << " |";
            for (const auto& c : cols) {
                if (c.key == "lambda_gnc")
                    continue;
                const ValueWithError f = value_with_error(c.fem(r) / c.scale, c.error(r) / c.scale);
                h << "<td>" << f.value << " &plusmn; " << escape(f.error) << "</td>";
                md << " " << f.value << " | " << f.error << " |";
            }
            h << "</tr>\n";
            md << "\n";
        }
        h << "</table>\n";
        md << "\n";
        return;
    }
    h << "<p>One row per fill: the table's row number and the line of the source text it was "
         "transcribed from; liquid volume of the table and of the meshed contour (flag <b>V</b>: "
         "they differ by more than the table's tolerances allow, the radius tolerance times the "
         "integral of 2 pi r dz plus the height tolerance times pi r^2); for each table column its "
         "value, the FEM value with its discretisation error, the signed difference table - FEM, "
         "and <b>pass</b> where that is within the table's tolerance plus the FEM error. Flag "
         "<b>G</b>: geometry artefact ("
      << m_sec.ref("findings")
      << " gives the cause). Two tables, one row per fill in each: the volumes and the frequency "
         "factors, then the slosh mass and its depth. Every value is also in "
         "<code>data/table_rows.csv</code>.</p>\n";
    md << "| row | source line | h [" << L << "] | region | flag | V table [" << V << "] | V FEM ["
       << V << "] | V diff [%] |";
    int ncol = 8;
    // The head of a column group: its value, the FEM's, the difference and pass/fail.
    auto column_head = [&](const TableColumnSpec& c) {
        // Every column names its unit ([-]: lambda); the pass column its tolerance.
        const std::string u = " [" + (c.unit.empty() ? std::string("-") : c.unit) + "]";
        const std::string tol =
            c.unit.empty() ? "lambda " + g(c.tolerance) : g(c.tolerance) + " " + c.unit;
        md << " table " << c.label << u << " | FEM" << u << " | +/-" << u << " | diff" << u
           << " (%) | pass (tol. " << tol << ") |";
        ncol += 5;
        return "<th>table " + escape(c.label) + u + "</th><th>FEM" + u + " +/- error</th><th>diff" +
               u + " (%)</th><th>pass (tol. " + escape(tol) + ")</th>";
    };
    // The table's value with its published decimals, the FEM's with the digits its error
    // bar gives (verify/output/number_text), the difference with the table's decimals.
    std::vector<std::size_t> decimals;
    for (const auto& c : cols)
        decimals.push_back(table_decimals(c));
    auto column_cells = [&](std::size_t k, const ComparisonRow& r) {
        const TableColumnSpec& c = cols[k];
        const double t = c.table(r), f = c.fem(r);
        const std::string pass = std::isfinite(t) ? (passes(c, r) ? "pass" : "fail") : "";
        const ValueWithError fe = value_with_error(f / c.scale, c.error(r) / c.scale);
        const std::string tv = at_decimals(t / c.scale, decimals[k]),
                          dv = at_decimals((t - f) / c.scale, decimals[k]);
        md << " " << tv << " | " << fe.value << " | " << fe.error << " | " << dv << " ("
           << g(percent(t, f), 3) << ") | " << pass << " |";
        return "<td>" + tv + "</td><td>" + fe.value + " &plusmn; " + escape(fe.error) +
               "</td><td>" + dv + " (" + g(percent(t, f), 3) + ")</td><td>" + pass + "</td>";
    };
    // Columns 0-1 of the first table: lambda (FCS, GN&C); the rest in the second.
    constexpr std::size_t first_table_columns = 2;
    std::string head1 = "<tr><th>row</th><th>source line</th><th>h [" + L +
                        "]</th><th>region</th><th>flag</th><th>V table [" + V +
                        "]</th><th>V FEM [" + V + "]</th><th>V diff [%]</th>",
                head2 = "<tr><th>row</th><th>h [" + L + "]</th><th>region</th><th>flag</th>";
    for (std::size_t k = 0; k < cols.size(); ++k)
        (k < first_table_columns ? head1 : head2) += column_head(cols[k]);
    std::string body1, body2;
    md << "\n|";
    for (int k = 0; k < ncol; ++k)
        md << " --- |";
    md << "\n";
    for (std::size_t k = 0; k < m_rows.size(); ++k) {
        const auto& r = m_rows[k];
        const auto& a = m_assess[k];
        const std::string flag =
            std::string(a.volume_differs ? "V" : "") + (a.geometry_artefact.empty() ? "" : "G");
        const std::string row = r.table_row.row ? std::to_string(r.table_row.row) : "";
        const std::string line =
            r.table_row.source_line ? std::to_string(r.table_row.source_line) : "";
        const double dv = percent(r.table_row.volume, r.volume);
        body1 += "<tr><td>" + row + "</td><td>" + line + "</td><td>" + g(r.h / m_u.L) +
                 "</td><td>" + region_name(a.region) + "</td><td>" + flag + "</td><td>" +
                 g(r.table_row.volume / m_u.V, 7) + "</td><td>" + g(r.volume / m_u.V, 7) +
                 "</td><td>" + g(dv, 3) + "</td>";
        body2 += "<tr><td>" + row + "</td><td>" + g(r.h / m_u.L) + "</td><td>" +
                 region_name(a.region) + "</td><td>" + flag + "</td>";
        md << "| " << row << " | " << line << " | " << g(r.h / m_u.L) << " | "
           << region_name(a.region) << " | " << flag << " | " << g(r.table_row.volume / m_u.V, 7)
           << " | " << g(r.volume / m_u.V, 7) << " | " << g(dv, 3) << " |";
        for (std::size_t c = 0; c < cols.size(); ++c)
            (c < first_table_columns ? body1 : body2) += column_cells(c, r);
        body1 += "</tr>\n", body2 += "</tr>\n";
        md << "\n";
    }
    h << "<div class='wide'><table id='fills'>\n<caption>Volumes and frequency factors at every "
         "fill</caption>\n<thead>"
      << head1 << "</tr></thead>\n"
      << body1
      << "</table></div>\n<div class='wide'><table id='fills-masses'>\n<caption>Slosh "
         "mass and its depth below the surface at every fill</caption>\n<thead>"
      << head2 << "</tr></thead>\n"
      << body2 << "</table></div>\n";
    md << "\n";
}

} // namespace slosh::verify::report_sections
