// Issue 13's acceptance: every command, on an inch case (the NSTS 08209 LWT LO2 tank) and on a
// metre case (the flat-bottom cylinder), with --units si and --units us, and every number of its
// text, CSV, JSON and VTK output checked for a unit of that system (unit_check.hpp: a column or
// key without a unit fails, a number in text without a unit token after it fails). Structure and
// units are asserted, not mesh-dependent values: the fill height the mesh tops out at is the
// fill asked for, in the unit asked for.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../cli_support.hpp"
#include "unit_check.hpp"
#include "verify/cases/tank_case.hpp"

using namespace slosh;
namespace fs = std::filesystem;
namespace units = slosh::test::units;

namespace {

const char* const systems[] = {"si", "us"};

struct Case {
    std::string path, fill; // a fill in the case's own unit
    double fill_m;          // that fill in metres
};
// The inch case at 300 in (7.62 m), the metre case at 1 m.
const Case inch_case{"cases/et-lwt-lo2.toml", "300 in", 7.62};
const Case metre_case{"cases/cylinder-flat.toml", "1 m", 1.0};
const Case both[] = {inch_case, metre_case};

// 1 in = 0.0254 m exactly.
constexpr double metres_per_inch = 0.0254;
double in_system(double metres, const std::string& system) {
    return system == "us" ? metres / metres_per_inch : metres;
}
// The .vtu's coordinates are Float32 (7 significant digits) in the binary encoding and printed
// to as many in ASCII.
constexpr double float32_digits = 1e-6;

test::Run run_ok(const std::string& args) {
    const auto r = test::run_slosh(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return r;
}

std::string with(const std::string& args, const std::string& system) {
    return args + " --units " + system;
}

// Largest z of an ASCII .vtu's points: the free surface, i.e. the fill height.
double top_of_points(const std::string& vtu) {
    const auto at = vtu.find("Name=\"Points\"");
    EXPECT_NE(at, std::string::npos);
    const auto begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
    std::istringstream in(vtu.substr(begin, end - begin));
    double top = -1e300;
    int k = 0;
    for (double v; in >> v; ++k)
        if (k % 3 == 2)
            top = std::max(top, v);
    EXPECT_GT(k, 3);
    return top;
}

// VTK's own arrays: points, connectivity, offsets and cell types (indices and coordinates; the
// coordinates' unit is checked through the fill height they reach).
bool vtk_structure(const std::string& name) {
    return name == "Points" || name == "connectivity" || name == "offsets" || name == "types";
}

int check_vtu(const std::string& path, const std::string& system, double fill_m,
              const std::string& what) {
    const std::string text = test::slurp(path);
    std::vector<std::string> names;
    for (const auto& n : units::vtu_array_names(text))
        if (!vtk_structure(n))
            names.push_back(n);
    EXPECT_GT(names.size(), 4u) << what;
    const double h = in_system(fill_m, system);
    EXPECT_NEAR(top_of_points(text), h, float32_digits * h) << what;
    return units::check_names(names, system, what);
}

} // namespace

TEST(EveryCommandUnits, Modes) {
    for (const auto& c : both)
        for (const std::string system : systems) {
            const std::string run = "modes --case " + c.path + " --fill '" + c.fill +
                                    "' --preset coarse --modes 2 --orders 0,1";
            // A fill by percent of capacity prints its height too.
            EXPECT_GT(
                units::check_text(run_ok(with(run + " --fill '50 %'", system)).out, system, run),
                20);
            EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run), 20);
            const auto j = nlohmann::json::parse(run_ok(with(run + " --format json", system)).out);
            EXPECT_GT(units::check_json(j, system, run + " (json)"), 20);
            const std::string L = system == "us" ? "in" : "m";
            EXPECT_NEAR(j["fills"][0]["fill_height_" + L].get<double>(),
                        in_system(c.fill_m, system), 1e-12 * in_system(c.fill_m, system));
            test::TempFile vtu("", ".vtu");
            run_ok(with(run + " --vtk-format ascii --vtu " + vtu.path, system));
            EXPECT_GT(check_vtu(vtu.path, system, c.fill_m, run + " (vtu)"), 4);
        }
}

