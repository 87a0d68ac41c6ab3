#include "verify/analysis/comparison.hpp"
#include "verify/cases/unit_system.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "verify/cases/units.hpp"
#include "verify/legacy/equivalent_cylinder.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/tables/csv_table.hpp"
#include "verify/tables/table_check.hpp"

namespace slosh::verify {

namespace {

// The cubic foot here is the correctly rounded 0.028316846592 m^3, one unit in the last place
// from cubic_foot_m3 (foot_m cubed in doubles); the comparison's outputs keep it.
constexpr double in = inch_m, ft3 = 0.028316846592, slug = slug_kg,
                 lb_per_ft3 = pound_kg / cubic_foot_m3;

// The published table, interpolated linearly in surface height over its readable rows.
class PublishedTable {
  public:
    explicit PublishedTable(const std::string& path) {
        const CsvTable t = read_csv(path);
        const std::size_t ih = t.column("surface_height_in"), im = t.column("slosh_mass_slug"),
                          ix = t.column("slosh_xcg_from_surface_in"), il = t.column("lambda_fcs"),
                          ig = t.column("lambda_gnc"), is = t.column("status"),
                          irow = t.column("row"), iline = t.column("source_line"),
                          iv = t.column("fluid_volume_ft3"), ir = t.column("surface_radius_in");
        const Tolerances tol;
        double wall_moment = 0; // int r dz over the readable rows below, in^2 (trapezoids)
        // Rows check-table reports as unreadable are left out here too.
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            const auto& r = t.rows[i];
            if (r[is] != "ok")
                continue;
            double h = 0, mass = 0, xcg = 0, fcs = 0, gnc = 0, radius_in = 0, volume_ft3 = 0;
            std::string why;
            if (!t.number(i, ih, h, why) || !t.number(i, im, mass, why) ||
                !t.number(i, ix, xcg, why) || !t.number(i, il, fcs, why) ||
                !t.number(i, ig, gnc, why) || !t.number(i, ir, radius_in, why) ||
                !t.number(i, iv, volume_ft3, why))
                continue;
            h *= in;
            if (!m_h.empty() && !(h > m_h.back()))
                continue;
            if (!m_h.empty())
                wall_moment += 0.5 * (radius_in + m_radius_in.back()) * (h - m_h.back()) / in;
            m_radius_in.push_back(radius_in);
            const double dv_in3 =
                2 * M_PI * tol.radius * wall_moment + M_PI * radius_in * radius_in * tol.height;
            m_ref.push_back(
                {std::stoi(r[irow]), std::stoi(r[iline]), volume_ft3 * ft3, dv_in3 * in * in * in});
            m_h.push_back(h);
            m_mass.push_back(mass * slug);
            m_xcg.push_back(xcg * in);
            m_fcs.push_back(fcs);
            m_gnc.push_back(gnc);
        }
    }
    Triple at(double h, double* gnc) const {
        if (m_h.size() < 2 || h < m_h.front() || h > m_h.back())
            return {};
        const auto it = std::upper_bound(m_h.begin(), m_h.end(), h);
        const std::size_t k =
            std::min<std::size_t>(static_cast<std::size_t>(it - m_h.begin()), m_h.size() - 1);
        const std::size_t a = k - 1;
        const double s = (h - m_h[a]) / (m_h[k] - m_h[a]);
        auto lerp = [&](const std::vector<double>& v) { return v[a] + s * (v[k] - v[a]); };
        *gnc = lerp(m_gnc);
        return {lerp(m_fcs), lerp(m_mass), lerp(m_xcg)};
    }
    /// The printed row at height h, if a fill lies on one (row 0 otherwise).
    TableRowRef row_at(double h) const {
        constexpr double same_height = 1e-9; // relative: fills taken from the rows are exact
        for (std::size_t k = 0; k < m_h.size(); ++k)
            if (std::abs(h - m_h[k]) <= same_height * std::max(1.0, std::abs(m_h[k])))
                return m_ref[k];
        return {};
    }

  private:
    std::vector<double> m_h, m_mass, m_xcg, m_fcs, m_gnc, m_radius_in;
    std::vector<TableRowRef> m_ref;
};

} // namespace

double percent(double legacy, double fem) {
    return 100.0 * (legacy - fem) / fem;
}

