// slosh profile: a tank through a flight profile. Per time of the profile CSV: the fill, the
// first m = 1 slosh frequencies and the analog with their error estimates, as CSV or JSON, and a
// frequency-time figure (as the Lockheed report's Figs. 8-11) drawn by gnuplot.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/analysis/flight_profile.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/figure_text.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/output/quoting.hpp"
#include "verify/output/run_process.hpp"
#include "verify/output/temporaries.hpp"
#include "verify/report/html_page.hpp"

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

std::string num(double v) {
    if (!std::isfinite(v))
        throw fem::NumericalError("profile: a value is not finite");
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

// Any printable name: the script quotes it (gnuplot_string), check_outputs refuses control
// characters.
void check_plot_name(const std::string& path) {
    if (std::filesystem::path(path).extension() != ".png")
        throw InputError("--plot: give a .png file name");
}

// The first line of a plot's data and script: slosh replaces these side files only when they
// begin with it (check_side_file).
constexpr const char* plot_marker = "# slosh profile --plot";

struct PlotFiles {
    std::filesystem::path png, data, script;
};

PlotFiles plot_files(const std::string& plot) {
    const std::filesystem::path png(plot);
    std::filesystem::path stem = png;
    stem.replace_extension();
    return {png, stem.string() + ".dat", stem.string() + ".gp"};
}

// The frequency-time figure: its data and script drawn by gnuplot in a staging folder beside
// it, then the PNG, data and script added to `files` (a failed drawing leaves nothing).
void add_plot(OutputFiles& files, const std::string& plot, const std::string& tank_name,
              const std::vector<std::vector<double>>& rows, int modes) {
    namespace fs = std::filesystem;
    const PlotFiles f = plot_files(plot);
    const std::string data = f.data.filename().string(), script = f.script.filename().string(),
                      png = f.png.filename().string();
    slosh::mesh::TextStream d;
    d << plot_marker << ": time [s], then frequency and error [Hz] per mode\n# "
      << hierarchy_estimate_sentence() << "\n";
    for (const auto& row : rows) {
        d << num(row[0]);
        for (int n = 0; n < modes; ++n)
            d << "," << num(row[5 + 2 * n]) << "," << num(row[6 + 2 * n]);
        d << "\n";
    }
    slosh::mesh::TextStream gp;
    gp << plot_marker << "\n"
       << figure_terminal(FigureFormat::png) << "set output " << gnuplot_string(png) << "\n"
       << "set termoption noenhanced\nset datafile separator ','\nset grid\nset key outside "
          "right\n"
       << "set title "
       << gnuplot_string(tank_name +
                         ": m = 1 slosh frequencies through the profile (FEM, with error "
                         "estimates)")
       << "\nset xlabel " << gnuplot_string("time [s]") << "\nset ylabel "
       << gnuplot_string("frequency [Hz]") << "\nplot ";
    for (int n = 0; n < modes; ++n)
        gp << (n ? ", " : "") << gnuplot_string(data) << " using 1:" << 2 + 2 * n << ":"
           << 3 + 2 * n << " with yerrorlines title "
           << gnuplot_string("mode " + std::to_string(n + 1));
    gp << "\n";
    const fs::path folder = fs::absolute(f.png).parent_path();
    TemporaryPath stage(folder / (".tmp.plot." + std::to_string(::getpid())));
    std::error_code ec;
    if (!fs::create_directory(stage.path(), ec))
        throw OutputError("--plot " + plot + ": cannot create a staging folder in " +
                          folder.string() + " (" + ec.message() + ")");
    spit(stage.path() / data, d.str());
    spit(stage.path() / script, gp.str());
    const ProcessStatus drawn =
        run_process({"gnuplot", script}, stage.path(), stage.path() / "log");
    if (!drawn.started)
        throw OutputError("--plot: gnuplot is not installed (Debian package gnuplot-nox)");
    const std::string image = slurp(stage.path() / png);
    if (!drawn.succeeded() || image.empty())
        throw OutputError("--plot " + plot + ": gnuplot could not draw the figure: " +
                          first_line_of(slurp(stage.path() / "log")));
    files.add(f.png.string(), image);
    files.add(f.data.string(), d.str());
    files.add(f.script.string(), gp.str());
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
    std::vector<NamedPath> inputs = case_inputs(tank);
    inputs.push_back({"--profile", o.profile});
    std::vector<NamedPath> outputs = {{"-o", o.output}};
    if (!o.plot.empty()) {
        const PlotFiles f = plot_files(o.plot);
        outputs.push_back({"--plot", o.plot});
        outputs.push_back({"--plot (its data)", f.data.string()});
        outputs.push_back({"--plot (its gnuplot script)", f.script.string()});
        check_outputs(outputs, inputs);
        check_side_file(outputs[2], plot_marker);
        check_side_file(outputs[3], plot_marker);
    } else {
        check_outputs(outputs, inputs);
    }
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
    if (run.solved.empty()) // one line, not a note per time
        throw InputError(o.profile + ": no time of the profile leaves a free surface (" +
                         std::to_string(run.skipped.size()) + " times, the first skipped: " +
                         run.skipped.front().second + ")");
    for (const auto& [p, why] : run.skipped)
        std::cerr << "slosh profile: " << o.profile << ":" << p.line << ": time " << num(p.time)
                  << " s skipped: " << why << "\n";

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
            const auto [f, df] = slosh_frequency(r, n);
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
        j["error_estimate"] = hierarchy_estimate_sentence();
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

    OutputFiles files; // the plot and -o together, only when every one is ready
    if (!o.plot.empty())
        add_plot(files, o.plot, tank.name, rows, o.modes);
    if (o.output.empty()) {
        files.commit();
        out << text.str();
    } else {
        files.add(o.output, text.str());
        files.commit();
    }
    return 0;
}

} // namespace slosh::verify
