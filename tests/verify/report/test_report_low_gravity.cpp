// The report's low-gravity section (issue 35, items 4 and 5): for a case with a surface tension,
// the figure of the capillary-gravity frequency factor against the Bond number, replayed by
// gnuplot (figure_check.hpp): what it plots is the CSV of `slosh sweep --accel` with the same
// settings, no point lies beyond its axes, its log axes read as powers of ten, its text is
// readable in print; and zero gravity is in the section with its frequency and slosh mass and
// why it has no pendulum, with no NaN or infinity anywhere in the report.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "../cli_support.hpp"
#include "../numeric_csv.hpp"
#include "figure_check.hpp"

namespace fs = std::filesystem;
namespace figures = slosh::test::figures;
using slosh::test::slurp;

namespace {

const fs::path scratch =
    fs::temp_directory_path() / ("slosh_test_low_gravity_" + std::to_string(::getpid()));

// The report of the capillary cylinder at one fill, and the sweep command a user would run for
// the same numbers: the report's orders (0, 1, 2), modes, preset and fill.
const std::string settings = " --preset coarse --modes 1";
const std::string accels = "1 g0,1e-1 g0,1e-2 g0,1e-3 g0,1e-4 g0,1e-5 g0,1e-6 g0";

std::map<std::string, std::vector<double>> csv_columns(const std::string& csv) {
    const auto table = slosh::test::read_numeric_csv(csv);
    std::map<std::string, std::vector<double>> out;
    for (const auto& row : table.rows)
        for (const auto& [name, value] : row)
            out[name].push_back(value);
    return out;
}

// A NaN or an infinity as printf or a JSON writer would spell it, as a word.
const std::regex not_a_number(R"(\b(nan|inf|infinity)\b)", std::regex::icase);

} // namespace

TEST(ReportLowGravity, TheFigurePlotsTheSweepAndHidesNoPoint) {
    const fs::path dir = scratch / "report";
    fs::remove_all(dir);
    const auto r = slosh::test::run_slosh("report --case cases/cylinder-capillary.toml --fills "
                                          "'5 cm' -q -j 1" +
                                          settings + " -o " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto sweep = slosh::test::run_slosh(
        "sweep --case cases/cylinder-capillary.toml --fills '5 cm' --orders 0,1,2 -q -j 1" +
        settings + " --accel '" + accels + "' --format csv");
    ASSERT_EQ(sweep.status, 0) << sweep.err;
    // The report's data file is the sweep's CSV.
    EXPECT_EQ(slurp((dir / "data" / "bond_sweep.csv").string()), sweep.out);
    const auto cols = csv_columns(sweep.out);
    const auto& bo = cols.at("bond_number");
    ASSERT_EQ(bo.size(), 7u);

    const std::string script = slurp((dir / "figures" / "bond_sweep.gp").string());
    // gnuplot's table prints the points in the axes' formats (one digit on these log axes): the
    // replay prints them in full, the figure otherwise as drawn.
    const std::string full =
        std::regex_replace(script, std::regex("set format (x|y) '[^']*'"), "set format $1 '%.17g'");
    ASSERT_NE(full, script);
    const auto plots = figures::replay(full, dir, scratch / "replay");
    ASSERT_EQ(plots.size(), 1u);
    const auto& p = plots[0];
    EXPECT_EQ(figures::points_beyond(p), 0);
    EXPECT_EQ(figures::points_said_beyond(script), 0);
    // Two curves: the capillary lambda and the flat surface's, each a point per acceleration,
    // at the sweep's (Bo, lambda) as the CSV prints them; the CSV's header line is gnuplot's one
    // undefined point ("u", not drawn).
    ASSERT_EQ(p.curves.size(), 2u);
    const std::vector<double>* y[] = {&cols.at("capillary_lambda"), &cols.at("lambda_1")};
    for (std::size_t c = 0; c < 2; ++c) {
        std::vector<std::vector<std::string>> drawn;
        for (const auto& row : p.curves[c].rows)
            if (row.back() != "u")
                drawn.push_back(row);
        ASSERT_EQ(drawn.size(), bo.size()) << p.curves[c].clause;
        for (std::size_t i = 0; i < bo.size(); ++i) {
            EXPECT_EQ(drawn[i].back(), "i"); // in range
            EXPECT_DOUBLE_EQ(std::stod(drawn[i][0]), bo[i]);
            EXPECT_DOUBLE_EQ(std::stod(drawn[i][1]), (*y[c])[i]);
        }
    }
    // Log axes labelled 1e-8, not 0.00000001; both axes logarithmic.
    for (const char* axis : {"x", "y"}) {
        EXPECT_NE(script.find(std::string("set logscale ") + axis + "\n"), std::string::npos);
        EXPECT_NE(script.find(std::string("set format ") + axis + " '%.0te%T'"), std::string::npos);
    }
    for (double pt : figures::printed_font_points(script))
        EXPECT_GE(pt, 7.0); // the floor the other figures keep (test_report_figures.cpp)

    // Zero gravity: its row and the reason there is no pendulum, in both documents; a data file
    // as `slosh sweep --accel '0 g0'` writes it; no NaN or infinity anywhere.
    const auto zero = slosh::test::run_slosh(
        "sweep --case cases/cylinder-capillary.toml --fills '5 cm' --orders 0,1,2 -q -j 1" +
        settings + " --accel '0 g0' --format csv");
    EXPECT_EQ(slurp((dir / "data" / "zero_gravity.csv").string()), zero.out);
    const auto z = csv_columns(zero.out);
    for (const char* doc : {"report.md", "report.html"}) {
        const std::string text = slurp((dir / doc).string());
        EXPECT_NE(text.find("a pendulum's only restoring force is its weight"), std::string::npos)
            << doc;
        // The zero-gravity row: a_x 0, Bo 0, no capillary lambda.
        EXPECT_NE(text.find(std::string(doc) == "report.md" ? "| 0 | 0 | - |"
                                                            : "<td>0</td><td>0</td><td>-</td>"),
                  std::string::npos)
            << doc;
        EXPECT_FALSE(std::regex_search(text, not_a_number)) << doc;
    }
    EXPECT_GT(z.at("capillary_omega_1_rad_per_s").at(0), 0.0);
    EXPECT_GT(z.at("capillary_slosh_mass_1_kg").at(0), 0.0);
    EXPECT_GT(z.at("capillary_slosh_depth_1_m").at(0), 0.0);
    // At 90 deg on the cylinder's wall the meniscus is flat at every Bo: said, not drawn.
    EXPECT_FALSE(fs::exists(dir / "data" / "meniscus.csv"));
    EXPECT_FALSE(fs::exists(dir / "figures" / "meniscus.gp"));
    EXPECT_NE(slurp((dir / "report.md").string())
                  .find("the static meniscus is the flat surface at every Bond number"),
              std::string::npos);
    for (const auto& e : fs::directory_iterator(dir / "data")) {
        EXPECT_FALSE(std::regex_search(slurp(e.path().string()), not_a_number)) << e.path();
    }
    fs::remove_all(scratch);
}

// A case without a surface tension has no such section, figure or data.
TEST(ReportLowGravity, NoSectionWithoutASurfaceTension) {
    const fs::path dir = scratch / "flat";
    fs::remove_all(dir);
    const auto r = slosh::test::run_slosh(
        "report --case cases/cylinder-flat.toml --fills '1 m' -q -j 1 --preset coarse --modes 1 "
        "-o " +
        dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "figures" / "bond_sweep.gp"));
    EXPECT_FALSE(fs::exists(dir / "data" / "bond_sweep.csv"));
    EXPECT_EQ(slurp((dir / "report.md").string()).find("Low gravity"), std::string::npos);
    fs::remove_all(scratch);
}