TEST(EveryCommandUnits, ExportVtk) {
    for (const auto& c : both)
        for (const std::string system : systems) {
            test::TempFile vtu("", ".vtu");
            const std::string run = "export-vtk --case " + c.path + " --fill '" + c.fill +
                                    "' --preset coarse --modes 1 --orders 0,1 --segments 8 "
                                    "--vtk-format ascii -o " +
                                    vtu.path;
            const auto r = run_ok(with(run, system));
            units::check_text(r.out, system, run);
            EXPECT_GT(check_vtu(vtu.path, system, c.fill_m, run), 4);
        }
}

TEST(EveryCommandUnits, Cases) {
    for (const auto& c : both)
        for (const std::string system : systems) {
            const std::string run = "cases --show " + c.path;
            // Table findings quote the published table in its own units (table order).
            EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run,
                                        std::regex(R"(^  (left out|corrected|gap|volume):)")),
                      5);
        }
    // The listing: names and descriptions, no computed numbers.
    EXPECT_EQ(run_ok("cases").status, 0);
}

TEST(EveryCommandUnits, SweepAndCompare) {
    for (const auto& c : both)
        for (const std::string system : systems) {
            const std::string fills = " --fills '" + c.fill + "' --preset coarse -j 1 -q";
            for (const std::string run :
                 {"sweep --case " + c.path + fills + " --modes 2 --accel '1 g0,3 g0'",
                  "compare --case " + c.path + fills}) {
                EXPECT_GT(units::check_csv(run_ok(with(run + " --format csv", system)).out, system,
                                           run + " (csv)"),
                          10);
                EXPECT_GT(units::check_json(nlohmann::json::parse(
                                                run_ok(with(run + " --format json", system)).out),
                                            system, run + " (json)"),
                          10);
            }
            const std::string run = "compare --case " + c.path + fills;
            EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run), 5);
        }
}

TEST(EveryCommandUnits, Layers) {
    for (const auto& c : both)
        for (const std::string system : systems)
            for (const std::string families : {"", " --families"}) {
                const std::string run = "layers --case " + c.path + " --fill '" + c.fill +
                                        "' --layers 3 --modes 2 --preset coarse" + families;
                EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run), 10);
                EXPECT_GT(units::check_csv(run_ok(with(run + " --format csv", system)).out, system,
                                           run + " (csv)"),
                          10);
            }
}

TEST(EveryCommandUnits, Profile) {
    // Two times each: the inch case by LO2 mass in lb, the metre case by water volume in m^3
    // (below the cylinder's capacity of 4 pi m^3).
    test::TempFile inch_profile(
        "time_s,axial_acceleration_g0,propellant_mass_lb\n0,1,1000000\n100,2,500000\n", ".csv");
    test::TempFile metre_profile(
        "time_s,axial_acceleration_m_per_s2,propellant_volume_m3\n0,9.8,3\n50,20,1.5\n", ".csv");
    const std::pair<std::string, std::string> runs[] = {{inch_case.path, inch_profile.path},
                                                        {metre_case.path, metre_profile.path}};
    for (const auto& [path, profile] : runs)
        for (const std::string system : systems) {
            const std::string run = "profile --case " + path + " --profile " + profile +
                                    " --preset coarse --modes 2 -q";
            EXPECT_GT(units::check_csv(run_ok(with(run, system)).out, system, run), 20);
            EXPECT_GT(units::check_json(
                          nlohmann::json::parse(run_ok(with(run + " --format json", system)).out),
                          system, run + " (json)"),
                      20);
        }
}

TEST(EveryCommandUnits, Lagrange) {
    for (const auto& c : both)
        for (const std::string system : systems) {
            const std::string run = "lagrange --case " + c.path + " --fill '" + c.fill +
                                    "' --shapes cases/shapes/rigid-body.toml --modes 2 "
                                    "--preset coarse";
            EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run), 40);
            EXPECT_GT(units::check_csv(run_ok(with(run + " --format csv", system)).out, system,
                                       run + " (csv)"),
                      40);
            const auto j = nlohmann::json::parse(run_ok(with(run + " --format json", system)).out);
            EXPECT_GT(units::check_json(j, system, run + " (json)"), 40);
            const std::string L = system == "us" ? "in" : "m";
            EXPECT_NEAR(j["fill_" + L].get<double>(), in_system(c.fill_m, system),
                        1e-12 * in_system(c.fill_m, system));
            EXPECT_EQ(j["coordinates"][0]["unit"], L); // the rigid translation
        }
}

