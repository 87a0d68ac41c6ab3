// Every case in cases/ loads, meshes and solves at its fill levels; the External Tank cases
// reproduce their tables' volume and radius columns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../cli_support.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/cases/tank_case.hpp"

using namespace slosh;

namespace {
std::vector<std::string> case_files() {
    std::vector<std::string> f;
    for (const auto& e : std::filesystem::directory_iterator(std::string(SLOSH_SOURCE_DIR) + "/cases"))
        if (e.path().extension() == ".toml") f.push_back(e.path().string());
    std::sort(f.begin(), f.end());
    return f;
}

double meshed_volume(const fem::FunctionSpace& V) {
    double v = 0;
    for (std::size_t e = 0; e < V.element_count(); ++e)
        for (const auto& ep : fem::element_points(V, e, 0)) v += 2 * M_PI * ep.r * ep.weight;
    return v;
}
} // namespace

TEST(Cases, ThereAreTheVerificationExternalTankAndSaturnCases) {
    const auto files = case_files();
    EXPECT_GE(files.size(), 21u);
    for (const char* name : {"cylinder-flat", "sphere", "cylinder-hemispherical-bottom", "cylinder-elliptical-2to1",
                             "cylinder-elliptical-sqrt2", "cone-45", "cone-30", "spheroid-oblate", "spheroid-prolate",
                             "torispherical", "toroid", "et-lwt-lo2", "et-lwt-lh2", "et-slwt-lo2", "et-slwt-lh2",
                             "saturn-sic-lox", "saturn-sic-rp1", "saturn-sii-lox", "saturn-sii-lh2",
                             "saturn-sivb-lox", "saturn-sivb-lh2"})
        EXPECT_TRUE(std::filesystem::exists(std::string(SLOSH_SOURCE_DIR) + "/cases/" + name + ".toml")) << name;
}

TEST(Cases, EveryCaseSolvesAtEveryFill) {
    for (const auto& f : case_files()) {
        const auto c = verify::load_case(f);
        ASSERT_GE(c.fills.size(), 3u) << f;
        const auto loop = c.contour.close();
        for (double h : c.fills) {
            auto s = fem::preset("coarse");
            s.orders = {0, 1};
            s.modes = 2;
            fem::SloshProblem p(loop, h, s);
            ASSERT_NO_THROW({
                p.setup();
                p.solve();
            }) << f << " at " << h << " m";
            for (const auto& md : p.modes()) {
                EXPECT_TRUE(std::isfinite(md.kappa) && md.kappa > 0) << f << " " << h;
                EXPECT_LT(md.residual, 1e-8) << f << " " << h;
            }
        }
    }
}

// The command line on every case at its own fills (issue 3: "slosh modes --case cases/<name>").
TEST(Cases, ModesCommandRunsOnEveryCase) {
    for (const auto& f : case_files()) {
        const auto r = test::run_slosh("modes --case " + f + " --preset coarse --orders 0,1 --modes 2");
        EXPECT_EQ(r.status, 0) << f << ": " << r.err;
        EXPECT_NE(r.out.find("kappa [1/"), std::string::npos) << f;
        EXPECT_GE(static_cast<int>(std::count(r.out.begin(), r.out.end(), '\n')), 3 * 4) << f;
    }
}

TEST(Cases, ListCommandGivesOneLineEach) {
    const auto r = test::run_slosh("cases");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(test::lines(r.out), static_cast<int>(case_files().size()));
    EXPECT_NE(r.out.find("et-lwt-lo2"), std::string::npos);
    const auto show = test::run_slosh("cases --show cases/et-lwt-lh2.toml");
    ASSERT_EQ(show.status, 0) << show.err;
    EXPECT_NE(show.out.find("left out: row"), std::string::npos);
    EXPECT_NE(show.out.find("gap:"), std::string::npos);
}

// The meshed liquid volume against the table's volume column, at every fifth kept row. The
// tolerance: 0.3 % of V covers the rows' thinning (linear interpolation within 0.2 in of the
// radius, NSTS 08209 3.3.1.2: 2 x 0.2 / 165 = 0.24 % of the area), plus a fixed volume that the
// radius column cannot represent below its first rows: 25 ft^3 for LO2 (aft sump) and 60 ft^3 for
// LH2, whose volumes include the in-tank feedline (section 3.3.1.2). The surface radius equals
// the radius column exactly: the wall interpolates the rows.
TEST(Cases, ExternalTankVolumesAndRadiiMatchTheirTables) {
    constexpr double ft3 = 0.028316846592, in = 0.0254;
    const std::pair<const char*, double> tanks[] = {
        {"et-lwt-lo2", 25}, {"et-slwt-lo2", 25}, {"et-lwt-lh2", 60}, {"et-slwt-lh2", 60}};
    for (const auto& [name, fixed] : tanks) {
        const auto c = verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/" + name + ".toml");
        const auto loop = c.contour.close();
        ASSERT_EQ(c.table_walls.size(), 1u);
        const auto& t = c.table_walls[0];
        int checked = 0;
        for (std::size_t i = 2; i + 1 < t.z.size(); i += 5) {
            // The LWT LH2 wall is an interpolation across its garbled page (500-1141 in): its
            // volume is only checked below that gap, which "slosh cases --show" reports.
            if (std::string(name) == "et-lwt-lh2" && t.z[i] > 500 * in) break;
            auto s = fem::preset("coarse");
            s.modes = 1;
            fem::SloshProblem p(loop, t.z[i], s);
            p.setup();
            const double v = meshed_volume(p.space()) + t.volume.front();
            EXPECT_NEAR(v / ft3, t.volume[i] / ft3, 0.003 * t.volume[i] / ft3 + fixed) << name << " at " << t.z[i] / in << " in";
            EXPECT_NEAR(p.region().surface_radius(), t.r[i], 1e-9 * t.r[i]) << name;
            ++checked;
        }
        EXPECT_GE(checked, 5) << name;
    }
}
