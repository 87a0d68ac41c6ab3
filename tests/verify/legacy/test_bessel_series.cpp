// The Bessel-series Ritz method: close to the exact first mode of deep cylinders, and never
// below the converged FEM (both are upper bounds) beyond the FEM's error estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../../support.hpp"
#include "../cli_support.hpp"
#include "fem/quadrature.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/bessel_series.hpp"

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
        std::printf("h/R = %g: Bessel-series kappa_11 relative error %.2e (bound %.2e)\n", depth,
                    rel, bound);
        EXPECT_GT(rel, -1e-9);
        EXPECT_LT(rel, bound);
        // and its slosh mass with it (closed form of physics.md section 3)
        const double e = verify::bessel_derivative_root(1, 1);
        const double mass =
            1000.0 * M_PI * R * R * depth * 2 * std::tanh(e * depth) / (e * (e * e - 1) * depth);
        EXPECT_NEAR(r.modes[0].mass / mass, 1.0, 10 * bound);
    }
}

TEST(BesselSeries, IsNeverBelowTheFemBeyondItsErrorEstimate) {
    int compared = 0;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(SLOSH_SOURCE_DIR) + "/cases")) {
        if (e.path().extension() != ".toml")
            continue;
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
                EXPECT_GE(r.bessel[k].kappa,
                          r.kappa[k].value - r.kappa[k].error - 1e-9 * r.kappa[k].value)
                    << e.path().filename() << " fill " << r.fill_height << " m, mode " << k + 1;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 150);
}

TEST(Compare, RunsOnTheExternalTankAndSaturnCases) {
    for (const char* name : {"et-lwt-lo2", "et-lwt-lh2", "et-slwt-lo2", "et-slwt-lh2",
                             "saturn-sic-lox", "saturn-sic-rp1", "saturn-sii-lox", "saturn-sii-lh2",
                             "saturn-sivb-lox", "saturn-sivb-lh2"}) {
        const auto r =
            test::run_slosh(std::string("compare --case cases/") + name + ".toml --preset coarse");
        ASSERT_EQ(r.status, 0) << name << ": " << r.err;
        EXPECT_NE(r.out.find("summary: fill levels where a legacy method leaves 1 / 5 / 10 %"),
                  std::string::npos);
        EXPECT_NE(r.out.find("bessel_series, lambda"), std::string::npos);
        if (std::string(name).rfind("et-", 0) == 0)
            EXPECT_NE(r.out.find("table, slosh_mass"), std::string::npos);
    }
}

