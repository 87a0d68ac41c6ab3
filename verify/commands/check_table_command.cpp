// slosh check-table: the validation findings of a slosh parameter table.
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/tables/damping_table_check.hpp"
#include "verify/tables/table_check.hpp"

namespace slosh::verify {

namespace {
std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}
void write_findings(slosh::mesh::TextStream& s, const std::vector<Finding>& findings) {
    std::map<std::string, int> counts;
    for (const auto& f : findings)
        ++counts[f.kind];
    s << "findings:";
    for (const auto& [k, n] : counts)
        s << " " << k << " " << n << ";";
    s << (counts.empty() ? " none\n" : "\n");
    for (const auto& f : findings) {
        s << "  [" << f.kind << "]";
        if (f.row)
            s << " row " << f.row << " (line " << f.line << ")";
        if (!f.column.empty())
            s << " " << f.column;
        s << ": " << f.reason << "\n";
    }
}

std::string damping_report(const DampingTableCheck& c, const std::string& format) {
    slosh::mesh::TextStream s;
    if (format == "text") {
        s << "slosh check-table: " << c.table << " (" << c.title << ")\n";
        s << c.rows << " rows, " << c.kept
          << " readable in increasing height; damping ratio in percent against "
          << "surface height, linear between rows (NSTS 08209 3.3.1.3); tank radius from "
          << c.radius_table << "\n";
        s << "inferred baffles (the damping rises as the surface passes one):\n";
        s << "  height [in]  between [in]       radius [in]  decay [1/in]  4.6/R [1/in]  ratio "
             "[-]\n";
        for (std::size_t k = 0; k < c.baffles.size(); ++k) {
            const auto& b = c.baffles[k];
            char line[256];
            std::snprintf(line, sizeof line, "  %11.1f  %6.1f..%-8.1f %10.2f%s", b.height_in,
                          b.below_in, b.above_in, b.radius_in, b.radius_gap ? "?" : " ");
            s << line;
            bool fitted = false;
            for (const auto& f : c.fits)
                if (f.baffle == static_cast<int>(k)) {
                    std::snprintf(line, sizeof line, "  %12.5f  %12.5f  %9.3f", f.decay_per_in,
                                  f.miles_per_in, f.decay_per_in / f.miles_per_in);
                    s << line, fitted = true;
                }
            // No decay fitted above this baffle: the missing values print as "-".
            if (!fitted)
                s << "  " << std::string(11, ' ') << "-  " << std::string(11, ' ') << "-  "
                  << std::string(8, ' ') << "-";
            s << "\n";
        }
        s << "(? : radius interpolated across unreadable rows of the slosh table)\n";
        write_findings(s, c.findings);
    } else if (format == "csv") {
        // The parameter tables' findings format: one column scheme for every CSV the tool writes.
        TableCheck findings;
        findings.findings = c.findings;
        s << findings_csv(findings);
    } else {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        j["table"] = c.table;
        j["title"] = c.title;
        j["kind"] = "damping";
        j["rows"] = c.rows;
        j["readable_rows"] = c.kept;
        j["radius_table"] = c.radius_table;
        j["floor_damping_percent"] = c.floor_percent;
        j["baffles"] = nlohmann::json::array();
        for (std::size_t k = 0; k < c.baffles.size(); ++k) {
            const auto& b = c.baffles[k];
            nlohmann::ordered_json jb = {{"height_in", b.height_in},
                                         {"below_in", b.below_in},
                                         {"above_in", b.above_in},
                                         {"radius_in", b.radius_in},
                                         {"radius_interpolated_across_gap", b.radius_gap},
                                         {"row", b.row},
                                         {"line", b.line}};
            for (const auto& f : c.fits)
                if (f.baffle == static_cast<int>(k)) {
                    jb["decay_per_in"] = f.decay_per_in;
                    jb["miles_decay_per_in"] = f.miles_per_in;
                    jb["fit_rows"] = f.rows;
                }
            json_append(j, "baffles", jb);
        }
        j["findings"] = nlohmann::json::array();
        for (const auto& f : c.findings)
            json_append(j, "findings", {{"kind", f.kind},
                                     {"row", f.row},
                                     {"line", f.line},
                                     {"column", f.column},
                                     {"reason", f.reason}});
        s << j.dump(1) << "\n";
    }
    return s.str();
}

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json json_count(int v) { return v > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }
} // namespace

int run_check_table(const CheckTableOptions& o, std::ostream& out) {
    if (o.table.empty()) throw InputError("check-table: --table FILE is required");
    if (o.format != "text" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be 'text', 'csv' or 'json'");
    // Every finding is about the table, so it is in the table's own units whatever --units says
    // (docs/user-guide.md, "Units"); the name is still checked as on every other command.
    if (!o.units.empty() && o.units != "si" && o.units != "us")
        throw InputError("--units: unknown unit system '" + o.units + "' (known: si, us)");
    check_outputs({{"-o", o.output}}, {{"--table", o.table}});
    if (is_damping_table(o.table)) {
        const std::string text =
            damping_report(check_damping_table(o.table, o.radius_table), o.format);
        if (o.output.empty())
            out << text;
        else
            write_file_atomic(o.output, text);
        return 0;
    }
    const TableCheck c = check_table(o.table);
    slosh::mesh::TextStream s;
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
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        j["table"] = c.table;
        j["title"] = c.title;
        j["rows"] = c.rows;
        j["recomputed_rows"] = c.checked;
        j["density_lb_per_ft3"] = c.density;
        j["implied_density_lb_per_ft3"] = c.implied_density;
        j["findings"] = nlohmann::json::array();
        for (const auto& f : c.findings)
            json_append(j, "findings", {{"kind", f.kind}, {"row", json_count(f.row)}, {"line", json_count(f.line)},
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
