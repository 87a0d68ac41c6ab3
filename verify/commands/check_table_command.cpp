// slosh check-table: the validation findings of a slosh parameter table.
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "verify/report/atomic_file.hpp"
#include "verify/commands/commands.hpp"
#include "verify/tables/table_check.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {
std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}
nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json json_count(int v) { return v > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }
} // namespace

int run_check_table(const CheckTableOptions& o, std::ostream& out) {
    if (o.table.empty()) throw InputError("check-table: --table FILE is required");
    if (o.format != "text" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be 'text', 'csv' or 'json'");
    const TableCheck c = check_table(o.table);
    std::ostringstream s;
    if (o.format == "text") {
        s << "slosh check-table: " << c.table << " (" << c.title << ")\n";
        s << c.rows << " rows, " << c.checked << " recomputed with the equivalent-cylinder model of NSTS 08209 "
          << "3.3.1.2 (density " << num(c.density) << " lb/ft^3, g0 32.174 ft/s^2)\n";
        s << "tolerances: slosh mass " << (c.table.find("lo2") != std::string::npos ? "2.0" : "0.3")
          << " slug, slosh XCG 0.1 in, lambda 0.001\n";
        std::map<std::string, int> counts;
        for (const auto& f : c.findings) ++counts[f.kind];
        s << "findings:";
        for (const auto& [k, n] : counts) s << " " << k << " " << n << ";";
        s << (counts.empty() ? " none\n" : "\n");
        for (const auto& f : c.findings) {
            s << "  [" << f.kind << "]";
            if (f.row) s << " row " << f.row << " (line " << f.line << ")";
            if (!f.column.empty()) s << " " << f.column;
            s << ": " << f.reason << "\n";
        }
    } else if (o.format == "csv") {
        s << findings_csv(c);
    } else {
        nlohmann::ordered_json j;
        j["table"] = c.table;
        j["title"] = c.title;
        j["rows"] = c.rows;
        j["recomputed_rows"] = c.checked;
        j["density_lb_per_ft3"] = c.density;
        j["implied_density_lb_per_ft3"] = c.implied_density;
        j["findings"] = nlohmann::json::array();
        for (const auto& f : c.findings)
            j["findings"].push_back({{"kind", f.kind}, {"row", json_count(f.row)}, {"line", json_count(f.line)},
                                     {"column", f.column}, {"unit", finding_unit(f)}, {"table_value", json_number(f.table_value)},
                                     {"recomputed", json_number(f.recomputed)}, {"difference", json_number(f.difference)},
                                     {"tolerance", json_number(f.tolerance)}, {"reason", f.reason}});
        s << j.dump(1) << "\n";
    }
    if (o.output.empty()) out << s.str();
    else write_file_atomic(o.output, s.str());
    return 0;
}

} // namespace slosh::verify
