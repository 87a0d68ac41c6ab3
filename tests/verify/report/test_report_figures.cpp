// Issue 32, item 4: figures that hide nothing. The lambda_diff figure set `yrange [-13.8:5.94]`
// and hid the GN&C points up to +11.5 % without a word; the legend named the FEM error shading
// that could not be seen at that scale; the analog's log axis read "0.00000001"; the vehicle
// report's titles were 5 pt in print. Each figure script is replayed by gnuplot itself
// (figure_check.hpp), which computes every plotted point from the data files, and checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

#include "../cli_support.hpp"
#include "figure_check.hpp"

namespace fs = std::filesystem;
namespace figures = slosh::test::figures;
using slosh::test::slurp;

namespace {

const fs::path scratch =
    fs::temp_directory_path() / ("slosh_test_figures_" + std::to_string(::getpid()));

// The report of a case (coarse, as the report's default), once per process.
const fs::path& report_of(const std::string& name) {
    static std::map<std::string, fs::path> built;
    auto it = built.find(name);
    if (it == built.end()) {
        const fs::path dir = scratch / name;
        fs::remove_all(dir);
        const auto r = slosh::test::run_slosh("report --case cases/" + name +
                                              ".toml --preset coarse -q -o " + dir.string());
        EXPECT_EQ(r.status, 0) << r.err;
        it = built.emplace(name, dir).first;
    }
    return it->second;
}

// The vehicle report's figure scripts (the example vehicle, two modes of each liquid).
const fs::path& vehicle_report() {
    static const fs::path dir = [] {
        const fs::path d = scratch / "vehicle";
        fs::remove_all(d);
        const auto r = slosh::test::run_slosh(
            "vehicle --model cases/vehicles/example.toml --preset coarse --liquid all --modes 2 "
            "--report " +
            d.string());
        EXPECT_EQ(r.status, 0) << r.err;
        return d;
    }();
    return dir;
}

std::vector<fs::path> scripts_in(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir / "figures"))
        if (e.path().extension() == ".gp")
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

