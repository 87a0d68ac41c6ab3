// Fills given as volume, mass or percent of capacity through the command line, and sweeps over
// a list of axial accelerations.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli_support.hpp"

using namespace slosh;

// Half a sphere's volume fills it to its centre z = 0 (exact by symmetry); the sphere's capacity
// is 4 pi / 3 m^3.
TEST(FillSelection, ModesAcceptsPercentAndVolumeAndPrintsBoth) {
    const double half = 2.0 * M_PI / 3.0;
    const std::string vol = std::to_string(half) + " m^3";
    const auto r = test::run_slosh("modes --case cases/sphere.toml --fill '50 %' --fill '" + vol +
                                   "' --preset coarse --modes 1 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["fills"].size(), 2u);
    EXPECT_NEAR(j["fills"][0]["fill_height_m"].get<double>(), 0.0, 1e-11);
    EXPECT_EQ(j["fills"][0]["fill_given"], "50 %");
    // std::to_string keeps 6 decimals: the height of that volume is within its rounding.
    EXPECT_NEAR(j["fills"][1]["fill_height_m"].get<double>(), 0.0, 1e-6);
    EXPECT_NEAR(j["fills"][0]["liquid_volume_m3"].get<double>(), half, 1e-9);

    const auto t =
        test::run_slosh("modes --case cases/sphere.toml --fill '50 %' --preset coarse --modes 1");
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_NE(t.out.find("fill 50 %: fill h = "), std::string::npos) << t.out;
}

TEST(FillSelection, ABadFillUnitNamesTheAcceptedQuantities) {
    const auto r = test::run_slosh("sweep --case cases/sphere.toml --fills '3 gal'");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    for (const char* s :
         {"--fills", "gal", "height", "liquid volume", "liquid mass", "percent of capacity"})
        EXPECT_NE(r.err.find(s), std::string::npos) << s << ": " << r.err;
    const auto full = test::run_slosh("modes --case cases/sphere.toml --fill '120 %'");
    EXPECT_EQ(full.status, 2);
    EXPECT_NE(full.err.find("capacity"), std::string::npos) << full.err;
    const auto mixed = test::run_slosh("sweep --case cases/sphere.toml --range '10 %:1 m^3:10 %'");
    EXPECT_EQ(mixed.status, 2);
    EXPECT_NE(mixed.err.find("same quantity"), std::string::npos) << mixed.err;
}

// omega = sqrt(kappa a_x) on one mesh: four times the acceleration doubles every frequency.
TEST(FillSelection, SweepOverAccelerationsScalesTheFrequencyAsTheRoot) {
    const auto r = test::run_slosh(
        "sweep --case cases/sphere.toml --range '20 %:60 %:40 %' --accel '1 g0,4 g0' "
        "--preset coarse --modes 1 -j 1 -q --columns surface_height_m,frequency_1_hz");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream in(r.out);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "axial_acceleration_m_per_s2,surface_height_m,frequency_1_hz");
    std::vector<std::array<double, 3>> rows;
    for (std::string line; std::getline(in, line);) {
        std::array<double, 3> v{};
        std::sscanf(line.c_str(), "%lf,%lf,%lf", &v[0], &v[1], &v[2]);
        rows.push_back(v);
    }
    ASSERT_EQ(rows.size(), 4u);
    for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(rows[k][0], 9.80665, 1e-9);
        EXPECT_NEAR(rows[k + 2][0], 4 * 9.80665, 1e-8);
        EXPECT_DOUBLE_EQ(rows[k][1], rows[k + 2][1]);
        // Printed to 10 significant digits.
        EXPECT_NEAR(rows[k + 2][2] / rows[k][2], 2.0, 1e-9);
    }
}
