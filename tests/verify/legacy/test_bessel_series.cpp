// The Bessel-series Ritz method: close to the exact first mode of deep cylinders, and never
// below the converged FEM (both are upper bounds) beyond the FEM's error estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../../support.hpp"
#include "../cli_support.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/bessel_series.hpp"
#include "verify/report/sweep.hpp"

using namespace slosh;

// For a deep cylinder the deep basis term J_1(e_11 R) exp(e_11 Z) differs from the exact mode
// J_1(e_11 R) cosh(e_11 z/R) / cosh(e_11 h/R) by O(exp(-2 e_11 h/R)): the relative error of
// kappa_11 is bounded by that (2.5e-2 at h/R = 1, 6.3e-4 at 2, 1.6e-5 at 3).
TEST(BesselSeries, MatchesTheExactFirstModeOfDeepCylinders) {
    const double R = 1.0;
    for (double depth : {2.0, 3.0}) {
        auto s = fem::preset("fine");
        s.modes = 1;
        fem::SloshProblem p(test::cylinder_loop(R, 4.0), depth * R, s);
        p.setup();
        const auto r = verify::bessel_series(p.space(), depth, R, 1000.0);
        const double exact = verify::cylinder_kappa(1, 1, R, depth);
        const double rel = r.modes[0].kappa / exact - 1;
        const double bound = std::exp(-2 * verify::bessel_derivative_root(1, 1) * depth);
        std::printf("h/R = %g: Bessel-series kappa_11 relative error %.2e (bound %.2e)\n", depth, rel, bound);
        EXPECT_GT(rel, -1e-9);
        EXPECT_LT(rel, bound);
        // and its slosh mass with it (closed form of physics.md section 3)
        const double e = verify::bessel_derivative_root(1, 1);
        const double mass = 1000.0 * M_PI * R * R * depth * 2 * std::tanh(e * depth) / (e * (e * e - 1) * depth);
        EXPECT_NEAR(r.modes[0].mass / mass, 1.0, 10 * bound);
    }
}

TEST(BesselSeries, IsNeverBelowTheFemBeyondItsErrorEstimate) {
    int compared = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(SLOSH_SOURCE_DIR) + "/cases")) {
        if (e.path().extension() != ".toml") continue;
        const auto tank = verify::load_case(e.path().string());
        verify::SweepSettings s;
        s.problem = fem::preset("medium");
        s.problem.orders = {1};
        s.problem.modes = 3;
        s.bessel_series = true;
        s.jobs = 2;
        for (const auto& r : verify::run_sweep(tank, tank.fills, s)) {
            const std::size_t n = std::min<std::size_t>(r.bessel.size(), 3);
            for (std::size_t k = 0; k < n; ++k) {
                // Ritz integrals are evaluated by quadrature on the mesh: 1e-9 relative of slack.
                EXPECT_GE(r.bessel[k].kappa, r.kappa[k].value - r.kappa[k].error - 1e-9 * r.kappa[k].value)
                    << e.path().filename() << " fill " << r.fill_height << " m, mode " << k + 1;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 150);
}

TEST(Compare, RunsOnTheExternalTankAndSaturnCases) {
    for (const char* name : {"et-lwt-lo2", "et-lwt-lh2", "et-slwt-lo2", "et-slwt-lh2", "saturn-sic-lox", "saturn-sic-rp1",
                             "saturn-sii-lox", "saturn-sii-lh2", "saturn-sivb-lox", "saturn-sivb-lh2"}) {
        const auto r = test::run_slosh(std::string("compare --case cases/") + name + ".toml --preset coarse");
        ASSERT_EQ(r.status, 0) << name << ": " << r.err;
        EXPECT_NE(r.out.find("summary: fill levels where a legacy method leaves 1 / 5 / 10 %"), std::string::npos);
        EXPECT_NE(r.out.find("bessel_series, lambda"), std::string::npos);
        if (std::string(name).rfind("et-", 0) == 0) EXPECT_NE(r.out.find("table, slosh_mass"), std::string::npos);
    }
}

TEST(Compare, CsvHasOneRowPerFillWithUnits) {
    const auto r = test::run_slosh("compare --case cases/et-slwt-lo2.toml --fills '50 in,150 in,250 in' --preset coarse --format csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(test::lines(r.out), 4);
    EXPECT_NE(r.out.find("fem_slosh_mass_slug"), std::string::npos);
    EXPECT_NE(r.out.find("equivalent_cylinder_lambda_diff_percent"), std::string::npos);
}