std::string short_number(double v, int digits) {
    if (!std::isfinite(v))
        return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string exceedance_ranges(const std::vector<ComparisonRow>& rows,
                              const std::function<double(const ComparisonRow&)>& diff,
                              double threshold, double L, const std::string& lu) {
    std::string out;
    std::size_t i = 0;
    while (i < rows.size()) {
        if (!(std::abs(diff(rows[i])) > threshold)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < rows.size() && std::abs(diff(rows[j + 1])) > threshold)
            ++j;
        if (!out.empty())
            out += ", ";
        out += short_number(rows[i].h / L, 5);
        if (j > i) {
            out += '-';
            out += short_number(rows[j].h / L, 5);
        }
        out += ' ';
        out += lu;
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}

std::vector<ComparisonColumn> comparison_columns(const TankCase& tank) {
    const bool imperial = us_output(tank);
    const double L = imperial ? in : 1.0, M = imperial ? slug : 1.0, V = imperial ? ft3 : 1.0;
    const std::string lu = imperial ? "in" : "m", mu = imperial ? "slug" : "kg",
                      vu = imperial ? "ft3" : "m3";
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    std::vector<ComparisonColumn> c;
    c.push_back({"surface_height_" + lu, [=](const ComparisonRow& r) { return r.h / L; }});
    c.push_back({"fluid_volume_" + vu, [=](const ComparisonRow& r) { return r.volume / V; }});
    c.push_back({"surface_radius_" + lu, [=](const ComparisonRow& r) { return r.radius / L; }});
    c.push_back({"table_row",
                 [=](const ComparisonRow& r) { return r.table_row.row ? r.table_row.row : none; }});
    c.push_back({"table_source_line", [=](const ComparisonRow& r) {
                     return r.table_row.source_line ? r.table_row.source_line : none;
                 }});
    c.push_back({"table_fluid_volume_" + vu,
                 [=](const ComparisonRow& r) { return r.table_row.volume / V; }});
    c.push_back({"table_fluid_volume_tolerance_" + vu,
                 [=](const ComparisonRow& r) { return r.table_row.volume_tolerance / V; }});
    c.push_back({"table_fluid_volume_diff_percent",
                 [=](const ComparisonRow& r) { return percent(r.table_row.volume, r.volume); }});
    struct Quantity {
        std::string name;
        double Triple::*get;
        double unit;
        std::string suffix;
    };
    const Quantity quantities[] = {{"lambda", &Triple::lambda, 1.0, ""},
                                   {"slosh_mass", &Triple::mass, M, "_" + mu},
                                   {"slosh_xcg_from_surface", &Triple::xcg, L, "_" + lu}};
    struct Method {
        std::string name;
        Triple ComparisonRow::*get;
    };
    const Method methods[] = {{"equivalent_cylinder", &ComparisonRow::cylinder},
                              {"table", &ComparisonRow::table},
                              {"bessel_series", &ComparisonRow::ritz}};
    for (const auto& q : quantities) {
        const auto get = q.get;
        const double u = q.unit;
        c.push_back(
            {"fem_" + q.name + q.suffix, [=](const ComparisonRow& r) { return r.fem.*get / u; }});
        c.push_back({"fem_" + q.name + "_error" + q.suffix,
                     [=](const ComparisonRow& r) { return r.fem_error.*get / u; }});
        for (const auto& m : methods) {
            const auto of = m.get;
            // The table prints two frequency factors: the FCS one (equivalent cylinder) is
            // compared; the GN&C one follows.
            const std::string name =
                m.name + "_" + q.name + (m.name == "table" && q.name == "lambda" ? "_fcs" : "");
            c.push_back(
                {name + q.suffix, [=](const ComparisonRow& r) { return (r.*of).*get / u; }});
            c.push_back({name + "_diff_percent", [=](const ComparisonRow& r) {
                             return percent((r.*of).*get, r.fem.*get);
                         }});
        }
    }
    c.push_back({"table_lambda_gnc", [](const ComparisonRow& r) { return r.table_gnc; }});
    c.push_back({"table_lambda_gnc_diff_percent",
                 [](const ComparisonRow& r) { return percent(r.table_gnc, r.fem.lambda); }});
    return c;
}

std::string comparison_csv(const std::vector<ComparisonColumn>& columns,
                           const std::vector<ComparisonRow>& rows) {
    std::vector<std::string> names;
    for (const auto& c : columns)
        names.push_back(c.name);
    std::string out = csv_header(names);
    constexpr int digits = 10;
    for (const auto& r : rows) {
        for (std::size_t k = 0; k < columns.size(); ++k) {
            const double v = columns[k].value(r);
            out += (k ? "," : "") + (std::isfinite(v) ? short_number(v, digits) : std::string());
        }
        out += "\n";
    }
    return out;
}

std::vector<ComparisonRow> compare_fills(const TankCase& tank,
                                         const std::vector<FillResult>& results) {
    std::unique_ptr<PublishedTable> table;
    if (!tank.table.empty())
        table = std::make_unique<PublishedTable>(
            (std::filesystem::path(tank.path).parent_path() / tank.table)
                .lexically_normal()
                .string());
    std::vector<ComparisonRow> rows;
    for (const auto& r : results) {
        ComparisonRow w{};
        w.h = r.fill_height;
        w.volume = r.volume;
        w.radius = r.surface_radius;
        const auto& m1 = r.analog.modes.at(0);
        w.fem = {std::sqrt(m1.kappa * w.radius), m1.mass, m1.depth};
        // Each quantity carries its own mode's error: the first lateral mode (m = 1, n = 1), which
        // is not the sweep's first mode when it also solves m = 0.
        w.fem_error = {lambda_of(r, 1, 1).error, r.slosh_mass.at(0).error,
                       r.slosh_depth.at(0).error};
        const auto ec =
            equivalent_cylinder(w.volume / ft3, w.radius / in, tank.density / lb_per_ft3);
        w.cylinder = {ec.lambda, ec.slosh_mass * slug, ec.xcg * in};
        if (table) {
            w.table = table->at(w.h, &w.table_gnc);
            w.table_row = table->row_at(w.h);
        }
        if (!r.bessel.empty())
            w.ritz = {std::sqrt(r.bessel[0].kappa * w.radius), r.bessel[0].mass, r.bessel[0].depth};
        rows.push_back(w);
    }
    return rows;
}

} // namespace slosh::verify
