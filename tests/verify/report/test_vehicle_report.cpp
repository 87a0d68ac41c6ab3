// slosh vehicle --report DIR: vehicle.html and a mode-shape figure per listed mode and liquid
// representation, under the strict unit checker in both systems; the drawn deflection agrees with
// the mode-shape CSV at the nodes; nothing is left behind when the solve fails; the folder is the
// same on a second run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "../cli_support.hpp"
#include "../commands/unit_check.hpp"
#include "report_support.hpp"

namespace fs = std::filesystem;
using slosh::test::run_slosh;
using slosh::test::ScratchDir;
using slosh::test::slurp;
using slosh::test::TempFile;
namespace units = slosh::test::units;

namespace {

// The example vehicle on the coarse tank meshes, two modes of each representation: about 2 s.
const std::string example = "vehicle --model cases/vehicles/example.toml --preset coarse ";
constexpr int listed_modes = 2;
const std::vector<std::string> liquids = {"fem", "lagrangian", "analog", "frozen"};

bool gnuplot_installed() {
    return std::system("gnuplot --version >/dev/null 2>&1") == 0;
}

// Every single-quoted text of the `set title` and `set label` lines (the title's two lines are
// two texts): running text for the checker, as legends are.
int check_titles_and_labels(const std::string& script, const std::string& system,
                            const std::string& what) {
    const std::regex line_re(R"(^set (title|label)[^\n]*)");
    const std::regex text_re(R"('([^']*)')");
    int checked = 0;
    std::istringstream in(script);
    for (std::string line; std::getline(in, line);) {
        if (!std::regex_search(line, line_re))
            continue;
        for (auto it = std::sregex_iterator(line.begin(), line.end(), text_re);
             it != std::sregex_iterator(); ++it) {
            const std::string text = (*it)[1];
            if (text.starts_with(",")) // a font ",10"
                continue;
            checked += units::check_words(units::tokens(text), units::text_units(system),
                                          what + " title/label", text);
        }
    }
    return checked;
}

// The (z, w) rows of a figure script's $w datablock, as printed.
std::vector<std::pair<std::string, std::string>> deflection_rows(const std::string& script) {
    std::vector<std::pair<std::string, std::string>> rows;
    std::istringstream in(script);
    std::string line;
    while (std::getline(in, line) && line != "$w << EOD") {
    }
    while (std::getline(in, line) && line != "EOD") {
        const auto comma = line.find(',');
        if (comma != std::string::npos)
            rows.emplace_back(line.substr(0, comma), line.substr(comma + 1));
    }
    return rows;
}

} // namespace