// The example vehicle (its file in metres, its tanks the Saturn V cases) in both systems, with
// its mode shapes CSV.
TEST(EveryCommandUnits, Vehicle) {
    for (const std::string system : systems) {
        const std::string run =
            "vehicle --model cases/vehicles/example.toml --preset coarse --modes 3 --liquid all";
        EXPECT_GT(units::check_text(run_ok(with(run, system)).out, system, run), 60);
        test::TempFile shapes("", ".csv");
        EXPECT_GT(units::check_csv(
                      run_ok(with(run + " --format csv --shapes " + shapes.path, system)).out,
                      system, run + " (csv)"),
                  40);
        EXPECT_GT(units::check_csv(test::slurp(shapes.path), system, run + " (shapes)"), 100);
        EXPECT_GT(units::check_json(
                      nlohmann::json::parse(run_ok(with(run + " --format json", system)).out),
                      system, run + " (json)"),
                  40);
    }
}

// bench's cylinder is defined in metres (R = 1 m); --units us prints it in inches.
TEST(EveryCommandUnits, Bench) {
    for (const std::string system : systems) {
        const std::string run = "bench --element-orders 1 --sizes 0.3 --repeats 1 --modes 2";
        const auto r = run_ok(with(run, system));
        EXPECT_GT(units::check_text(r.out, system, run), 10);
        EXPECT_NE(r.out.find(system == "us" ? "R = 39.3701 in" : "R = 1 m"), std::string::npos)
            << r.out;
    }
}

// check-table keeps the table's units whatever --units says (user guide, "Units"): the findings'
// columns are declared, their `unit` cells are the table's; the text is the table's words.
TEST(EveryCommandUnits, CheckTableKeepsTheTableUnits) {
    for (const std::string table : {"tables/lwt-lo2-slosh.csv", "tables/lwt-lh2-damping.csv"})
        for (const std::string system : systems) {
            const std::string run = "check-table --table " + table;
            const auto csv = run_ok(with(run + " --format csv", system)).out;
            EXPECT_GT(units::check_csv(csv, "us", run, /*table_units=*/true), 5);
            EXPECT_EQ(csv, run_ok(run + " --format csv").out) << "--units changed " << table;
            EXPECT_GT(units::check_text(run_ok(with(run, system)).out, "us", run), 5);
            const auto j = nlohmann::json::parse(run_ok(with(run + " --format json", system)).out);
            EXPECT_GT(units::check_json(j, "us", run + " (json)"), 5);
        }
}

