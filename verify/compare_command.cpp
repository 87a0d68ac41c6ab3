// slosh compare: per fill level, the FEM analog on the real contour (the reference, with its
// error estimate) against the equivalent cylinder, the published table and the Bessel-series
// Ritz method; and the fill ranges where each legacy method leaves 1, 5 and 10 % of the FEM.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "verify/atomic_file.hpp"
#include "verify/commands.hpp"
#include "verify/csv_table.hpp"
#include "verify/equivalent_cylinder.hpp"
#include "verify/fill_selection.hpp"
#include "verify/sweep.hpp"

namespace slosh::verify {

namespace {

constexpr double in = 0.0254, ft3 = 0.028316846592, slug = 14.593902937206364, lb_per_ft3 = 16.018463373960138;
const double nan = std::numeric_limits<double>::quiet_NaN();

struct Triple {
    double lambda = nan, mass = nan, xcg = nan; // SI: -, kg, m
};

// The published table, interpolated linearly in surface height over its readable rows.
class PublishedTable {
public:
    explicit PublishedTable(const std::string& path) {
        const CsvTable t = read_csv(path);
        const std::size_t ih = t.column("surface_height_in"), im = t.column("slosh_mass_slug"),
                          ix = t.column("slosh_xcg_from_surface_in"), il = t.column("lambda_fcs"),
                          ig = t.column("lambda_gnc"), is = t.column("status");
        for (const auto& r : t.rows) {
            if (r[is] != "ok") continue;
            const double h = std::stod(r[ih]) * in;
            if (!m_h.empty() && !(h > m_h.back())) continue;
            m_h.push_back(h);
            m_mass.push_back(std::stod(r[im]) * slug);
            m_xcg.push_back(std::stod(r[ix]) * in);
            m_fcs.push_back(std::stod(r[il]));
            m_gnc.push_back(std::stod(r[ig]));
        }
    }
    Triple at(double h, double* gnc) const {
        if (m_h.size() < 2 || h < m_h.front() || h > m_h.back()) return {};
        const auto it = std::upper_bound(m_h.begin(), m_h.end(), h);
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(it - m_h.begin()), m_h.size() - 1);
        const std::size_t a = k - 1;
        const double s = (h - m_h[a]) / (m_h[k] - m_h[a]);
        auto lerp = [&](const std::vector<double>& v) { return v[a] + s * (v[k] - v[a]); };
        *gnc = lerp(m_gnc);
        return {lerp(m_fcs), lerp(m_mass), lerp(m_xcg)};
    }

private:
    std::vector<double> m_h, m_mass, m_xcg, m_fcs, m_gnc;
};

struct Row {
    double h, volume, radius;
    Triple fem, fem_error, cylinder, table, ritz;
    double table_gnc = nan;
};

double percent(double legacy, double fem) { return 100.0 * (legacy - fem) / fem; }

std::string num(double v, int digits = 6) {
    if (!std::isfinite(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

// Fill ranges where |difference| exceeds a threshold, merged over consecutive fills.
std::string ranges(const std::vector<Row>& rows, const std::function<double(const Row&)>& diff, double threshold,
                   double L, const std::string& lu) {
    std::string out;
    std::size_t i = 0;
    while (i < rows.size()) {
        if (!(std::abs(diff(rows[i])) > threshold)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < rows.size() && std::abs(diff(rows[j + 1])) > threshold) ++j;
        if (!out.empty()) out += ", ";
        out += num(rows[i].h / L, 5);
        if (j > i) {
            out += '-';
            out += num(rows[j].h / L, 5);
        }
        out += ' ';
        out += lu;
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}

} // namespace

int run_compare(const CompareOptions& o, std::ostream& out) {
    if (o.case_path.empty()) throw InputError("compare: --case FILE is required");
    if (o.format != "text" && o.format != "csv" && o.format != "json") throw InputError("--format must be text, csv or json");
    const TankCase tank = load_case(o.case_path);
    const std::vector<double> fills = select_fills(tank, {o.fills, o.range, o.table_rows, true});
    std::unique_ptr<PublishedTable> table;
    if (!tank.table.empty())
        table = std::make_unique<PublishedTable>(
            (std::filesystem::path(tank.path).parent_path() / tank.table).lexically_normal().string());

    SweepSettings s;
    try {
        s.problem = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    s.problem.orders = {1};
    s.problem.modes = std::max(3, o.modes);
    s.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    s.progress = !o.quiet && ::isatty(STDERR_FILENO);
    s.bessel_series = true;
    const auto results = run_sweep(tank, fills, s);

    std::vector<Row> rows;
    for (const auto& r : results) {
        Row w{};
        w.h = r.fill_height;
        w.volume = r.volume;
        w.radius = r.surface_radius;
        const auto& m1 = r.analog.modes.at(0);
        w.fem = {std::sqrt(m1.kappa * w.radius), m1.mass, m1.depth};
        w.fem_error = {0.5 * std::sqrt(w.radius / m1.kappa) * r.kappa.at(0).error, r.slosh_mass.at(0).error,
                       r.slosh_depth.at(0).error};
        const auto ec = equivalent_cylinder(w.volume / ft3, w.radius / in, tank.density / lb_per_ft3);
        w.cylinder = {ec.lambda, ec.slosh_mass * slug, ec.xcg * in};
        if (table) w.table = table->at(w.h, &w.table_gnc);
        if (!r.bessel.empty())
            w.ritz = {std::sqrt(r.bessel[0].kappa * w.radius), r.bessel[0].mass, r.bessel[0].depth};
        rows.push_back(w);
    }

    const bool imperial = tank.length_unit_name == "in" || tank.length_unit_name == "ft";
    const double L = imperial ? in : 1.0, Mu = imperial ? slug : 1.0, Vu = imperial ? ft3 : 1.0;
    const std::string lu = imperial ? "in" : "m", mu = imperial ? "slug" : "kg", vu = imperial ? "ft3" : "m3";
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
        std::function<const Triple&(const Row&)> get;
    };
    const std::vector<Method> methods = {{"equivalent_cylinder", [](const Row& r) -> const Triple& { return r.cylinder; }},
                                         {"table", [](const Row& r) -> const Triple& { return r.table; }},
                                         {"bessel_series", [](const Row& r) -> const Triple& { return r.ritz; }}};

    std::ostringstream text;
    if (o.format == "text") {
        text << "slosh compare: " << tank.name << " - " << tank.description << "\n";
        text << "FEM on the real contour (P" << s.problem.element_order << ", error estimate from a mesh 1.5 times "
             << "coarser) against the equivalent cylinder (NSTS 08209 3.3.1.2), the published table (FCS lambda; "
             << "linear in height between readable rows) and the Bessel-series Ritz method (10 functions); "
             << "differences in % of the FEM value\n";
        for (const auto& q : quantities) {
            text << "\n" << q.name << " [" << q.unit_name << "]\n";
            char b[512];
            std::snprintf(b, sizeof b, "%12s %14s %10s %12s %8s %12s %8s %12s %8s\n", ("h [" + lu + "]").c_str(), "FEM",
                          "+/-", "equiv.cyl", "%", "table", "%", "Bessel", "%");
            text << b;
            for (const auto& r : rows) {
                const double f = q.get(r.fem);
                std::snprintf(b, sizeof b, "%12s %14s %10s %12s %8s %12s %8s %12s %8s\n", num(r.h / L).c_str(),
                              num(f / q.unit, 9).c_str(), num(q.get(r.fem_error) / q.unit, 2).c_str(),
                              num(q.get(r.cylinder) / q.unit).c_str(), num(percent(q.get(r.cylinder), f), 3).c_str(),
                              num(q.get(r.table) / q.unit).c_str(), num(percent(q.get(r.table), f), 3).c_str(),
                              num(q.get(r.ritz) / q.unit).c_str(), num(percent(q.get(r.ritz), f), 3).c_str());
                text << b;
            }
        }
        text << "\nsummary: fill levels where a legacy method leaves 1 / 5 / 10 % of the FEM value\n";
        for (const auto& m : methods) {
            if (std::string(m.name) == "table" && !table) continue;
            for (const auto& q : quantities) {
                auto diff = [&](const Row& r) { return percent(q.get(m.get(r)), q.get(r.fem)); };
                text << "  " << m.name << ", " << q.name << ": >1 %: " << ranges(rows, diff, 1, L, lu)
                     << "; >5 %: " << ranges(rows, diff, 5, L, lu) << "; >10 %: " << ranges(rows, diff, 10, L, lu) << "\n";
            }
        }
    } else {
        std::vector<std::string> names = {"surface_height_" + lu, "fluid_volume_" + vu, "surface_radius_" + lu};
        for (const auto& q : quantities) {
            const std::string un = q.unit_name == "-" ? "" : "_" + q.unit_name;
            names.push_back(std::string("fem_") + q.name + un);
            names.push_back(std::string("fem_") + q.name + "_error" + un);
            for (const auto& m : methods) {
                names.push_back(std::string(m.name) + "_" + q.name + un);
                names.push_back(std::string(m.name) + "_" + q.name + "_diff_percent");
            }
        }
        names.push_back("table_lambda_gnc");
        auto values = [&](const Row& r) {
            std::vector<double> v = {r.h / L, r.volume / Vu, r.radius / L};
            for (const auto& q : quantities) {
                const double f = q.get(r.fem);
                v.push_back(f / q.unit);
                v.push_back(q.get(r.fem_error) / q.unit);
                for (const auto& m : methods) {
                    v.push_back(q.get(m.get(r)) / q.unit);
                    v.push_back(percent(q.get(m.get(r)), f));
                }
            }
            v.push_back(r.table_gnc);
            return v;
        };
        if (o.format == "csv") {
            for (std::size_t k = 0; k < names.size(); ++k) text << (k ? "," : "") << names[k];
            text << "\n";
            for (const auto& r : rows) {
                const auto v = values(r);
                for (std::size_t k = 0; k < v.size(); ++k) text << (k ? "," : "") << (std::isfinite(v[k]) ? num(v[k], 10) : "");
                text << "\n";
            }
        } else {
            nlohmann::ordered_json j;
            j["case"] = tank.name;
            for (const auto& r : rows) {
                nlohmann::ordered_json row;
                const auto v = values(r);
                for (std::size_t k = 0; k < v.size(); ++k)
                    row[names[k]] = std::isfinite(v[k]) ? nlohmann::ordered_json(v[k]) : nlohmann::ordered_json(nullptr);
                j["rows"].push_back(row);
            }
            for (const auto& m : methods)
                for (const auto& q : quantities) {
                    auto diff = [&](const Row& r) { return percent(q.get(m.get(r)), q.get(r.fem)); };
                    for (double t : {1.0, 5.0, 10.0})
                        j["summary"][m.name][q.name][num(t) + "_percent"] = ranges(rows, diff, t, L, lu);
                }
            text << j.dump(1) << "\n";
        }
    }
    if (o.output.empty()) out << text.str();
    else write_file_atomic(o.output, text.str());
    return 0;
}

} // namespace slosh::verify
