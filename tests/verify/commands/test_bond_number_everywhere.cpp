// Issue 35's acceptance "every output that has a_x prints Bo": each command that prints or writes
// the axial acceleration, run on a case with a surface tension, names the Bond number on the
// free-surface radius, and its value is rho a_x R^2 / sigma as this test computes it from the
// numbers it writes into the case file; without a surface tension every text says "no surface
// tension: Bo infinite" and every JSON has bond_number null.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../cli_support.hpp"

using namespace slosh;
namespace fs = std::filesystem;

namespace {

// The case: a flat-bottom cylinder of R = 5 cm, 20 cm tall, water-like liquid of
// 998 kg/m^3 and 72.8 dyn/cm (0.0728 N/m) at 1e-3 g0, contact angle 90 deg (the flat meniscus).
constexpr double rho = 998, sigma = 72.8e-3, g0 = 9.80665, radius = 0.05;
constexpr double case_accel = 1e-3 * g0;

std::string case_text(bool with_surface_tension) {
    return std::string("name = \"bond\"\nlength_unit = \"cm\"\naxial_acceleration = \"1e-3 g0\"\n"
                       "[liquid]\nname = \"water\"\ndensity = \"998 kg/m^3\"\n") +
           (with_surface_tension ? "surface_tension = \"72.8 dyn/cm\"\ncontact_angle = \"90 deg\"\n"
                                 : "") +
           "[fill]\nheights = [5.0]\n"
           "[[segment]]\ntype = \"line\"\nfrom = [0, 0]\nto = [5, 0]\n"
           "[[segment]]\ntype = \"line\"\nto = [5, 20]\n"
           "[[segment]]\ntype = \"line\"\nto = [0, 20]\n";
}

double bond_at(double accel) {
    return rho * accel * radius * radius / sigma;
}

// Bond numbers printed as numbers "Bo = <x>" in a text, in their order.
std::vector<double> printed_bond_numbers(const std::string& text) {
    std::vector<double> out;
    const std::regex re(R"(Bo = ([-+0-9.eE]+) \[-\])");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it)
        out.push_back(std::stod((*it)[1]));
    return out;
}

// The text prints %.6g: six significant digits, half a unit of the last one.
constexpr double six_digits = 5e-6;

void expect_text_bond(const std::string& text, double expected, const std::string& what,
                      std::size_t at_least = 1) {
    const auto bo = printed_bond_numbers(text);
    EXPECT_GE(bo.size(), at_least) << what << ":\n" << text;
    for (double b : bo)
        EXPECT_NEAR(b / expected, 1.0, six_digits) << what;
    // The definition beside it.
    EXPECT_NE(text.find("rho a_x a^2 / sigma"), std::string::npos) << what;
}

const std::string infinite = "no surface tension: Bo infinite";

test::Run run_ok(const std::string& args) {
    const auto r = test::run_slosh(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return r;
}

std::vector<std::string> csv_header(const std::string& csv) {
    std::vector<std::string> h;
    std::stringstream ss(csv.substr(0, csv.find('\n')));
    for (std::string c; std::getline(ss, c, ',');)
        h.push_back(c);
    return h;
}

// The column `name` of a CSV of numbers, row by row.
std::vector<double> csv_column(const std::string& csv, const std::string& name) {
    const auto h = csv_header(csv);
    const auto k = static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
    EXPECT_LT(k, h.size()) << name << " not in " << csv.substr(0, csv.find('\n'));
    std::vector<double> out;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string cell;
        for (std::size_t i = 0; i <= k && std::getline(ss, cell, ','); ++i)
            ;
        out.push_back(std::stod(cell));
    }
    return out;
}

// The JSON prints doubles to round-trip: the ratio is 1 to round-off.
constexpr double json_digits = 1e-12;

} // namespace