// The report of each case in each system: every CSV of data/ and its sweep.json, the text of
// report.md and report.html (their tables by column header) and the axis labels and legends of
// every gnuplot script in figures/. The four reports on the coarse preset take 40 to 80 s (the
// inch case's 118 table rows most of it; measured on the shared, loaded machine): a Slow suite.
TEST(SlowEveryCommandUnits, Report) {
    // Quoted as given, not computed: the case's description (free text of the case file) and
    // the table findings of section 8, which keep the published table's units (table order,
    // user guide "Units"): "- [kind] ..." in report.md, a row "| kind | row | column | ..." of
    // the findings table in report.html.
    const std::string findings = R"(^(- \[[a-z-]+\] |\| [a-z-]+ \| [0-9]* \| [a-z_0-9]* \| ))";
    for (const auto& c : both)
        for (const std::string system : systems) {
            const fs::path dir = fs::temp_directory_path() /
                                 ("slosh_units_every_report_" + std::to_string(::getpid()));
            fs::remove_all(dir);
            const std::string run =
                "report --case " + c.path + " --preset coarse -j 2 -q --modes 2";
            run_ok(with(run, system) + " -o " + dir.string());
            int files = 0;
            for (const auto& f : fs::directory_iterator(dir / "data")) {
                const std::string what = run + " " + system + ": " + f.path().filename().string();
                if (f.path().extension() == ".csv")
                    ++files, units::check_csv(test::slurp(f.path().string()), system, what);
                if (f.path().extension() == ".json")
                    ++files,
                        units::check_json(nlohmann::json::parse(test::slurp(f.path().string())),
                                          system, what);
            }
            EXPECT_GE(files, 4) << run;
            const std::string description =
                std::regex_replace(verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/" + c.path).description,
                                   std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
            const std::regex quoted(findings + "|^" + description + "$");
            // Every table row of the report: thousands of numbers for the inch case's 116 fills,
            // hundreds for the cylinder's 17.
            const int at_least = c.path == inch_case.path ? 3000 : 300;
            EXPECT_GT(units::check_text(test::slurp((dir / "report.md").string()), system,
                                        run + " " + system + ": report.md", quoted),
                      at_least);
            EXPECT_GT(
                units::check_text(units::html_text(test::slurp((dir / "report.html").string())),
                                  system, run + " " + system + ": report.html", quoted),
                at_least);
            int labels = 0;
            for (const auto& f : fs::directory_iterator(dir / "figures"))
                if (f.path().extension() == ".gp")
                    labels += units::check_gnuplot(test::slurp(f.path().string()), system,
                                                   run + " " + system + ": " +
                                                       f.path().filename().string());
            EXPECT_GE(labels, 20) << run; // two axes or more on each of the 13 figures
            fs::remove_all(dir);
        }
}

// The checker itself: each kind of gap fails it once.
TEST(EveryCommandUnits, TheCheckerCatchesEveryKindOfMissingUnit) {
    ::testing::TestPartResultArray failures;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ALL_THREADS, &failures);
        units::check_text("title\nfill h = 12.5, radius 3 in\n", "us", "bare number");
        units::check_text("title\nradius 3 m\n", "us", "other system");
        units::check_text("title\n  h [in]  f [Hz]\n  1  2  3\n", "us", "row wider than header");
        units::check_names({"surface_height"}, "si", "undeclared column");
        units::check_names({"surface_height_in"}, "si", "column of the other system");
        units::check_json(nlohmann::json::parse(R"({"a": {"fill_height_m": 1, "kind": 2}})"), "si",
                          "text key holding a number");
        units::check_json(nlohmann::json::parse(R"({"range": "3 in"})"), "si",
                          "string in the other system");
        units::check_csv("kind,surface_height_m\n3,1\n", "si", "number in a text column");
        units::check_csv("kind,table_row\nnote,0\n", "si", "a missing row printed 0");
        // Markdown and HTML tables: a numeric column whose header names no unit, a header in
        // the other system's unit; figure axes likewise.
        units::check_text("title\n| h [in] | slosh mass |\n| --- | --- |\n| 1 | 2 |\n", "us",
                          "md column without unit");
        units::check_text("title\n| h [m] | mode |\n| --- | --- |\n| 1 | 2 |\n", "us",
                          "md column of the other system");
        units::check_text(units::html_text("<p>title</p><table><tr><th>h [in]</th><th>mass</th>"
                                           "</tr>\n<tr><td>1</td><td>2</td></tr></table>"),
                          "us", "html column without unit");
        units::check_gnuplot("set ylabel 'slosh mass'\n", "us", "axis without unit");
        units::check_gnuplot("set xlabel 'fill height h [m]'\n", "us", "axis of the other system");
    }
    EXPECT_EQ(failures.size(), 14);
    if (failures.size() != 14)
        for (int k = 0; k < failures.size(); ++k)
            ADD_FAILURE() << "caught: " << failures.GetTestPartResult(k).message();
    // The same tables and axes with their units pass.
    units::check_text("title\n| h [in] | slosh mass [slug] | diff [slug] (%) | mode |\n"
                      "| --- | --- | --- | --- |\n| 1 | 2 | 0.1 (5) | 2 |\n",
                      "us", "md columns with units");
    units::check_gnuplot("set ylabel 'slosh mass [slug]'\nset xlabel 'h [in]'\n", "us",
                         "axes with units");
}
