// --units on sweep, compare, check-table and report: values convert between the systems,
// check-table keeps the table's units, the report's data/ columns are in the system asked for
// (unit_check.hpp; every command's columns: test_every_command_units.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../cli_support.hpp"
#include "unit_check.hpp"

using namespace slosh;

namespace {

std::vector<std::string> split(const std::string& line) {
    return test::units::split_csv_line(line);
}

int check_columns(const std::vector<std::string>& names, const std::string& system,
                  const std::string& what) {
    return test::units::check_names(names, system, what);
}

} // namespace

// The same fill in the other system: the numbers convert (1 in = 0.0254 m exactly; the CSV's 10
// significant digits).
TEST(UnitsOption, SweepValuesConvertBetweenSystems) {
    const std::string run = "sweep --case cases/cylinder-flat.toml --fills '1 m' --preset coarse "
                            "--modes 1 -j 1 --columns surface_height_";
    const auto si = test::run_slosh(run + "m,slosh_mass_kg --units si");
    const auto us = test::run_slosh(run + "in,slosh_mass_slug --units us");
    ASSERT_EQ(si.status, 0) << si.err;
    ASSERT_EQ(us.status, 0) << us.err;
    const auto vs = split(si.out.substr(si.out.find('\n') + 1));
    const auto vu = split(us.out.substr(us.out.find('\n') + 1));
    constexpr double inch = 0.0254, slug = 14.593902937206364, printed = 1e-9;
    EXPECT_NEAR(std::stod(vu[0]) * inch, std::stod(vs[0]), printed * std::stod(vs[0]));
    EXPECT_NEAR(std::stod(vu[1]) * slug, std::stod(vs[1]), printed * std::stod(vs[1]));
}

TEST(UnitsOption, CheckTableKeepsTheTableUnitsAndRejectsAnUnknownSystem) {
    const std::string run = "check-table --table tables/lwt-lo2-slosh.csv --format csv";
    const auto own = test::run_slosh(run);
    ASSERT_EQ(own.status, 0) << own.err;
    for (const char* system : {"si", "us"}) {
        const auto r = test::run_slosh(run + " --units " + system);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out, own.out) << system;
    }
    const auto bad = test::run_slosh(run + " --units cgs");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--units"), std::string::npos) << bad.err;
}

TEST(UnitsOption, ReportOfAMetreCaseInUsUnits) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("slosh_units_report_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const auto r = test::run_slosh("report --case cases/cylinder-flat.toml --preset coarse -j 1 "
                                   "--modes 2 --units us -o " +
                                   dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    int checked = 0;
    for (const auto& f : std::filesystem::directory_iterator(dir / "data"))
        if (f.path().extension() == ".csv") {
            const std::string text = test::slurp(f.path().string());
            checked += check_columns(split(text.substr(0, text.find('\n'))), "us",
                                     "report " + f.path().filename().string());
        }
    EXPECT_GT(checked, 10);
    std::filesystem::remove_all(dir);
}

// compare's text: each quantity's block and its height column name their unit in brackets, in
// the system asked for; the summary's fill ranges end with the length unit (or say none).
TEST(UnitsOption, CompareTextNamesTheUnitsOfTheSystem) {
    for (const char* system : {"si", "us"}) {
        const auto r = test::run_slosh("compare --case cases/cylinder-flat.toml --fills '1 m' "
                                       "--preset coarse -j 1 --units " +
                                       std::string(system));
        ASSERT_EQ(r.status, 0) << r.err;
        const bool us = std::string(system) == "us";
        const std::string L = us ? "in" : "m", M = us ? "slug" : "kg";
        for (const std::string& header : std::vector<std::string>{
                 "lambda [-]", "slosh_mass [" + M + "]", "slosh_xcg [" + L + "]", "h [" + L + "]"})
            EXPECT_NE(r.out.find(header), std::string::npos) << system << ": " << header;
        std::istringstream in(r.out);
        int ranges = 0;
        for (std::string line; std::getline(in, line);)
            if (line.find(": >1 %: ") != std::string::npos) {
                ++ranges;
                for (const char* cut : {"; >5 %: ", "; >10 %: "}) {
                    const auto at = line.find(cut);
                    ASSERT_NE(at, std::string::npos) << line;
                    const std::string before = line.substr(0, at);
                    EXPECT_TRUE(before.ends_with(" " + L) || before.ends_with("none")) << line;
                }
                EXPECT_TRUE(line.ends_with(" " + L) || line.ends_with("none")) << line;
            }
        EXPECT_GE(ranges, 6) << r.out;
    }
}
