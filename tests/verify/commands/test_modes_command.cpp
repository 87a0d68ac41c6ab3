// slosh modes end to end, and every class of bad input: one line on stderr naming the problem,
// a non-zero exit, and no output file left behind.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli_support.hpp"
#include "../numeric_csv.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/capillary_annulus.hpp"
#include "verify/legacy/cylinder_damping.hpp"
#include "verify/legacy/damping_correlations.hpp"

using namespace slosh;

namespace {
const std::string cylinder_case = R"(name = "c"
length_unit = "in"
[[segment]]
type = "line"
from = [0, 0]
to = [10, 0]
[[segment]]
type = "line"
to = [10, 30]
[[segment]]
type = "line"
to = [0, 30]
)";

void expect_clean_failure(const std::string& args, const std::string& needle) {
    const std::string out = (std::filesystem::temp_directory_path() / "slosh_never_written.json").string();
    std::filesystem::remove(out);
    const auto r = test::run_slosh(args + " -o " + out);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
}
} // namespace

TEST(ModesCommand, JsonMatchesTheExactCylinderInTheCaseUnits) {
    test::TempFile f(cylinder_case);
    const auto r = test::run_slosh("modes --case " + f.path + " --fill '10 in' --orders 1 --modes 2 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    // The case is in inches: so are the JSON's keys and values (R = 10 in).
    const double R = 10 * 0.0254;
    const auto& fill = j["fills"][0];
    EXPECT_NEAR(fill["surface_radius_in"].get<double>(), 10.0, 1e-13);
    const double kappa = fill["modes"][0]["kappa_per_in"].get<double>() / 0.0254;
    EXPECT_NEAR(kappa / verify::cylinder_kappa(1, 1, R, R) - 1, 0, 1e-7);
    const double lambda = fill["modes"][0]["lambda"].get<double>();
    EXPECT_NEAR(lambda, std::sqrt(kappa * R), 1e-14);
    EXPECT_NEAR(fill["modes"][0]["omega_rad_per_s"].get<double>(), std::sqrt(kappa * 9.80665), 1e-12);
}

TEST(ModesCommand, TableNamesEveryUnit) {
    const auto r = test::run_slosh("modes --case cases/cylinder-flat.toml --fill '1 m' --modes 1");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* u : {"kappa [1/m]", "lambda [-]", "omega [rad/s]", "f [Hz]", "m/s^2"})
        EXPECT_NE(r.out.find(u), std::string::npos) << u;
}

TEST(ModesCommand, WritesMeshFiles) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string vtu = (dir / "slosh_test.vtu").string(), msh = (dir / "slosh_test.msh").string();
    const auto r = test::run_slosh("modes --case cases/cylinder-flat.toml --fill '1 m' --vtu " + vtu + " --msh " + msh);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(test::slurp(vtu).find("phi_m1_n1_per_m"), std::string::npos);
    EXPECT_NE(test::slurp(msh).find("$Elements"), std::string::npos);
    std::filesystem::remove(vtu);
    std::filesystem::remove(msh);
}

TEST(BadInput, FillOutsideTheTank) {
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '5 m'", "above the tank top");
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '-1 m'", "below the tank bottom");
}

TEST(BadInput, CrossingContour) {
    test::TempFile f("unit m\n0 0\n1 0\n0.2 1\n1 1.2\n0.5 -0.5\n0 2\n", ".txt");
    expect_clean_failure("modes --contour " + f.path + " --fill '0.5 m'", "crosses or touches itself");
}

TEST(BadInput, EmptyFile) {
    test::TempFile f("");
    expect_clean_failure("modes --case " + f.path + " --fill '1 m'", "missing field 'name'");
    test::TempFile g("", ".txt");
    expect_clean_failure("modes --contour " + g.path + " --fill '1 m'", "at least two points");
}

TEST(BadInput, MalformedFiles) {
    test::TempFile toml("name = \"x\"\nlength_unit = \"m\"\n[[segment]\ntype = 1\n");
    expect_clean_failure("modes --case " + toml.path + " --fill '1 m'", toml.path + ":3");
    test::TempFile seg(cylinder_case + "[[segment]]\ntype = \"spline\"\nto = [0, 1]\n");
    expect_clean_failure("modes --case " + seg.path + " --fill '1 in'", "unknown segment type 'spline'");
    test::TempFile txt("unit m\n0 0\n1 zero\n", ".txt");
    expect_clean_failure("modes --contour " + txt.path + " --fill '1 m'", txt.path + ":3");
    expect_clean_failure("modes --case does/not/exist.toml --fill '1 m'", "does/not/exist.toml");
}

