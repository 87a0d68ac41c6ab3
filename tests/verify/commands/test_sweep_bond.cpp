// `slosh sweep --accel` across the Bond number (issue 35): from 1 g0 down to 1e-6 g0 and at zero
// gravity on the flat cylinder with a surface tension (cases/cylinder-capillary.toml), the first
// capillary-gravity mode against the closed form omega^2 = (a_x k + sigma k^3 / rho) tanh(k h),
// k = j'_{1,1} / R, beside the flat surface's; the same numbers in CSV, JSON and the text table;
// zero gravity without a NaN, a pendulum or a frequency factor, and saying why.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../cli_support.hpp"
#include "../numeric_csv.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/legacy/bessel.hpp"

using namespace slosh;

namespace {

// cases/cylinder-capillary.toml as its file states it: R = 5 cm, water of 998 kg/m^3 and
// 72.8 dyn/cm, filled to h = 5 cm here; checked against the loaded case below.
constexpr double rho = 998, sigma = 0.0728, radius = 0.05, fill = 0.05, g0 = 9.80665;

const std::string accelerations = "1 g0,1e-1 g0,1e-2 g0,1e-3 g0,1e-4 g0,1e-5 g0,1e-6 g0,0 g0";

std::string sweep(const std::string& format, const std::string& preset = "medium") {
    const auto r = test::run_slosh(
        "sweep --case cases/cylinder-capillary.toml --fills '5 cm' --modes 1 -q -j 1 --preset " +
        preset + " --accel '" + accelerations + "' --format " + format);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
}

std::vector<std::map<std::string, double>> csv_rows(const std::string& csv, int& empty_cells) {
    const auto table = slosh::test::read_numeric_csv(csv);
    empty_cells = table.empty_cells;
    return table.rows;
}

double closed_form_omega(double ax) {
    const double k = verify::bessel_derivative_root(1, 1) / radius;
    return std::sqrt((ax * k + sigma * k * k * k / rho) * std::tanh(k * fill));
}

} // namespace

TEST(SweepBond, CapillaryModeAgainstTheClosedFormAtEveryBondNumber) {
    // The case file's numbers, as this test uses them.
    const verify::TankCase c =
        verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/cylinder-capillary.toml");
    ASSERT_DOUBLE_EQ(c.density, rho);
    ASSERT_NEAR(c.surface_tension, sigma, 1e-15);
    // j'_{1,1} = 1.84118 (Abramowitz and Stegun, Handbook of Mathematical Functions, Table 9.5).
    ASSERT_NEAR(verify::bessel_derivative_root(1, 1), 1.84118, 5e-6);

    int empty = 0;
    const auto rows = csv_rows(sweep("csv"), empty);
    ASSERT_EQ(rows.size(), 8u);
    double last_excess = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        const double ax = r.at("axial_acceleration_m_per_s2");
        EXPECT_NEAR(ax, i < 7 ? g0 * std::pow(10.0, -static_cast<double>(i)) : 0.0, 1e-12 * g0);
        const double bo = rho * ax * radius * radius / sigma;
        EXPECT_NEAR(r.at("bond_number"), bo, 1e-9 * bo);
        // The closed form to 1e-8 (issue 35's acceptance; the medium preset's P2 solution is
        // 1e-9 from it), and within the error estimate printed beside the value.
        const double omega = r.at("capillary_omega_1_rad_per_s"), exact = closed_form_omega(ax);
        EXPECT_NEAR(omega / exact, 1.0, 1e-8) << "a_x " << ax;
        EXPECT_LE(std::abs(omega - exact), r.at("capillary_omega_1_error_rad_per_s")) << ax;
        // The flat surface beside it: omega_flat = sqrt(a_x k tanh(k h)), lambda_1 its factor.
        const double k = verify::bessel_derivative_root(1, 1) / radius;
        const double flat = std::sqrt(ax * k * std::tanh(k * fill));
        EXPECT_NEAR(r.at("flat_omega_1_rad_per_s"), flat, 1e-8 * flat + 1e-15);
        const double lambda_flat = std::sqrt(k * radius * std::tanh(k * fill));
        EXPECT_NEAR(r.at("lambda_1"), lambda_flat, 1e-8 * lambda_flat);
        // The slosh mass's depth from the modal moment: this cylinder's shapes do not depend on
        // Bo, so it is the 1-g closed form d_1 = (2 R / e) tanh(e h / 2 R) (NSTS 08209's "SLOSH
        // XCG FROM SURFACE", physics.md section 3) at every Bo, within its estimate.
        const double e = verify::bessel_derivative_root(1, 1);
        const double d1 = (2 * radius / e) * std::tanh(e * fill / (2 * radius));
        const double depth = r.at("capillary_slosh_depth_1_m");
        EXPECT_NEAR(depth / d1, 1.0, 1e-7) << "a_x " << ax;
        EXPECT_LE(std::abs(depth - d1), r.at("capillary_slosh_depth_1_error_m")) << ax;
        EXPECT_NEAR(r.at("slosh_depth_1_m"), d1, 1e-7 * d1);
        if (ax == 0) {
            // Zero gravity: no frequency factor, no pendulum; omega and the slosh mass given.
            EXPECT_TRUE(std::isnan(r.at("capillary_lambda")));
            EXPECT_TRUE(std::isnan(r.at("capillary_pendulum_length_1_m")));
            EXPECT_TRUE(std::isnan(r.at("capillary_hinge_below_surface_1_m")));
            EXPECT_TRUE(std::isnan(r.at("pendulum_length_1_m")));
            EXPECT_GT(r.at("capillary_slosh_mass_1_kg"), 0.0);
            continue;
        }
        // lambda = omega sqrt(a / a_x), and its excess over the flat one is the capillary
        // stiffness: lambda^2 / lambda_flat^2 - 1 = (k a)^2 / Bo exactly on this cylinder.
        const double lambda = r.at("capillary_lambda");
        EXPECT_NEAR(lambda, omega * std::sqrt(radius / ax), 1e-9 * lambda);
        const double excess = lambda * lambda / (lambda_flat * lambda_flat) - 1;
        // (to 1e-6: the solutions' 1e-9 over an excess of 1e-2 at Bo = 336)
        EXPECT_NEAR(excess * bo / (k * radius * k * radius), 1.0, 1e-6) << "Bo " << bo;
        // It tends to the flat value as Bo grows: the rows run down in Bo, the excess up; within
        // 1 % at 1 g0 (Bo = 336).
        if (i == 0)
            EXPECT_LT(std::sqrt(1 + excess) - 1, 0.01);
        else
            EXPECT_GT(excess, last_excess);
        last_excess = excess;
        EXPECT_NEAR(r.at("capillary_pendulum_length_1_m"), ax / (omega * omega),
                    1e-8 * ax / (omega * omega));
        EXPECT_NEAR(r.at("capillary_hinge_below_surface_1_m"),
                    depth - r.at("capillary_pendulum_length_1_m"), 1e-9 * radius);
    }
    // Only the zero-gravity row's undefined values are empty: frequency factor and its error,
    // both pendulums and both hinges.
    EXPECT_EQ(empty, 6);
}