// Every point of every curve inside the axes, or the figure says how many are not; the LWT LO2
// table's tolerance near an empty tank (2 slug on a 2 slug mass) is the case that needs it.
namespace {

void no_point_beyond_an_axis_unless_the_figure_says_so() {
    int said = 0, scripts = 0, points = 0;
    for (const std::string dir : {"et-lwt-lo2", "cylinder-flat"})
        for (const auto& gp : scripts_in(report_of(dir))) {
            SCOPED_TRACE(dir + ": " + gp.filename().string());
            const std::string script = slurp(gp.string());
            const auto plots = figures::replay(script, report_of(dir), scratch / "replay");
            ASSERT_FALSE(plots.empty());
            int beyond = 0;
            for (const auto& p : plots) {
                beyond += figures::points_beyond(p);
                for (const auto& c : p.curves)
                    points += static_cast<int>(c.rows.size());
            }
            EXPECT_EQ(figures::points_said_beyond(script), beyond);
            said += figures::points_said_beyond(script);
            ++scripts;
        }
    EXPECT_EQ(scripts, 26);
    EXPECT_GT(points, 10000);
    // The check has met a figure that cuts a curve and says so (else it proves little).
    EXPECT_GT(said, 0);
}

// A filled band with a legend entry is at least 0.5 % of its axis wide somewhere (2.5 pixels of
// a 500-pixel plot): what has a key entry can be seen.
void no_key_entry_for_a_band_too_thin_to_see() {
    int bands = 0;
    for (const std::string dir : {"et-lwt-lo2", "cylinder-flat"})
        for (const auto& gp : scripts_in(report_of(dir))) {
            SCOPED_TRACE(dir + ": " + gp.filename().string());
            for (const auto& p :
                 figures::replay(slurp(gp.string()), report_of(dir), scratch / "replay"))
                for (const auto& c : p.curves) {
                    if (!c.has_key_entry || c.header.size() < 3 || c.header[1] != "y1")
                        continue;
                    double widest = 0;
                    for (const auto& row : c.rows)
                        if (row.back() != "u")
                            widest =
                                std::max(widest, std::abs(std::stod(row[2]) - std::stod(row[1])));
                    const figures::Axis& y = c.on_y2 ? p.y2 : p.y;
                    EXPECT_GE(widest, 0.005 * (y.hi - y.lo)) << c.clause;
                    ++bands;
                }
        }
    EXPECT_GT(bands, 0);
}

// Text of at least 7 pt (the usual floor for figure text in print) when a figure is printed
// across an A4 page (170 mm).
constexpr double smallest_print_pt = 7.0;

void expect_readable_in_print(const std::vector<fs::path>& scripts) {
    for (const auto& gp : scripts) {
        SCOPED_TRACE(gp.filename().string());
        const auto sizes = figures::printed_font_points(slurp(gp.string()));
        ASSERT_FALSE(sizes.empty());
        for (double pt : sizes)
            EXPECT_GE(pt, smallest_print_pt);
    }
}

void text_is_readable_in_print() {
    expect_readable_in_print(scripts_in(report_of("et-lwt-lo2")));
}

void vehicle_chart_and_profile_text_is_readable_in_print() {
    std::vector<fs::path> all = scripts_in(vehicle_report());
    const fs::path chart = scratch / "flight.gp", plot = scratch / "profile.png";
    ASSERT_EQ(slosh::test::run_slosh(
                  "vehicle --model cases/vehicles/example.toml --preset coarse --modes 3 "
                  "--profile cases/vehicles/example-flight-invented.csv --chart " +
                  chart.string())
                  .status,
              0);
    ASSERT_EQ(slosh::test::run_slosh("profile --case cases/et-lwt-lo2.toml --profile "
                                     "cases/profiles/et-lwt-lo2-illustrative.csv --preset coarse "
                                     "--modes 1 -q --plot " +
                                     plot.string() + " -o " + (scratch / "profile.csv").string())
                  .status,
              0);
    all.push_back(chart);
    all.push_back(scratch / "profile.gp");
    expect_readable_in_print(all);
}

// A log axis is labelled in powers of ten as "1e-8" (gnuplot's default for a log axis printed
// "0.00000001"): the script's format, applied by gnuplot, prints 1e-8 that way.
void log_axes_read_as_powers_of_ten() {
    int axes = 0;
    std::vector<fs::path> all = scripts_in(report_of("et-lwt-lo2"));
    for (const auto& gp : all) {
        const std::string script = slurp(gp.string());
        const std::regex log_re(R"(set logscale (x2|y2|x|y)\b)");
        for (auto it = std::sregex_iterator(script.begin(), script.end(), log_re);
             it != std::sregex_iterator(); ++it, ++axes) {
            const std::string axis = (*it)[1];
            std::smatch f;
            const std::regex format_re("set format " + axis + " '([^']*)'");
            ASSERT_TRUE(std::regex_search(script, f, format_re))
                << gp.filename() << ": log axis " << axis << " without a format";
            const fs::path out = scratch / "format.txt";
            const std::string cmd = "gnuplot -e \"print gprintf('" + f[1].str() + "', 1e-8)\" > " +
                                    out.string() + " 2>&1";
            ASSERT_EQ(std::system(cmd.c_str()), 0);
            EXPECT_EQ(slurp(out.string()), "1e-8\n") << gp.filename() << " " << axis;
        }
    }
    EXPECT_GE(axes, 1); // the analog's sum-rule residual
}

} // namespace

TEST(ReportFigures, HideNothingAndReadInPrint) {
    {
        SCOPED_TRACE("points beyond the axes");
        no_point_beyond_an_axis_unless_the_figure_says_so();
    }
    {
        SCOPED_TRACE("key entries");
        no_key_entry_for_a_band_too_thin_to_see();
    }
    {
        SCOPED_TRACE("log axes");
        log_axes_read_as_powers_of_ten();
    }
    {
        SCOPED_TRACE("print size");
        text_is_readable_in_print();
    }
    fs::remove_all(scratch);
}

// The vehicle report's mode shapes: the deflection and the slosh bars inside their axes (or
// said); its text, the flight chart's and profile --plot's readable in print.
TEST(VehicleFigures, HideNothingAndReadInPrint) {
    vehicle_chart_and_profile_text_is_readable_in_print();
    int scripts = 0;
    for (const auto& gp : scripts_in(vehicle_report())) {
        SCOPED_TRACE(gp.filename().string());
        const std::string script = slurp(gp.string());
        int beyond = 0;
        for (const auto& p : figures::replay(script, vehicle_report(), scratch / "replay"))
            beyond += figures::points_beyond(p);
        EXPECT_EQ(figures::points_said_beyond(script), beyond);
        ++scripts;
    }
    EXPECT_EQ(scripts, 8); // 4 liquids x 2 modes
    fs::remove_all(scratch);
}