TEST(BadInput, UnknownUnit) {
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '1 furlong'", "unknown fill unit 'furlong'");
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '1'", "has no unit");
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '1 m' --accel '3 parsec'",
                         "unknown acceleration unit");
    test::TempFile f("name = \"x\"\nlength_unit = \"cubit\"\n");
    expect_clean_failure("modes --case " + f.path + " --fill '1 m'", "unknown length unit 'cubit'");
}

TEST(BadInput, NotANumber) {
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill 'nan m'", "not a finite number");
    test::TempFile f("unit m\n0 0\n1 nan\n1 1\n0 1\n", ".txt");
    expect_clean_failure("modes --contour " + f.path + " --fill '0.5 m'", "not a finite number");
    test::TempFile g(cylinder_case + "[[segment]]\ntype = \"line\"\nto = [nan, 1]\n");
    expect_clean_failure("modes --case " + g.path + " --fill '1 in'", "not finite");
}

TEST(BadInput, NumericalFailureIsReported) {
    // More modes than the free surface has unknowns: reported, not a silent short list.
    expect_clean_failure("modes --case cases/cylinder-flat.toml --fill '1 m' --preset coarse --modes 500",
                         "numerical failure");
}

TEST(ModesCommand, DampingColumnsOfTheBaffledCylinder) {
    // cases/cylinder-baffled.toml at 3 m: the Stokes-layer column against the closed form of
    // docs/theory.md (1e-4: the medium preset's tangential derivative on the wall), the baffle
    // column against Miles's relation summed over the two baffles (4 %: the narrow-baffle
    // approximation, bounded in tests/fem/test_damping.cpp).
    const auto r =
        test::run_slosh("modes --case " + std::string(SLOSH_SOURCE_DIR) +
                        "/cases/cylinder-baffled.toml --fill '3 m' --modes 1 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["damping_method"], "stokes-layer+baffles");
    const auto& md = j["fills"][0]["modes"][0];
    const double R = 1.0, h = 3.0, nu = 1.0e-6, w = 0.1;
    const double omega = std::sqrt(verify::cylinder_kappa(1, 1, R, h) * 9.80665);
    const double wall =
        0.5 * std::sqrt(nu / (2 * omega)) * verify::cylinder_wall_factor(1, 1, R, h);
    EXPECT_NEAR(md["damping_ratio_wall"].get<double>(), wall, 1e-4 * wall);
    double miles = 0;
    for (double d : {1.0, 0.4})
        miles += verify::miles_ring_baffle_decrement(d, w, R) / (2 * M_PI);
    EXPECT_NEAR(md["damping_ratio_baffles"].get<double>(), miles, 0.04 * miles);
    EXPECT_DOUBLE_EQ(md["damping_ratio"].get<double>(),
                     md["damping_ratio_wall"].get<double>() +
                         md["damping_ratio_baffles"].get<double>());
    // The original, amplitude-dependent form with 2 cm at the wall: (eta/R)^(1/2) of it.
    const auto ra =
        test::run_slosh("modes --case " + std::string(SLOSH_SOURCE_DIR) +
                        "/cases/cylinder-baffled.toml --fill '3 m' --modes 1 --format json "
                        "--wave-amplitude '2 cm'");
    ASSERT_EQ(ra.status, 0) << ra.err;
    const auto ja = nlohmann::json::parse(ra.out);
    EXPECT_NEAR(ja["fills"][0]["modes"][0]["damping_ratio_baffles"].get<double>(),
                md["damping_ratio_baffles"].get<double>() * std::sqrt(0.02), 1e-12);
}

// Every output with the acceleration prints the Bond number on the free-surface radius: the
// 10 in cylinder with a liquid of 1000 kg/m^3 and 0.0728 N/m at 1e-3 g0 has
// Bo = 1000 * 9.80665e-3 * 0.254^2 / 0.0728 = 8.6906. Without a surface tension it is infinite,
// and below 1e-2 g0 the flat-surface model's assumption is stated on stderr.
TEST(ModesCommand, PrintsTheBondNumberAndWarnsAtLowGravityWithoutSurfaceTension) {
    const std::string capillary =
        "name = \"c\"\nlength_unit = \"in\"\n[liquid]\nname = \"water\"\ndensity = \"1000 "
        "kg/m^3\"\nsurface_tension = \"0.0728 N/m\"\n" +
        cylinder_case.substr(cylinder_case.find("[[segment]]"));
    test::TempFile f(capillary);
    const double bo = 1000 * 9.80665e-3 * 0.254 * 0.254 / 0.0728;
    auto r =
        test::run_slosh("modes --case " + f.path +
                        " --fill '10 in' --orders 1 --modes 1 --format json --accel '1e-3 g0'");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["fills"][0]["bond_number"].get<double>() / bo, 1.0, 1e-12);
    EXPECT_NEAR(j["surface_tension_lbf_per_in"].get<double>(), 0.0728 / 175.12683524647638, 1e-15);
    EXPECT_TRUE(r.err.empty()) << r.err; // a surface tension is given: no warning
    r = test::run_slosh("modes --case " + f.path +
                        " --fill '10 in' --orders 1 --modes 1 --accel '1e-3 g0'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Bond number Bo = 8.69"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("surface tension 0.000415699 lbf/in"), std::string::npos) << r.out;

    test::TempFile flat(cylinder_case);
    r = test::run_slosh("modes --case " + flat.path +
                        " --fill '10 in' --orders 1 --modes 1 --accel '1e-4 g0'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Bo >> 100"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("no surface tension: Bo infinite"), std::string::npos) << r.out;
    r = test::run_slosh("modes --case " + flat.path +
                        " --fill '10 in' --orders 1 --modes 1 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err; // 1 g0: no warning
    EXPECT_TRUE(nlohmann::json::parse(r.out)["fills"][0]["bond_number"].is_null());
}

namespace {

// A strict reader of the meniscus CSV: the header as written, every row six fields, each field a
// whole finite number (strtod to the field's end), nothing else.
std::vector<std::array<double, 6>> read_meniscus_csv(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "s_m,r_m,z_m,psi_rad,k1_per_m,k2_per_m");
    std::vector<std::array<double, 6>> rows;
    while (std::getline(in, line)) {
        std::array<double, 6> row{};
        std::size_t start = 0;
        for (int k = 0; k < 6; ++k) {
            const std::size_t end = k < 5 ? line.find(',', start) : line.size();
            EXPECT_NE(end, std::string::npos) << line;
            if (end == std::string::npos)
                return rows;
            const std::string field = line.substr(start, end - start);
            char* stop = nullptr;
            row[static_cast<std::size_t>(k)] = std::strtod(field.c_str(), &stop);
            EXPECT_TRUE(!field.empty() && *stop == '\0') << "field '" << field << "' in " << line;
            EXPECT_TRUE(std::isfinite(row[static_cast<std::size_t>(k)])) << line;
            start = end + 1;
        }
        EXPECT_EQ(line.find(',', line.rfind(',') + 1), std::string::npos);
        rows.push_back(row);
    }
    return rows;
}

} // namespace