TEST(Compare, CsvHasOneRowPerFillWithUnits) {
    const auto r = test::run_slosh("compare --case cases/et-slwt-lo2.toml --fills '50 in,150 "
                                   "in,250 in' --preset coarse --format csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(test::lines(r.out), 4);
    EXPECT_NE(r.out.find("fem_slosh_mass_slug"), std::string::npos);
    EXPECT_NE(r.out.find("equivalent_cylinder_lambda_diff_percent"), std::string::npos);
}

// The Ritz quotient k(Psi, Psi) / s(Psi, Psi) of the returned modes, recomputed the
// straightforward way (libstdc++'s generic J_0, J_1, J_2, the basis re-evaluated at every point,
// J_1' = (J_0 - J_2)/2) on the same quadrature, equals the fast path's kappa: the quotient is
// stationary at an eigenvector, so the two Bessel routines' few-ulp differences enter it at
// rounding level only; 1e-12 relative.
TEST(BesselSeries, FastBesselPathMatchesTheStraightforwardQuotient) {
    const double R = 1.0, depth = 1.5;
    auto s = fem::preset("coarse");
    s.modes = 1;
    fem::SloshProblem p(test::cylinder_loop(R, 4.0), depth, s);
    p.setup();
    const fem::FunctionSpace& V = p.space();
    const verify::BesselSeriesOptions o;
    const auto r = verify::bessel_series(V, depth, R, 1000.0, o);
    ASSERT_GE(r.modes.size(), 2u);
    std::vector<double> e;
    for (int j = 1; j <= o.deep; ++j)
        e.push_back(verify::bessel_derivative_root(1, j));
    // Psi and its gradient at (r, z) for coefficients c.
    auto psi = [&](const Eigen::VectorXd& c, double r, double z, double& pr, double& pz) {
        const double X = r / R, Z = (z - depth) / R;
        double v = 0;
        pr = pz = 0;
        for (int j = 1; j <= o.shallow; ++j) {
            v += c[j - 1] * std::pow(X, 2 * j - 1);
            pr += c[j - 1] * (2 * j - 1) * std::pow(X, 2 * j - 2) / R;
        }
        for (int j = 0; j < o.deep; ++j) {
            const double x = e[j] * X, ex = std::exp(e[j] * Z), cj = c[o.shallow + j];
            const double J1 = std::cyl_bessel_j(1.0, x),
                         dJ1 = 0.5 * (std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(2.0, x));
            v += cj * J1 * ex;
            pr += cj * e[j] / R * dJ1 * ex;
            pz += cj * e[j] / R * J1 * ex;
        }
        return v;
    };
    for (const auto& mode : r.modes) {
        double k = 0, sm = 0, pr, pz;
        for (std::size_t el = 0; el < V.element_count(); ++el)
            for (const auto& ep : fem::element_points(V, el, 1)) {
                const double v = psi(mode.coefficients, ep.r, ep.z, pr, pz);
                k += ep.weight * ep.r * (pr * pr + pz * pz + v * v / (ep.r * ep.r));
            }
        const fem::LineRule rule = fem::gauss_legendre(V.order() + 6);
        for (const auto& edge : V.boundary()) {
            if (edge.tag != mesh::BoundaryTag::free_surface)
                continue;
            for (std::size_t q = 0; q < rule.x.size(); ++q) {
                const fem::EdgePoint pt = V.edge_point(edge, rule.x[q]);
                const double v = psi(mode.coefficients, pt.r, pt.z, pr, pz);
                sm += rule.w[q] * std::abs(pt.dr) * pt.r * v * v;
            }
        }
        EXPECT_NEAR(mode.kappa / (k / sm), 1.0, 1e-12);
    }
}

// The ten-function basis resolves five slosh modes: the sixth Ritz eigenvalue and above nearly
// vanish on the free surface (kappa far above the FEM's sixth), and round-off loses the tenth, so
// `slosh lagrange --modes` stops at five (docs/user-guide.md quotes the cylinder's figures).
TEST(BesselSeries, ResolvesFiveSloshModes) {
    for (const double depth : {0.5, 1.0, 3.0}) {
        auto s = fem::preset("medium");
        s.orders = {1}, s.modes = 6;
        fem::SloshProblem p(test::cylinder_loop(1.0, 4.0), depth, s);
        p.setup();
        verify::BesselSeriesOptions bo;
        bo.modes = 10;
        const auto r = verify::bessel_series(p.space(), depth, 1.0, 1000, bo);
        ASSERT_GE(r.modes.size(), 6u);
        EXPECT_LT(r.rank, 10) << depth;
        p.solve();
        const auto& fem = p.modes();
        ASSERT_EQ(fem.size(), 6u);
        // resolved: within 2 % of the FEM (1.7 % for the first mode at h/R = 0.5, the basis
        // error of a shallow cylinder)
        for (int n = 0; n < 5; ++n)
            EXPECT_NEAR(r.modes[n].kappa / fem[n].kappa, 1.0, 0.02) << depth << " " << n;
        EXPECT_GT(r.modes[5].kappa, 10 * fem[5].kappa) << depth;
        if (depth == 1.0) { // the guide's figures
            EXPECT_NEAR(r.modes[5].kappa, 1112.06, 0.5);
            EXPECT_NEAR(fem[5].kappa, 18.0159, 0.001);
            EXPECT_EQ(r.rank, 9);
        }
    }
}
