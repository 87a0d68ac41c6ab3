// slosh profile: a tank through a flight profile. Per time of the profile CSV: the fill, the
// first m = 1 slosh frequencies and the analog with their error estimates, as CSV or JSON, and a
// frequency-time figure (as the Lockheed report's Figs. 8-11) drawn by gnuplot.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/report/atomic_file.hpp"
#include "verify/report/flight_profile.hpp"
#include "verify/report/run_process.hpp"
#include "verify/report/json_append.hpp"

namespace slosh::verify {

namespace {

// A unit symbol as a column-name suffix: "m^3" -> "m3", "ft/s^2" -> "ft_per_s2".
std::string token(const std::string& symbol) {
    std::string t;
    for (std::size_t i = 0; i < symbol.size(); ++i) {
        const char c = symbol[i];
        if (c == '^')
            continue;
        if (c == '/')
            t += "_per_";
        else if (c == ' ')
            t += "_";
        else
            t += c;
    }
    return t;
}

// The frequency of m = 1 mode n (1-based) and its error: f = sqrt(kappa a_x) / 2 pi, so
// df = f dkappa / (2 kappa).
std::pair<double, double> frequency(const FillResult& r, int n) {
    for (std::size_t k = 0; k < r.modes.size(); ++k)
        if (r.modes[k].m == 1 && r.modes[k].n == n) {
            const double kappa = r.kappa[k].value;
            const double f = std::sqrt(kappa * r.axial_acceleration) / (2.0 * std::numbers::pi);
            return {f, 0.5 * f * r.kappa[k].error / kappa};
        }
    throw fem::NumericalError("profile: m = 1 mode " + std::to_string(n) + " was not solved");
}

std::string num(double v) {
    if (!std::isfinite(v))
        throw fem::NumericalError("profile: a value is not finite");
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

void check_plot_name(const std::string& path) {
    if (path.find_first_of("'\"\n\\") != std::string::npos)
        throw InputError(
            "--plot: the file name must not contain quotes, backslashes or line breaks");
    if (std::filesystem::path(path).extension() != ".png")
        throw InputError("--plot: give a .png file name");
}

} // namespace

int run_profile_command(const ProfileOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.profile.empty())
        throw InputError("profile: --case FILE and --profile FILE.csv are required");
    if (o.format != "csv" && o.format != "json")
        throw InputError("--format must be 'csv' or 'json'");
    if (o.modes < 1 || o.modes > 10)
        throw InputError("--modes must be 1..10");
    if (!o.plot.empty())
        check_plot_name(o.plot);
    const TankCase tank = load_case(o.case_path);
    const UnitSystem u = unit_system(o.units, tank, "--units");
    const std::vector<ProfilePoint> points = read_profile(o.profile);