// cases/cylinder-meniscus.toml (R = 5 cm, 30 deg, 1e-4 g0): the curved meniscus's modes with the
// Bond number, apex height and contact point in text and JSON, and its shape as CSV: from the
// apex (z = the JSON's apex height) to the contact point on the wall (r = R), where the vertical
// wall's contact angle makes psi = 90 deg - 30 deg.
TEST(ModesCommand, CurvedMeniscusPrintsItsShapeAndWritesItsCsv) {
    const std::string csv = (std::filesystem::temp_directory_path() /
                             ("slosh_meniscus_" + std::to_string(::getpid()) + ".csv"))
                                .string();
    const std::string args =
        "modes --case cases/cylinder-meniscus.toml --fill '5 cm' --orders 0,1 --modes 2 --preset "
        "coarse";
    auto r = test::run_slosh(args + " --format json --meniscus-csv " + csv);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& c = j["fills"][0]["capillary"];
    EXPECT_EQ(c["meniscus"], "curved");
    const double bo = 998 * 9.80665e-4 * 0.05 * 0.05 / 0.0728;
    EXPECT_NEAR(c["bond_number"].get<double>() / bo, 1.0, 1e-12);
    const double apex = c["apex_height_m"].get<double>();
    EXPECT_NEAR(c["contact_radius_m"].get<double>(), 0.05, 1e-12);
    EXPECT_GT(c["contact_height_m"].get<double>(), apex); // a wetting meniscus rises at the wall
    EXPECT_NEAR(c["flat_surface_height_m"].get<double>(), 0.05, 1e-9);
    EXPECT_EQ(c["modes"].size(), 4u);
    const auto rows = read_meniscus_csv(test::slurp(csv));
    ASSERT_EQ(rows.size(), 201u);
    EXPECT_EQ(rows.front()[0], 0.0);
    EXPECT_EQ(rows.front()[1], 0.0);
    EXPECT_NEAR(rows.front()[2], apex, 1e-15);
    for (std::size_t k = 1; k < rows.size(); ++k)
        EXPECT_GT(rows[k][0], rows[k - 1][0]) << k;
    EXPECT_NEAR(rows.back()[0], c["contact_arc_length_m"].get<double>(), 1e-15);
    EXPECT_NEAR(rows.back()[1], 0.05, 1e-12);
    EXPECT_NEAR(rows.back()[2], c["contact_height_m"].get<double>(), 1e-15);
    EXPECT_NEAR(rows.back()[3], 60 * M_PI / 180, 1e-9);
    std::filesystem::remove(csv);

    // The text prints the same values in the case's unit system (SI: a case in cm prints m), at
    // 6 digits.
    auto g6 = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", v);
        return std::string(b);
    };
    r = test::run_slosh(args);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const std::string& s :
         {std::string("curved meniscus"), "Bond number Bo = " + g6(bo) + " [-]",
          "apex height " + g6(apex) + " m",
          "contact point r = 0.05 m, z = " + g6(c["contact_height_m"].get<double>()) + " m"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
    // A case without a surface tension has no meniscus to write.
    r = test::run_slosh("modes --case cases/cylinder-flat.toml --fill '1 m' --meniscus-csv " + csv);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--meniscus-csv"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(csv));
}

