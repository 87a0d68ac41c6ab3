// slosh profile: a tank through a flight profile. Per time of the profile CSV: the fill, the
// first m = 1 slosh frequencies and the analog with their error estimates, as CSV or JSON, and a
// frequency-time figure (as the Lockheed report's Figs. 8-11) drawn by gnuplot.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/analysis/flight_profile.hpp"
#include "verify/analysis/profile_table.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/figure_text.hpp"
#include "verify/output/gnuplot_drawing.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/output/quoting.hpp"

namespace slosh::verify {

namespace {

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
    const PlotFiles f = plot_files(plot);
    const std::string data = f.data.filename().string(), script = f.script.filename().string(),
                      png = f.png.filename().string();
    slosh::mesh::TextStream d;
    d << plot_marker << ": time [s], then frequency and error [Hz] per mode\n# "
      << hierarchy_estimate_sentence() << "\n";
    for (const auto& row : rows) {
        d << profile_number(row[0]);
        for (int n = 1; n <= modes; ++n) {
            const std::size_t c = profile_frequency_column(n);
            d << "," << profile_number(row[c]) << "," << profile_number(row[c + 1]);
        }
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
    const std::string image =
        draw_aside(f.png, {{data, d.str()}, {script, gp.str()}}, script, "--plot");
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
    // The profile gives the accelerations: each time below 1e-2 g0 warns, without a surface
    // tension as --accel does, with one that the profile's values are the flat surface's.
    for (const auto& p : points)
        std::cerr << flat_surface_warning(p.axial_acceleration, tank.surface_tension,
                                          o.profile + ":" + std::to_string(p.line),
                                          "slosh profile");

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
        std::cerr << "slosh profile: " << o.profile << ":" << p.line << ": time "
                  << profile_number(p.time) << " s skipped: " << why << "\n";

    const ProfileTable table = profile_table(tank, run, u, o.modes);
    const std::string text = format_profile(tank, o.profile, run, table, o.format);

    OutputFiles files; // the plot and -o together, only when every one is ready
    if (!o.plot.empty())
        add_plot(files, o.plot, tank.name, table.rows, o.modes);
    if (o.output.empty()) {
        files.commit();
        out << text;
    } else {
        files.add(o.output, text);
        files.commit();
    }
    return 0;
}

} // namespace slosh::verify