TEST(BondNumberEverywhere, ModesSweepProfileLagrangeAndCases) {
    test::TempFile c(case_text(true)), flat(case_text(false));
    const double bo = bond_at(case_accel);
    const std::string fill = " --fill '5 cm' --preset coarse --modes 1";

    auto r = run_ok("modes --case " + c.path + fill + " --orders 1");
    expect_text_bond(r.out, bo, "modes");
    auto j = nlohmann::json::parse(
        run_ok("modes --case " + c.path + fill + " --orders 1 --format json").out);
    EXPECT_NEAR(j["fills"][0]["bond_number"].get<double>() / bo, 1.0, json_digits);

    // sweep at two accelerations: Bo scales with a_x.
    const std::string sweep = "sweep --case " + c.path +
                              " --fills '5 cm' --preset coarse --modes 1 -q -j 1 --accel "
                              "'1e-3 g0,1e-5 g0'";
    const std::vector<double> accels = {1e-3 * g0, 1e-5 * g0};
    const std::string csv = run_ok(sweep + " --format csv").out;
    const auto bo_csv = csv_column(csv, "bond_number");
    ASSERT_EQ(bo_csv.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
        EXPECT_NEAR(bo_csv[k] / bond_at(accels[k]), 1.0, 1e-9) << "sweep csv (%.10g)";
    j = nlohmann::json::parse(run_ok(sweep + " --format json").out);
    for (std::size_t k = 0; k < 2; ++k)
        EXPECT_NEAR(j["rows"][k]["bond_number"].get<double>() / bond_at(accels[k]), 1.0,
                    json_digits);
    // A row's keys are the CSV's columns: the one chosen alone.
    j = nlohmann::json::parse(run_ok(sweep + " --format json --columns lambda").out);
    EXPECT_FALSE(j["rows"][1].contains("bond_number"));

    // profile: each time its own acceleration (1 and 1e-4 g0) at 1e-4 m^3 of liquid.
    test::TempFile profile(
        "time_s,axial_acceleration_g0,propellant_volume_m3\n0,1,1e-4\n10,1e-4,1e-4\n", ".csv");
    const std::string prof =
        "profile --case " + c.path + " --profile " + profile.path + " --preset coarse --modes 1 -q";
    const auto bo_profile = csv_column(run_ok(prof).out, "bond_number");
    ASSERT_EQ(bo_profile.size(), 2u);
    EXPECT_NEAR(bo_profile[0] / bond_at(g0), 1.0, 1e-9);
    EXPECT_NEAR(bo_profile[1] / bond_at(1e-4 * g0), 1.0, 1e-9);
    j = nlohmann::json::parse(run_ok(prof + " --format json").out);
    EXPECT_NEAR(j["rows"][1]["bond_number"].get<double>() / bond_at(1e-4 * g0), 1.0, json_digits);

    const std::string lag = "lagrange --case " + c.path +
                            " --fill '5 cm' --shapes cases/shapes/rigid-body.toml --modes 1 "
                            "--preset coarse";
    expect_text_bond(run_ok(lag).out, bo, "lagrange");
    j = nlohmann::json::parse(run_ok(lag + " --format json").out);
    EXPECT_NEAR(j["bond_number"].get<double>() / bo, 1.0, json_digits);

    expect_text_bond(run_ok("cases --show " + c.path).out, bo, "cases --show");

    // Below 1e-2 g0 with a surface tension: the commands whose values are the flat surface's
    // say so on stderr (naming themselves), those that solve the capillary-gravity modes do not.
    const std::string left_out = "gives the flat-surface model's values, without the surface "
                                 "tension's stiffness";
    for (const auto& [cmd, args] : std::vector<std::pair<std::string, std::string>>{
             {"lagrange", lag},
             {"profile", prof},
             {"export-vtk", "export-vtk --case " + c.path +
                                " --fill '5 cm' --preset coarse "
                                "--modes 1 -o " +
                                (fs::temp_directory_path() /
                                 ("slosh_bond_" + std::to_string(::getpid()) + ".vtu"))
                                    .string()}}) {
        const auto w = run_ok(args);
        EXPECT_NE(w.err.find("slosh " + cmd + " " + left_out), std::string::npos) << w.err;
        EXPECT_NE(w.err.find(cmd == "profile" ? profile.path + ":3" : c.path), std::string::npos)
            << w.err; // the profile's 1e-4 g0 time, on its line 3
    }
    fs::remove(fs::temp_directory_path() / ("slosh_bond_" + std::to_string(::getpid()) + ".vtu"));
    EXPECT_EQ(run_ok("modes --case " + c.path + fill).err.find(left_out), std::string::npos);
    EXPECT_EQ(run_ok(sweep + " --format csv").err.find(left_out), std::string::npos);

    // Without a surface tension: the same words in every text, null in every JSON, and the
    // low-gravity warning where the acceleration is below 1e-2 g0.
    for (const std::string text : {"modes --case " + flat.path + fill,
                                   "lagrange --case " + flat.path +
                                       " --fill '5 cm' --shapes "
                                       "cases/shapes/rigid-body.toml --modes 1 "
                                       "--preset coarse",
                                   "cases --show " + flat.path}) {
        const auto f = run_ok(text);
        EXPECT_NE(f.out.find(infinite), std::string::npos) << text << ":\n" << f.out;
    }
    EXPECT_NE(run_ok("modes --case " + flat.path + fill).err.find("Bo >> 100"), std::string::npos);
    const auto fs = run_ok("sweep --case " + flat.path +
                           " --fills '5 cm' --preset coarse --modes 1 -q -j 1 --accel '1e-4 g0' "
                           "--format json");
    EXPECT_TRUE(nlohmann::json::parse(fs.out)["bond_number"].is_null());
    EXPECT_NE(fs.err.find("Bo >> 100"), std::string::npos) << fs.err;
    const auto fp = run_ok("profile --case " + flat.path + " --profile " + profile.path +
                           " --preset coarse --modes 1 -q --format json");
    EXPECT_TRUE(nlohmann::json::parse(fp.out)["bond_number"].is_null());
    EXPECT_NE(fp.err.find("Bo >> 100"), std::string::npos) << fp.err; // the 1e-4 g0 time
}

// The vehicle: each tank's Bo at the vehicle file's acceleration (over the case's), in the text,
// the JSON and the report; through a flight profile at each time's.
TEST(BondNumberEverywhere, VehicleAndItsFlight) {
    test::TempFile c(case_text(true));
    const std::string vehicle_text =
        "name = \"v\"\nlength_unit = \"m\"\naxial_acceleration = \"0.01 g0\"\n"
        "[[beam]]\nname = \"b\"\nz = [0.0, 0.5]\n"
        "mass_per_length = { unit = \"kg/m\", values = [10, 10] }\n"
        "bending_stiffness = { unit = \"N m^2\", values = [1e6, 1e6] }\nelements = 4\n"
        "[[tank]]\nname = \"t\"\ncase = \"" +
        c.path + "\"\nbeam = \"b\"\nz = 0.1\nfill = \"5 cm\"\nmodes = 2\n";
    test::TempFile v(vehicle_text);
    const double bo = bond_at(0.01 * g0);
    const std::string run = "vehicle --model " + v.path + " --preset coarse --modes 2";
    expect_text_bond(run_ok(run).out, bo, "vehicle");
    auto j = nlohmann::json::parse(run_ok(run + " --format json").out);
    EXPECT_NEAR(j["tanks"][0]["bond_number"].get<double>() / bo, 1.0, json_digits);

    const fs::path dir =
        fs::temp_directory_path() / ("slosh_bond_vehicle_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    run_ok(run + " --report " + dir.string());
    expect_text_bond(test::slurp((dir / "vehicle.html").string()), bo, "vehicle report");
    fs::remove_all(dir);

    test::TempFile flight("time_s,axial_acceleration_g0,t:fill_height_cm\n0,1,5\n10,1e-3,5\n",
                          ".csv");
    const std::string fl = run + " --profile " + flight.path;
    // The coupled modes use the flat-surface ones: said at 1e-3 g0 (the flight's lowest), not at
    // the vehicle file's 1e-2 g0, the limit.
    const std::string left_out = "slosh vehicle gives the flat-surface model's values";
    EXPECT_EQ(run_ok(run).err.find(left_out), std::string::npos);
    const auto said = run_ok(fl).err;
    EXPECT_NE(said.find(c.path + " (tank t): axial acceleration 0.001 g0"), std::string::npos)
        << said;
    EXPECT_NE(said.find(left_out), std::string::npos) << said;
    const auto text = run_ok(fl).out;
    const auto printed = printed_bond_numbers(text);
    ASSERT_EQ(printed.size(), 2u) << text;
    EXPECT_NEAR(printed[0] / bond_at(g0), 1.0, six_digits);
    EXPECT_NEAR(printed[1] / bond_at(1e-3 * g0), 1.0, six_digits);
    const auto bo_csv = csv_column(run_ok(fl + " --format csv").out, "t_bond_number");
    ASSERT_GE(bo_csv.size(), 2u);
    EXPECT_NEAR(bo_csv.front() / bond_at(g0), 1.0, 1e-9);
    EXPECT_NEAR(bo_csv.back() / bond_at(1e-3 * g0), 1.0, 1e-9);
    j = nlohmann::json::parse(run_ok(fl + " --format json").out);
    EXPECT_NEAR(j["times"][1]["tanks"][0]["bond_number"].get<double>() / bond_at(1e-3 * g0), 1.0,
                json_digits);
}

// The tank report: report.md and report.html state Bo beside the acceleration, data/sweep.csv
// and data/sweep.json carry it per fill.
TEST(BondNumberEverywhere, Report) {
    test::TempFile c(case_text(true));
    const fs::path dir =
        fs::temp_directory_path() / ("slosh_bond_report_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    run_ok("report --case " + c.path + " --preset coarse -j 1 -q --modes 1 -o " + dir.string());
    const double bo = bond_at(case_accel);
    expect_text_bond(test::slurp((dir / "report.md").string()), bo, "report.md");
    expect_text_bond(test::slurp((dir / "report.html").string()), bo, "report.html");
    for (double b : csv_column(test::slurp((dir / "data" / "sweep.csv").string()), "bond_number"))
        EXPECT_NEAR(b / bo, 1.0, 1e-9);
    const auto j = nlohmann::json::parse(test::slurp((dir / "data" / "sweep.json").string()));
    ASSERT_FALSE(j["rows"].empty());
    for (const auto& row : j["rows"])
        EXPECT_NEAR(row["bond_number"].get<double>() / bo, 1.0, json_digits);
    fs::remove_all(dir);
}

// A case file at zero gravity: taken with a surface tension (capillarity alone restores; modes
// and sweep solve it as --accel "0 g0" does), refused without one naming the file, its line and
// the field; `slosh lagrange` refuses it (its propellant matrices' slosh stiffness is the
// liquid's weight) in one line.
TEST(BondNumberEverywhere, ZeroGravityCaseFile) {
    auto zero_g = [](bool sigma) {
        std::string t = case_text(sigma);
        const std::string from = "axial_acceleration = \"1e-3 g0\"";
        t.replace(t.find(from), from.size(), "axial_acceleration = \"0 g0\"");
        return t;
    };
    test::TempFile c(zero_g(true)), flat(zero_g(false));
    const auto j =
        nlohmann::json::parse(run_ok("modes --case " + c.path +
                                     " --fill '5 cm' --preset coarse --modes 1 --orders 1 "
                                     "--format json")
                                  .out);
    EXPECT_EQ(j["axial_acceleration_m_per_s2"].get<double>(), 0.0);
    EXPECT_EQ(j["fills"][0]["bond_number"].get<double>(), 0.0);
    const auto& mode = j["fills"][0]["capillary"]["modes"][0];
    EXPECT_GT(mode["omega_rad_per_s"].get<double>(), 0.0);
    EXPECT_TRUE(mode["pendulum_length_m"].is_null());
    const auto sweep = run_ok("sweep --case " + c.path +
                              " --fills '5 cm' --preset coarse "
                              "--modes 1 -q -j 1 --format csv");
    EXPECT_NE(sweep.err.find("zero gravity (a_x = 0)"), std::string::npos) << sweep.err;
    EXPECT_GT(csv_column(sweep.out, "capillary_omega_1_rad_per_s").at(0), 0.0);

    const auto refused = test::run_slosh("modes --case " + flat.path + " --fill '5 cm'");
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find(flat.path + ":3"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("axial_acceleration: zero gravity needs [liquid] surface_tension"),
              std::string::npos)
        << refused.err;
    const auto lag = test::run_slosh("lagrange --case " + c.path +
                                     " --fill '5 cm' --shapes cases/shapes/rigid-body.toml");
    EXPECT_EQ(lag.status, 2);
    EXPECT_NE(lag.err.find(c.path + ": axial_acceleration is 0 (zero gravity)"), std::string::npos)
        << lag.err;
    EXPECT_EQ(std::count(lag.err.begin(), lag.err.end(), '\n'), 1) << lag.err;
    EXPECT_TRUE(lag.out.empty());
}