// cases/annulus-capillary.toml (a central column, r = 2.5 to 5 cm, 90 deg, 1e-3 g0) as its file
// states it: `modes` prints the capillary rows of the annular surface with both lines, and the
// cross-product roots' omega^2 (verify/legacy/capillary_annulus) to 1e-5 at the medium preset
// (P3; measured at most 4.8e-6, at m = 0, n = 2, whose error is the largest of these at P2 too);
// `sweep`'s capillary columns give the first m = 1 omega^2 to the same bound, with gravity and
// at zero gravity.
TEST(ModesCommand, AnnularCasePrintsItsCapillaryRowsAndBothLines) {
    const verify::CapillaryAnnulus exact{0.025, 0.05, 0.05, 998, 9.80665e-3, 0.0728};
    const std::string args = "modes --case cases/annulus-capillary.toml --fill '5 cm' --orders "
                             "0,1 --modes 2 --preset medium";
    auto r = test::run_slosh(args + " --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& c = j["fills"][0]["capillary"];
    EXPECT_EQ(c["meniscus"], "flat");
    ASSERT_EQ(c["contact_lines"].size(), 2u);
    EXPECT_NEAR(c["contact_lines"][0]["radius_m"].get<double>(), 0.05, 1e-12);
    EXPECT_NEAR(c["contact_lines"][1]["radius_m"].get<double>(), 0.025, 1e-12);
    ASSERT_EQ(c["modes"].size(), 4u);
    for (const auto& md : c["modes"]) {
        const double w = md["omega_rad_per_s"].get<double>();
        EXPECT_NEAR(w * w / verify::annulus_free_omega2(exact, md["m"], md["n"]), 1.0, 1e-5) << md;
    }
    r = test::run_slosh(args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("flat meniscus, contact angle 90 deg, free contact lines, annular "
                         "surface, wall curvature 0 1/m at r = 0.05 m, 0 1/m at r = 0.025 m"),
              std::string::npos)
        << r.out;
    r = test::run_slosh("sweep --case cases/annulus-capillary.toml --fills '5 cm' --modes 1 -q -j "
                        "1 --preset medium --accel '1e-3 g0,0 g0' --format csv");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = test::read_numeric_csv(r.out).rows;
    ASSERT_EQ(rows.size(), 2u);
    for (const auto& row : rows) {
        const double ax = row.at("axial_acceleration_m_per_s2");
        verify::CapillaryAnnulus at = exact;
        at.axial_acceleration = ax;
        const double w = row.at("capillary_omega_1_rad_per_s");
        EXPECT_NEAR(w * w / verify::annulus_free_omega2(at, 1, 1), 1.0, 1e-5) << ax;
    }
}
