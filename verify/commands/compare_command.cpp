// slosh compare: per fill level, the FEM analog on the real contour (the reference, with its
// error estimate) against the equivalent cylinder, the published table and the Bessel-series
// Ritz method; and the fill ranges where each legacy method leaves 1, 5 and 10 % of the FEM.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "mesh/text_stream.hpp"
#include "verify/analysis/comparison.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/legacy/equivalent_cylinder.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/tables/csv_table.hpp"

namespace slosh::verify {

namespace {
constexpr double in = inch_m, slug = slug_kg;
} // namespace

int run_compare(const CompareOptions& o, std::ostream& out) {
    if (o.case_path.empty()) throw InputError("compare: --case FILE is required");
    if (o.format != "text" && o.format != "csv" && o.format != "json") throw InputError("--format must be text, csv or json");
    TankCase tank = load_case(o.case_path);
    tank.output_units = unit_system(o.units, tank, "--units").name;
    check_outputs({{"-o", o.output}}, case_inputs(tank));
    const std::vector<double> fills = select_fills(tank, {o.fills, o.range, o.table_rows, true});
    const bool has_table = !tank.table.empty();
    SweepSettings s;
    try {
        s.problem = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    if (o.tolerance != 0)
        request_tolerance(s, o.tolerance, 0);
    s.problem.orders = {1};
    s.problem.modes = std::max(3, o.modes);
    s.jobs = o.jobs > 0 ? o.jobs : default_jobs();
    s.progress = !o.quiet && ::isatty(STDERR_FILENO);
    s.bessel_series = true;
    const auto results = run_sweep(tank, fills, s);
    std::cerr << tolerance_shortfall(tank, s, results);

    const std::vector<ComparisonRow> rows = compare_fills(tank, results);

    const bool imperial = us_output(tank);
    const double L = imperial ? in : 1.0, Mu = imperial ? slug : 1.0;
    const std::string lu = imperial ? "in" : "m", mu = imperial ? "slug" : "kg";
    struct Quantity {
        const char* name;
        std::function<double(const Triple&)> get;
        double unit;
        std::string unit_name;
    };
    const std::vector<Quantity> quantities = {{"lambda", [](const Triple& t) { return t.lambda; }, 1.0, "-"},
                                              {"slosh_mass", [](const Triple& t) { return t.mass; }, Mu, mu},
                                              {"slosh_xcg", [](const Triple& t) { return t.xcg; }, L, lu}};
    struct Method {
        const char* name;
        std::function<const Triple&(const ComparisonRow&)> get;
    };
    const std::vector<Method> methods = {{"equivalent_cylinder", [](const ComparisonRow& r) -> const Triple& { return r.cylinder; }},
                                         {"table", [](const ComparisonRow& r) -> const Triple& { return r.table; }},
                                         {"bessel_series", [](const ComparisonRow& r) -> const Triple& { return r.ritz; }}};

    slosh::mesh::TextStream text;
    if (o.format == "text") {
        text << "slosh compare: " << tank.name << " - " << tank.description << "\n";
        text << hierarchy_estimate_sentence() << "\n";
        text << "FEM on the real contour (P" << s.problem.element_order
             << ", with its error estimate) against the equivalent cylinder (NSTS 08209 3.3.1.2), "
                "the published table (FCS lambda; "
             << "linear in height between readable rows) and the Bessel-series Ritz method (10 "
                "functions); "
             << "differences in % of the FEM value\n";
        for (const auto& q : quantities) {
            text << "\n" << q.name << " [" << q.unit_name << "]\n";
            char b[512];
            std::snprintf(b, sizeof b, "%12s %14s %10s %12s %8s %12s %8s %12s %8s\n", ("h [" + lu + "]").c_str(), "FEM",
                          "+/-", "equiv.cyl", "%", "table", "%", "Bessel", "%");
            text << b;
            for (const auto& r : rows) {
                const double f = q.get(r.fem);
                std::snprintf(b, sizeof b, "%12s %14s %10s %12s %8s %12s %8s %12s %8s\n", short_number(r.h / L).c_str(),
                              short_number(f / q.unit, 9).c_str(), short_number(q.get(r.fem_error) / q.unit, 2).c_str(),
                              short_number(q.get(r.cylinder) / q.unit).c_str(), short_number(percent(q.get(r.cylinder), f), 3).c_str(),
                              short_number(q.get(r.table) / q.unit).c_str(), short_number(percent(q.get(r.table), f), 3).c_str(),
                              short_number(q.get(r.ritz) / q.unit).c_str(), short_number(percent(q.get(r.ritz), f), 3).c_str());
                text << b;
            }
        }
        text << "\nsummary: fill levels where a legacy method leaves 1 / 5 / 10 % of the FEM value\n";
        for (const auto& m : methods) {
            if (std::string(m.name) == "table" && !has_table) continue;
            for (const auto& q : quantities) {
                auto diff = [&](const ComparisonRow& r) { return percent(q.get(m.get(r)), q.get(r.fem)); };
                text << "  " << m.name << ", " << q.name << ": >1 %: " << exceedance_ranges(rows, diff, 1, L, lu)
                     << "; >5 %: " << exceedance_ranges(rows, diff, 5, L, lu) << "; >10 %: " << exceedance_ranges(rows, diff, 10, L, lu) << "\n";
            }
        }
    } else {
        const auto columns = comparison_columns(tank);
        if (o.format == "csv") {
            text << comparison_csv(columns, rows);
        } else {
            nlohmann::ordered_json j = nlohmann::ordered_json::object();
            j["case"] = tank.name;
            j["element_order"] = s.problem.element_order;
            j["error_estimate"] = hierarchy_estimate_sentence();
            for (const auto& r : rows) {
                nlohmann::ordered_json row = nlohmann::ordered_json::object();
                for (const auto& c : columns) {
                    const double v = c.value(r);
                    row[c.name] = std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
                }
                json_append(j, "rows", row);
            }
            for (const auto& m : methods)
                for (const auto& q : quantities) {
                    auto diff = [&](const ComparisonRow& r) { return percent(q.get(m.get(r)), q.get(r.fem)); };
                    for (double t : {1.0, 5.0, 10.0})
                        j["summary"][m.name][q.name][short_number(t) + "_percent"] = exceedance_ranges(rows, diff, t, L, lu);
                }
            text << j.dump(1) << "\n";
        }
    }
    if (o.output.empty()) out << text.str();
    else write_file_atomic(o.output, text.str());
    return 0;
}

} // namespace slosh::verify
