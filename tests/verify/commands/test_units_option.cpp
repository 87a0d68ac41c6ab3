// --units on sweep, compare, check-table and report: every CSV/JSON column of the output is in
// the unit system asked for (a column without a declared unit, or with a unit of the other
// system, fails), on an inch case and on a metre case; check-table keeps the table's units.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../cli_support.hpp"
#include "verify/report/column_names.hpp"

using namespace slosh;

namespace {

// Column unit suffixes of each system (verify/report/column_names.cpp), and those of every
// system: hz, percent.
std::set<std::string> suffixes_of(const std::string& system) {
    std::set<std::string> u = {"hz", "percent"};
    if (system == "us")
        u.insert({"in", "ft3", "slug", "slug_ft2", "lbf_per_ft", "ft_per_s2"});
    else
        u.insert({"m", "m3", "kg", "kg_m2", "n_per_m", "m_per_s2"});
    return u;
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> v;
    std::stringstream ss(line);
    for (std::string s; std::getline(ss, s, ',');)
        v.push_back(s);
    return v;
}

// Fails on an undeclared column or a unit of the other system; returns the columns checked.
int check_columns(const std::vector<std::string>& names, const std::string& system,
                  const std::string& what) {
    const auto allowed = suffixes_of(system);
    for (const auto& n : names) {
        const verify::ColumnUnit u = verify::column_unit(n);
        EXPECT_NE(u.kind, verify::ColumnKind::undeclared) << what << ": column " << n;
        if (u.kind == verify::ColumnKind::with_unit)
            EXPECT_TRUE(allowed.count(u.unit))
                << what << ": column " << n << " is in " << u.unit << ", not in " << system;
    }
    return static_cast<int>(names.size());
}

int check_csv(const std::string& args, const std::string& system) {
    const auto r = test::run_slosh(args + " --format csv --units " + system);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return check_columns(split(r.out.substr(0, r.out.find('\n'))), system, args + " (csv)");
}

int check_json(const std::string& args, const std::string& system) {
    const auto r = test::run_slosh(args + " --format json --units " + system);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::vector<std::string> names;
    for (const auto& [k, v] : j.at("rows").at(0).items())
        names.push_back(k);
    return check_columns(names, system, args + " (json)");
}

} // namespace

TEST(UnitsOption, SweepAndCompareColumnsAreInTheSystemAskedFor) {
    const std::vector<std::string> runs = {
        "sweep --case cases/et-lwt-lo2.toml --fills '300 in' --preset coarse --modes 2 -j 1",
        "sweep --case cases/cylinder-flat.toml --fills '1 m' --accel '1 g0' --preset coarse "
        "--modes 2 -j 1",
        "compare --case cases/et-lwt-lo2.toml --fills '300 in' --preset coarse -j 1",
        "compare --case cases/cylinder-flat.toml --fills '1 m' --preset coarse -j 1"};
    for (const char* system : {"si", "us"})
        for (const auto& run : runs) {
            EXPECT_GT(check_csv(run, system), 5) << run;
            EXPECT_GT(check_json(run, system), 5) << run;
        }
}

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