    SweepSettings s;
    try {
        s.problem = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    s.problem.orders = {1};
    s.problem.modes = o.modes;
    s.jobs = 1;
    s.progress = !o.quiet && ::isatty(STDERR_FILENO);
    const ProfileRun run = run_profile(tank, points, s);

    const DisplayUnit &L = u.length, &V = u.volume, &M = u.mass, &A = u.acceleration;
    std::vector<std::string> names = {
        "time_s", "axial_acceleration_" + token(A.symbol), "liquid_mass_" + token(M.symbol),
        "liquid_volume_" + token(V.symbol), "fill_height_" + token(L.symbol)};
    for (int n = 1; n <= o.modes; ++n) {
        names.push_back("frequency_" + std::to_string(n) + "_hz");
        names.push_back("frequency_" + std::to_string(n) + "_error_hz");
    }
    for (const char* q : {"slosh_mass_1_", "slosh_mass_1_error_"})
        names.push_back(q + token(M.symbol));
    for (const char* q : {"slosh_depth_1_", "slosh_depth_1_error_"})
        names.push_back(q + token(L.symbol));
    if (tank.has_station)
        names.push_back("surface_station_" + token(L.symbol));

    std::vector<std::vector<double>> rows;
    for (const auto& pr : run.solved) {
        const FillResult& r = pr.fill;
        std::vector<double> row = {pr.point.time, A.from_si(r.axial_acceleration),
                                   M.from_si(r.liquid_mass), V.from_si(r.volume),
                                   L.from_si(r.fill_height)};
        for (int n = 1; n <= o.modes; ++n) {
            const auto [f, df] = frequency(r, n);
            row.push_back(f);
            row.push_back(df);
        }
        row.push_back(M.from_si(r.analog.modes.at(0).mass));
        row.push_back(M.from_si(r.slosh_mass.at(0).error));
        row.push_back(L.from_si(r.analog.modes.at(0).depth));
        row.push_back(L.from_si(r.slosh_depth.at(0).error));
        if (tank.has_station)
            row.push_back(L.from_si(tank.station(r.fill_height)));
        rows.push_back(std::move(row));
    }

    slosh::mesh::TextStream text;
    if (o.format == "csv") {
        for (std::size_t k = 0; k < names.size(); ++k)
            text << (k ? "," : "") << names[k];
        text << "\n";
        for (const auto& row : rows) {
            for (std::size_t k = 0; k < row.size(); ++k)
                text << (k ? "," : "") << num(row[k]);
            text << "\n";
        }
    } else {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        j["case"] = tank.name;
        j["profile"] = o.profile;
        j["error_estimate"] =
            "grid convergence index (safety factor 3) from a mesh 1.5 times coarser";
        j["rows"] = nlohmann::json::array();
        for (const auto& row : rows) {
            nlohmann::ordered_json jr = nlohmann::ordered_json::object();
            for (std::size_t k = 0; k < row.size(); ++k) {
                (void)num(row[k]);
                jr[names[k]] = row[k];
            }
            json_append(j, "rows", jr);
        }
        j["skipped"] = nlohmann::json::array();
        for (const auto& [p, why] : run.skipped)
            json_append(j, "skipped", {{"time_s", p.time}, {"line", p.line}, {"reason", why}});
        text << j.dump(1) << "\n";
    }

    if (!o.plot.empty()) {
        if (rows.empty())
            throw InputError(o.profile +
                             ": no time of the profile leaves a free surface: nothing to plot");
        namespace fs = std::filesystem;
        const fs::path png = fs::absolute(o.plot);
        const fs::path dir = png.parent_path(), stem = png.stem();
        const std::string data = stem.string() + ".dat", script = stem.string() + ".gp";
        slosh::mesh::TextStream d;
        for (const auto& row : rows) {
            d << num(row[0]);
            for (int n = 0; n < o.modes; ++n)
                d << "," << num(row[5 + 2 * n]) << "," << num(row[6 + 2 * n]);
            d << "\n";
        }
        slosh::mesh::TextStream gp;
        gp << "set terminal pngcairo size 960,600 font 'sans,11'\nset output '"
           << png.filename().string() << "'\n"
           << "set datafile separator ','\nset grid\nset key outside right\n"
           << "set title '" << tank.name
           << ": m = 1 slosh frequencies through the profile (FEM, with error estimates)'\n"
           << "set xlabel 'time [s]'\nset ylabel 'frequency [Hz]'\nplot ";
        for (int n = 0; n < o.modes; ++n)
            gp << (n ? ", " : "") << "'" << data << "' using 1:" << 2 + 2 * n << ":" << 3 + 2 * n
               << " with yerrorlines title 'mode " << n + 1 << "'";
        gp << "\n";
        write_file_atomic((dir / data).string(), d.str());
        write_file_atomic((dir / script).string(), gp.str());
        const std::string log = (dir / (stem.string() + ".log")).string();
        fs::remove(log);
        if (!run_process({"gnuplot", script}, dir, log).succeeded() || !fs::exists(png))
            throw std::runtime_error("profile: gnuplot failed on " + (dir / script).string() +
                                     " (see " + log + ")");
        fs::remove(log);
    }
    if (o.output.empty())
        out << text.str();
    else
        write_file_atomic(o.output, text.str());
    return 0;
}

} // namespace slosh::verify