// A curved meniscus (cases/cylinder-meniscus.toml: R = 5 cm, water, 30 deg) in the report's
// low-gravity section: data/meniscus.csv holds the static meniscus at 1, 1e-2, 1e-4, 1e-6 g0 and
// zero gravity, the figure draws exactly those points (replayed by gnuplot, none beyond its
// axes), the zero-gravity shape is the spherical cap of radius R / cos(30 deg) centred on the
// axis, and the 1 g0 wall rise is the capillary-length formula l_c sqrt(2 (1 - sin theta))
// within l_c / R (docs/theory.md, "Checks" of the static meniscus).
TEST(ReportLowGravity, TheStaticMeniscusIsDrawnAtTheSweepsAccelerations) {
    const fs::path dir = scratch / "meniscus";
    fs::remove_all(dir);
    const auto r = slosh::test::run_slosh("report --case cases/cylinder-meniscus.toml --fills "
                                          "'5 cm' -q -j 1" +
                                          settings + " -o " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = slurp((dir / "data" / "meniscus.csv").string());
    const auto cols = csv_columns(csv);
    ASSERT_EQ(cols.size(), 10u);
    // The case file's numbers: R = 5 cm, 998 kg/m^3, 72.8 dyn/cm, 30 deg.
    constexpr double R = 0.05, rho = 998, sigma = 0.0728, theta = M_PI / 6, g0 = 9.80665;
    const auto &r0 = cols.at("r_5_m"), &z0 = cols.at("z_5_m");
    const double cap = R / std::cos(theta), centre = z0.front() + cap;
    for (std::size_t i = 0; i < r0.size(); ++i) // the CSV's 10 significant digits
        EXPECT_NEAR(std::hypot(r0[i], z0[i] - centre), cap, 1e-9) << i;
    EXPECT_NEAR(r0.back(), R, 1e-10);
    const auto& z1 = cols.at("z_1_m");
    const double lc = std::sqrt(sigma / (rho * g0));
    const double rise = z1.back() - z1.front();
    EXPECT_NEAR(rise / (lc * std::sqrt(2 * (1 - std::sin(theta)))), 1.0, lc / R);
    // The rise grows as Bo falls, curve by curve.
    for (int k = 1; k < 5; ++k) {
        const auto& a = cols.at("z_" + std::to_string(k) + "_m");
        const auto& b = cols.at("z_" + std::to_string(k + 1) + "_m");
        EXPECT_LT(a.back() - a.front(), b.back() - b.front()) << k;
    }
    const std::string script = slurp((dir / "figures" / "meniscus.gp").string());
    const auto plots = figures::replay(script, dir, scratch / "replay_meniscus");
    ASSERT_EQ(plots.size(), 1u);
    EXPECT_EQ(figures::points_beyond(plots[0]), 0);
    ASSERT_EQ(plots[0].curves.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        const auto& rk = cols.at("r_" + std::to_string(k + 1) + "_m");
        const auto& zk = cols.at("z_" + std::to_string(k + 1) + "_m");
        std::size_t i = 0;
        for (const auto& row : plots[0].curves[k].rows) {
            if (row.back() == "u")
                continue; // the header line
            ASSERT_LT(i, rk.size());
            EXPECT_NEAR(std::stod(row[0]), rk[i], 1e-6 * R) << k;
            EXPECT_NEAR(std::stod(row[1]), zk[i], 1e-6 * R) << k;
            ++i;
        }
        EXPECT_EQ(i, rk.size()) << k;
    }
    for (double pt : figures::printed_font_points(script))
        EXPECT_GE(pt, 7.0);
    EXPECT_NE(slurp((dir / "report.html").string()).find("data/meniscus.csv"), std::string::npos);
    fs::remove_all(scratch);
}
