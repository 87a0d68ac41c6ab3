#include "mesh/text_stream.hpp"
#include "verify/tables/table_check.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "verify/cases/toml_file.hpp"
#include "verify/cases/units.hpp"
#include "verify/legacy/equivalent_cylinder.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/tables/table_contour.hpp"

namespace slosh::verify {

int TableCheck::count(const std::string& kind) const {
    return static_cast<int>(std::count_if(findings.begin(), findings.end(), [&](const Finding& f) { return f.kind == kind; }));
}

namespace {

// Slosh masses are printed to 0.01 slug: above this mass the rounding moves their ratio to the
// recomputation by less than 1e-4, so a factor beyond 2e-4 shared by the rows is not rounding.
constexpr double factor_rows_min_mass = 50.0;
constexpr double factor_threshold = 2e-4;
constexpr int systematic_min_rows = 10;
// A finding's numbers that do not apply to it: written as empty fields, never as 0.
constexpr double none = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double v) {
    slosh::mesh::TextStream os;
    os.precision(8);
    os << v;
    return os.str();
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}
std::string count_field(int v) { return v > 0 ? std::to_string(v) : std::string(); }
std::string number_field(double v) {
    if (!std::isfinite(v)) return {};
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

} // namespace

std::string finding_unit(const Finding& f) {
    if (f.kind == "systematic" && f.column == "slosh_mass_slug") return "1"; // a ratio
    if (f.column.ends_with("_slug")) return "slug";
    if (f.column.ends_with("_in")) return "in";
    if (f.column.ends_with("_ft3")) return "ft3";
    if (f.column.starts_with("lambda")) return "1";
    return {};
}

Tolerances table_tolerances(const std::string& csv_path) {
    // NSTS 08209 3.3.1.2: 2.0 slug for LO2, 0.3 slug for LH2.
    constexpr double lo2_mass = 2.0, lh2_mass = 0.3;
    Tolerances tol;
    const bool lo2 = std::filesystem::path(csv_path).stem().string().find("lo2") != std::string::npos;
    tol.slosh_mass = lo2 ? lo2_mass : lh2_mass;
    return tol;
}

std::string findings_csv(const TableCheck& c) {
    std::string s = csv_header({"kind", "row", "line", "column", "unit", "table_value", "recomputed", "difference",
                                "tolerance", "reason"});
    for (const auto& f : c.findings)
        s += f.kind + "," + count_field(f.row) + "," + count_field(f.line) + "," + f.column + "," + finding_unit(f) + "," +
             number_field(f.table_value) + "," + number_field(f.recomputed) + "," + number_field(f.difference) + "," +
             number_field(f.tolerance) + "," + csv_field(f.reason) + "\n";
    return s;
}

TableCheck check_table(const std::string& csv_path) {
    const CsvTable t = read_csv(csv_path);
    TableCheck out;
    out.table = csv_path;
    namespace fs = std::filesystem;
    const fs::path meta_path = fs::path(csv_path).replace_extension(".meta.toml");
    toml::table meta;
    try {
        meta = parse_toml_file(meta_path.string());
    } catch (const InputError& e) {
        throw InputError(std::string("cannot read the table's metadata: ") + e.what());
    }
    out.title = meta["title"].value_or(std::string{});
    out.density = meta["density_lb_per_ft3"].value_or(0.0);
    if (!(out.density > 0)) throw InputError(meta_path.string() + ": no density_lb_per_ft3");
    const Tolerances tol = table_tolerances(csv_path);

    const std::size_t iv = t.column("fluid_volume_ft3"), ih = t.column("surface_height_in"),
                      ir = t.column("surface_radius_in"), im = t.column("slosh_mass_slug"),
                      ix = t.column("slosh_xcg_from_surface_in"), ig = t.column("lambda_gnc"),
                      il = t.column("lambda_fcs"), is = t.column("status"), in = t.column("note");
    struct Row {
        int row, line;
        double v, h, r, m, x, lg, lf;
    };
    std::vector<Row> rows;
    double last_v = -1e300, last_h = -1e300;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto& f = t.rows[i];
        const int row = static_cast<int>(i) + 1;
        ++out.rows;
        if (f[is] != "ok") {
            out.findings.push_back({"garbled", row, t.lines[i], "", none, none, none, none,
                                    "transcription status '" + f[is] + "'" + (f[in].empty() ? "" : ": " + f[in])});
            continue;
        }
        Row r{row, t.lines[i], 0, 0, 0, 0, 0, 0, 0};
        // Every field whole and finite: "4.67abc", "4,67", inf and NaN are findings, not numbers.
        const std::pair<std::size_t, double*> fields[] = {
            {iv, &r.v}, {ih, &r.h}, {ir, &r.r}, {im, &r.m}, {ix, &r.x}, {ig, &r.lg}, {il, &r.lf}};
        std::string why;
        std::size_t bad = t.header.size();
        for (const auto& [col, value] : fields)
            if (!t.number(i, col, *value, why)) {
                bad = col;
                break;
            }
        if (bad < t.header.size()) {
            out.findings.push_back({"unreadable", row, t.lines[i], t.header[bad], 0, 0, 0, 0,
                                    why + "; row not checked"});
            continue;
        }
        if (!(r.r > 0)) {
            out.findings.push_back({"unreadable", row, t.lines[i], "surface_radius_in", r.r, 0, 0,
                                    0,
                                    "radius " + fmt(r.r) + " in is not positive; row not checked"});
            continue;
        }
        if (!(r.v > last_v) || !(r.h > last_h)) {
            out.findings.push_back({"non-monotone", row, t.lines[i], !(r.v > last_v) ? "fluid_volume_ft3" : "surface_height_in",
                                    none, none, none, none, "not above the previous readable row (volume " + fmt(last_v) + ", height " + fmt(last_h) + ")"});
            continue;
        }
        last_v = r.v;
        last_h = r.h;
        rows.push_back(r);
    }
    out.checked = static_cast<int>(rows.size());