TEST(SweepBond, JsonAndTableHoldTheCsvNumbers) {
    int empty = 0;
    const auto rows = csv_rows(sweep("csv", "coarse"), empty);
    const auto j = nlohmann::json::parse(sweep("json", "coarse"));
    ASSERT_EQ(j["rows"].size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (const auto& [name, v] : rows[i]) {
            const auto& x = j["rows"][i][name];
            if (std::isnan(v))
                EXPECT_TRUE(x.is_null()) << name;
            else // the CSV's 10 significant digits
                EXPECT_NEAR(x.get<double>(), v, 1e-9 * std::abs(v) + 1e-300) << name;
        }
    EXPECT_NE(j["zero_gravity"].get<std::string>().find("a pendulum's only restoring force is "
                                                        "its weight"),
              std::string::npos);
    // The text table: a header of the column names, a line per row, 7 digits, "-" where empty.
    const std::string table = sweep("table", "coarse");
    std::istringstream in(table);
    std::string line;
    std::getline(in, line); // the error-estimate sentence
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string n; hs >> n;)
        names.push_back(n);
    ASSERT_EQ(names.size(), rows[0].size());
    for (const auto& row : rows) {
        ASSERT_TRUE(std::getline(in, line));
        std::stringstream ss(line);
        for (const auto& n : names) {
            std::string cell;
            ss >> cell;
            if (std::isnan(row.at(n)))
                EXPECT_EQ(cell, "-") << n;
            else
                EXPECT_NEAR(std::stod(cell), row.at(n), 5e-7 * std::abs(row.at(n)) + 1e-300) << n;
        }
    }
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line.rfind("zero gravity (a_x = 0):", 0), 0u) << line;
    const std::regex not_a_number(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
    for (const std::string& text : {table, j.dump()})
        EXPECT_FALSE(std::regex_search(text, not_a_number)) << text;
}

TEST(SweepBond, ZeroGravityNeedsASurfaceTensionAndSaysWhyInTheCsv) {
    auto r = test::run_slosh("sweep --case cases/cylinder-capillary.toml --fills '5 cm' --modes 1 "
                             "-q --preset coarse --accel '0 g0'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("no pendulum length"), std::string::npos) << r.err;
    r = test::run_slosh("sweep --case cases/cylinder-flat.toml --fills '1 m' --modes 1 -q "
                        "--preset coarse --accel '1 g0,0 g0'");
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("--accel"), std::string::npos) << r.err;
}
