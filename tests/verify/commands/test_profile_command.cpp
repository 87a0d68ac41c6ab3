// slosh profile: a tank through a flight profile; omega = sqrt(kappa a_x) at a fixed fill, and
// the illustrative LWT LO2 profile gives the table and the frequency-time figure.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli_support.hpp"

using namespace slosh;
namespace fs = std::filesystem;

namespace {
std::vector<std::vector<double>> csv_rows(const std::string& text,
                                          std::vector<std::string>& header) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    std::stringstream hs(line);
    header.clear();
    for (std::string h; std::getline(hs, h, ',');)
        header.push_back(h);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::vector<double> row;
        for (std::string v; std::getline(ss, v, ',');)
            row.push_back(std::stod(v));
        rows.push_back(row);
    }
    return rows;
}

std::size_t index_of(const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
}
} // namespace

// At a fixed fill the modes (kappa) do not depend on a_x; omega = sqrt(kappa a_x), so the
// frequencies scale as the square root of the acceleration (to the 10 printed digits).
TEST(ProfileCommand, FrequencyScalesAsTheRootOfTheAcceleration) {
    test::TempFile profile(
        "time_s,axial_acceleration_g0,fill_percent\n0,1,50\n10,2,50\n20,4,50\n30,9,50\n", ".csv");
    const auto r = test::run_slosh("profile --case cases/sphere.toml --profile " + profile.path +
                                   " --preset coarse --modes 2");
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> header;
    const auto rows = csv_rows(r.out, header);
    ASSERT_EQ(rows.size(), 4u);
    const std::size_t a = index_of(header, "axial_acceleration_m_per_s2");
    for (const char* col : {"frequency_1_hz", "frequency_2_hz", "frequency_1_error_hz"}) {
        const std::size_t f = index_of(header, col);
        for (std::size_t k = 1; k < rows.size(); ++k)
            EXPECT_NEAR(rows[k][f] / rows[0][f], std::sqrt(rows[k][a] / rows[0][a]), 2e-9)
                << col << " " << k;
    }
    // The slosh mass does not depend on the acceleration.
    const std::size_t m = index_of(header, "slosh_mass_1_kg");
    for (const auto& row : rows)
        EXPECT_DOUBLE_EQ(row[m], rows[0][m]);
}

TEST(ProfileCommand, LwtLo2ExampleGivesTheTableAndTheFigure) {
    const fs::path dir =
        fs::temp_directory_path() / ("slosh_profile_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto r = test::run_slosh(
        "profile --case cases/et-lwt-lo2.toml --profile cases/profiles/et-lwt-lo2-illustrative.csv "
        "--preset coarse --modes 2 -q --plot " +
        (dir / "lo2.png").string() + " -o " + (dir / "lo2.csv").string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> header;
    const auto rows = csv_rows(test::slurp((dir / "lo2.csv").string()), header);
    // 21 times; the last has no propellant left and no free surface.
    ASSERT_EQ(rows.size(), 20u);
    const std::size_t t = index_of(header, "time_s"), mass = index_of(header, "liquid_mass_slug"),
                      f = index_of(header, "frequency_1_hz"),
                      st = index_of(header, "surface_station_in"),
                      acc = index_of(header, "axial_acceleration_ft_per_s2");
    EXPECT_NEAR(rows.front()[acc], 32.174, 1e-3); // 1 g0 (NSTS 08209: g0 = 32.174 ft/s^2)
    EXPECT_NEAR(rows.back()[acc], 2.9 * 32.174, 1e-2);
    for (std::size_t k = 1; k < rows.size(); ++k) {
        EXPECT_GT(rows[k][t], rows[k - 1][t]);
        EXPECT_LT(rows[k][mass], rows[k - 1][mass]);
        EXPECT_GT(rows[k][st], rows[k - 1][st]); // the surface moves aft as the tank drains
        EXPECT_GT(rows[k][f], 0.0);
    }
    // The propellant mass given (1.3198e6 lb = 41021 slug at t = 0) is the liquid mass solved.
    EXPECT_NEAR(rows.front()[mass], 1.3198e6 * 0.45359237 / 14.593902937206364,
                1e-6 * rows.front()[mass]);
    const std::string png = test::slurp((dir / "lo2.png").string());
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_NE(test::slurp((dir / "lo2.gp").string()).find("frequency [Hz]"), std::string::npos);
    fs::remove_all(dir);
}

TEST(ProfileCommand, JsonListsTheTimesWithoutFreeSurface) {
    test::TempFile profile(
        "time_s,axial_acceleration_m_per_s2,propellant_volume_m3\n0,9.80665,2\n5,9.80665,0\n",
        ".csv");
    const auto r = test::run_slosh("profile --case cases/sphere.toml --profile " + profile.path +
                                   " --preset coarse --modes 1 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["rows"].size(), 1u);
    EXPECT_NEAR(j["rows"][0]["liquid_volume_m3"].get<double>(), 2.0, 1e-9);
    ASSERT_EQ(j["skipped"].size(), 1u);
    EXPECT_EQ(j["skipped"][0]["reason"], "tank empty");
}

TEST(ProfileCommand, BadProfilesNameTheFileAndLine) {
    test::TempFile back("time_s,axial_acceleration_g0,propellant_mass_kg\n0,1,100\n-1,1,100\n",
                        ".csv");
    const auto r = test::run_slosh("profile --case cases/sphere.toml --profile " + back.path);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(back.path + ":3"), std::string::npos) << r.err;
    test::TempFile nounit("time_s,axial_acceleration_parsec,propellant_mass_kg\n0,1,100\n", ".csv");
    const auto u = test::run_slosh("profile --case cases/sphere.toml --profile " + nounit.path);
    EXPECT_EQ(u.status, 2);
    EXPECT_NE(u.err.find("parsec"), std::string::npos) << u.err;
    EXPECT_EQ(test::lines(u.err), 1);
}