TEST(VehicleReport, HtmlAndFiguresPassTheUnitCheckerInBothSystems) {
    const bool drawn = gnuplot_installed();
    for (const std::string system : {"si", "us"}) {
        const ScratchDir dir("vehicle_report_" + system);
        const fs::path out = dir.path / "report";
        const auto r = run_slosh(example + "--liquid all --modes " + std::to_string(listed_modes) +
                                 " --units " + system + " --report " + out.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const std::string html = slurp((out / "vehicle.html").string());
        const int numbers = units::check_text(units::html_text(html), system, "vehicle.html");
        // At least the tables' numbers: six tanks of six numeric columns, three modes tables
        // of two rows of eleven, two difference tables of two rows of three (at least: there
        // are four representations). Fewer means the
        // checker read nothing.
        EXPECT_GE(numbers, 6 * 6 + 3 * listed_modes * 11 + 2 * listed_modes * 3) << system;
        for (const char* s : {"System modes", "Differences between the representations",
                              "Why they differ", "Mode shapes", "<table>"})
            EXPECT_NE(html.find(s), std::string::npos) << system << ": " << s;
        int labels = 0, texts = 0, figures = 0;
        for (const auto& liquid : liquids)
            for (int m = 1; m <= listed_modes; ++m) {
                const std::string name = "mode_" + liquid + "_" + std::to_string(m);
                const fs::path gp = out / "figures" / (name + ".gp");
                ASSERT_TRUE(fs::exists(gp)) << gp;
                const std::string script = slurp(gp.string());
                const int l = units::check_gnuplot(script, system, name);
                // z, the deflection and, with slosh coordinates, their amplitude.
                EXPECT_GE(l, liquid == "frozen" ? 2 : 3) << name;
                EXPECT_NE(script.find("set xlabel 'z [" + std::string(system == "us" ? "in" : "m") +
                                      "]'"),
                          std::string::npos)
                    << name;
                labels += l;
                texts += check_titles_and_labels(script, system, name);
                if (drawn) {
                    EXPECT_TRUE(fs::exists(out / "figures" / (name + ".svg"))) << name;
                    EXPECT_NE(html.find("<img alt='" + name + "' src='data:image/svg+xml;base64,"),
                              std::string::npos)
                        << name;
                }
                ++figures;
            }
        EXPECT_EQ(figures, static_cast<int>(liquids.size()) * listed_modes);
        // Each title carries a frequency, a generalized mass and the structure's energy share,
        // with slosh coordinates (fem, lagrangian, analog) also the six tanks' shares.
        EXPECT_GE(texts, listed_modes * (9 + 9 + 9 + 3)) << system;
        EXPECT_GE(labels, 2 * figures) << system;
    }
}

TEST(VehicleReport, DrawnDeflectionAgreesWithTheShapesCsvAtTheNodes) {
    const ScratchDir dir("vehicle_report_shapes");
    const fs::path out = dir.path / "report", csv = dir.path / "shapes.csv";
    // US: the heights converted to inches in both outputs.
    const auto r = run_slosh(example + "--liquid all --modes " + std::to_string(listed_modes) +
                             " --units us --shapes " + csv.string() + " --report " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream in(slurp(csv.string()));
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "liquid,coordinate,unit,z_in,mode_1,mode_2");
    // Per figure: every node's (z, w) as the CSV prints them.
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> nodes;
    while (std::getline(in, line)) {
        const auto f = units::split_csv_line(line);
        ASSERT_EQ(f.size(), 6u) << line;
        if (!f[1].ends_with(".w"))
            continue;
        for (int m = 1; m <= listed_modes; ++m)
            nodes["mode_" + f[0] + "_" + std::to_string(m)].emplace_back(f[3], f[3 + m]);
    }
    ASSERT_EQ(nodes.size(), liquids.size() * listed_modes);
    for (const auto& [name, expected] : nodes) {
        const auto rows = deflection_rows(slurp((out / "figures" / (name + ".gp")).string()));
        // Eight points per element: many more rows than nodes.
        EXPECT_GT(rows.size(), 4 * expected.size()) << name;
        const std::set<std::pair<std::string, std::string>> drawn(rows.begin(), rows.end());
        // Both print 10 significant digits of the same nodal value (the Hermite shapes are exactly
        // 1 and 0 at the nodes): the same text.
        for (const auto& node : expected)
            EXPECT_TRUE(drawn.count(node))
                << name << ": node at z " << node.first << " in, w " << node.second;
    }
}

TEST(VehicleReport, NoFolderWhenTheSolveFails) {
    const std::string cylinder = std::string(SLOSH_SOURCE_DIR) + "/cases/cylinder-flat.toml";
    const std::string beam = "mass_per_length = { unit = \"kg/m\", values = [100, 100] }\n"
                             "bending_stiffness = { unit = \"N m^2\", values = [1e7, 1e7] }\n";
    const std::string head =
        "name = \"probe\"\nlength_unit = \"m\"\naxial_acceleration = \"1 g0\"\n"
        "[[beam]]\nname = \"core\"\nz = [0.0, 10.0]\n" +
        beam;
    auto tank = [&](double z) {
        return "[[tank]]\ncase = \"" + cylinder + "\"\nbeam = \"core\"\nz = " + std::to_string(z) +
               "\nfill = \"50 %\"\n";
    };
    // Input error: the tank's liquid reaches above its beam. Numerical error: a second beam
    // joined to nothing (a third zero-frequency motion).
    const TempFile off_beam(head + tank(9.5));
    const TempFile unjoined(head + "[[beam]]\nname = \"top\"\nz = [10.0, 12.0]\n" + beam + tank(1));
    for (const auto& [file, status] : {std::pair{&off_beam, 2}, std::pair{&unjoined, 4}}) {
        const ScratchDir dir("vehicle_report_fail");
        const fs::path out = dir.path / "report";
        const auto r = run_slosh("vehicle --preset coarse --model " + file->path + " --report " +
                                 out.string());
        EXPECT_EQ(r.status, status) << r.err;
        EXPECT_EQ(slosh::test::lines(r.err), 1) << r.err;
        EXPECT_FALSE(fs::exists(out));
        EXPECT_EQ(dir.listing(), "") << "staging left behind";
    }
}

TEST(VehicleReport, SameFolderOnASecondRunAndAForeignFolderIsRefused) {
    const ScratchDir dir("vehicle_report_twice");
    const fs::path out = dir.path / "report";
    const std::string args = example + "--liquid all --modes 1 --report " + out.string();
    ASSERT_EQ(run_slosh(args).status, 0);
    std::map<std::string, std::string> first;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file())
            first[e.path().lexically_relative(out).string()] = slurp(e.path().string());
    // The second run replaces the first (its own previous report).
    const auto again = run_slosh(args);
    ASSERT_EQ(again.status, 0) << again.err;
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file()) {
            ++files;
            const std::string rel = e.path().lexically_relative(out).string();
            EXPECT_EQ(slurp(e.path().string()), first[rel]) << rel;
        }
    EXPECT_EQ(files, first.size());
    EXPECT_GE(files, 2u + 3u); // vehicle.html, the marker, a script per representation

    const ScratchDir foreign("vehicle_report_foreign");
    const slosh::test::Sentinel mine(foreign.path / "notes.txt", "mine\n");
    const auto refused = run_slosh(example + "--liquid frozen --modes 1 --report " + foreign.str());
    EXPECT_EQ(refused.status, 5) << refused.err;
    EXPECT_NE(refused.err.find("--report " + foreign.str()), std::string::npos) << refused.err;
    EXPECT_TRUE(mine.unchanged());
    EXPECT_EQ(foreign.listing(), "notes.txt\n");
}