    // Systematic slosh-mass factor: the density (or g0) actually used.
    std::vector<double> ratios;
    for (const auto& r : rows) {
        const auto ec = equivalent_cylinder(r.v, r.r, out.density);
        if (ec.slosh_mass >= factor_rows_min_mass) ratios.push_back(r.m / ec.slosh_mass);
    }
    out.implied_density = out.density;
    if (static_cast<int>(ratios.size()) >= systematic_min_rows) {
        const double f = median(ratios);
        std::vector<double> dev;
        for (double q : ratios) dev.push_back(std::abs(q - f));
        const double mad = median(dev);
        if (std::abs(f - 1) > factor_threshold && std::abs(f - 1) > 5 * mad) {
            out.implied_density = out.density * f;
            out.findings.push_back(
                {"systematic", 0, 0, "slosh_mass_slug", f, 1.0, f - 1, factor_threshold,
                 "slosh masses are " + fmt(f) + " times the recomputation over " + std::to_string(ratios.size()) +
                     " rows (spread " + fmt(mad) + "): they were computed with a density of " + fmt(out.implied_density) +
                     " lb/ft^3 (or g0 = " + fmt(nsts_g0_ft_per_s2 / f) + " ft/s^2), not the printed " + fmt(out.density)});
        }
    }
    // Systematic offsets in the other recomputed columns.
    std::vector<double> dx, dl;
    for (const auto& r : rows) {
        const auto ec = equivalent_cylinder(r.v, r.r, out.density);
        if (r.v > 0) dx.push_back(r.x - ec.xcg), dl.push_back(r.lf - ec.lambda);
    }
    if (static_cast<int>(dx.size()) >= systematic_min_rows) {
        const double ox = median(dx), ol = median(dl);
        if (std::abs(ox) > tol.xcg / 2)
            out.findings.push_back({"systematic", 0, 0, "slosh_xcg_from_surface_in", ox, 0, ox, tol.xcg / 2,
                                    "slosh XCG offset by " + fmt(ox) + " in from the recomputation over the rows"});
        if (std::abs(ol) > tol.lambda / 2)
            out.findings.push_back({"systematic", 0, 0, "lambda_fcs", ol, 0, ol, tol.lambda / 2,
                                    "FCS lambda offset by lambda " + fmt(ol) + " from the recomputation over the rows"});
    }

    // Row by row, with the implied density for the masses.
    double gnc_top = -1;
    int gnc_rows = 0;
    for (const auto& r : rows) {
        const auto ec = equivalent_cylinder(r.v, r.r, out.implied_density);
        const std::string empty = r.v <= 0 ? "empty tank: the equivalent cylinder has He = 0 in and gives zero; " : "";
        // Each difference with the table's unit of its column after it (lambda: the word before).
        auto check = [&](const char* column, const std::string& before, const std::string& unit, double table,
                         double recomputed, double tolerance) {
            if (std::abs(table - recomputed) > tolerance)
                out.findings.push_back({"out-of-tolerance", r.row, r.line, column, table, recomputed, table - recomputed,
                                        tolerance, empty + "differs from the equivalent-cylinder value by " + before +
                                                       fmt(table - recomputed) + unit + " (tolerance " + before +
                                                       fmt(tolerance) + unit + ")"});
        };
        check("slosh_mass_slug", "", " slug", r.m, ec.slosh_mass, tol.slosh_mass);
        check("slosh_xcg_from_surface_in", "", " in", r.x, ec.xcg, tol.xcg);
        check("lambda_fcs", "lambda ", "", r.lf, ec.lambda, tol.lambda);
        if (std::abs(r.lg - r.lf) > 0.5e-4) gnc_top = std::max(gnc_top, r.h), ++gnc_rows;
    }
    if (gnc_rows > 0)
        out.findings.push_back({"note", 0, 0, "lambda_gnc", none, none, none, none,
                                "GN&C lambda differs from the FCS lambda on " + std::to_string(gnc_rows) +
                                    " rows, up to " + fmt(gnc_top) + " in: the hybrid model of section 3.3.1.2 "
                                    "(ramp to the hemisphere value at MECO), not an equivalent-cylinder value; not checked"});

    // Volume column against the contour the radius column describes.
    TableColumns cols;
    const TableContour wall = contour_from_table(t, cols);
    for (const auto& m : wall.volume_mismatch)
        out.findings.push_back({"volume-contour", m.row, m.line, "fluid_volume_ft3", none, none, none, none, m.reason});
    for (const auto& e : wall.excluded)
        if (e.reason.find("jumps") != std::string::npos)
            out.findings.push_back({"non-monotone", e.row, e.line, "surface_radius_in", none, none, none, none, e.reason});
    return out;
}

} // namespace slosh::verify