// The inline SVG figures decode in a browser: the page's script puts "images-ok k/n" in its title
// when every image loaded.
TEST(VehicleReport, EveryFigureLoadsInChromium) {
    if (!fs::exists("/usr/bin/chromium"))
        GTEST_SKIP() << "chromium is not installed";
    if (!gnuplot_installed())
        GTEST_SKIP() << "gnuplot is not installed: no figures drawn";
    const ScratchDir dir("vehicle_report_chromium");
    const fs::path out = dir.path / "report";
    ASSERT_EQ(run_slosh(example + "--liquid all --modes 1 --report " + out.string()).status, 0);
    const fs::path dom = dir.path / "dom.html";
    const std::string cmd =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--no-first-run --disable-background-networking --disable-component-update "
        "--disable-sync --user-data-dir=" +
        (dir.path / "profile").string() + " --virtual-time-budget=10000 --dump-dom 'file://" +
        (out / "vehicle.html").string() + "' > " + dom.string() + " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string after = slurp(dom.string());
    const std::string all = std::to_string(liquids.size());
    EXPECT_NE(after.find("<title>images-ok " + all + "/" + all + "</title>"), std::string::npos)
        << after.substr(0, 300);
}

// Without gnuplot the scripts are still written, the page says the figures were not drawn, and
// the run succeeds.
TEST(VehicleReport, WithoutGnuplotTheScriptsAreWrittenAndThePageSaysSo) {
    const ScratchDir dir("vehicle_report_no_gnuplot");
    const fs::path out = dir.path / "report";
    const auto r = slosh::test::run_slosh_in(
        SLOSH_SOURCE_DIR, example + "--liquid analog --modes 1 --report " + out.string(),
        "export PATH=/nonexistent; ");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "figures" / "mode_analog_1.gp"));
    EXPECT_FALSE(fs::exists(out / "figures" / "mode_analog_1.svg"));
    const std::string html = slurp((out / "vehicle.html").string());
    EXPECT_NE(html.find("gnuplot is not installed"), std::string::npos);
    EXPECT_EQ(html.find("<img"), std::string::npos);
}
