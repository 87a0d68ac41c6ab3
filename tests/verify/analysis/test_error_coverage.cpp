// Coverage of the error estimates: over verification tanks with exact solutions (cylinder,
// 45-degree cone, sphere hinge depths) or a much finer P4 run as the truth, the estimate of each
// of lambda_1..3, m_1/M and d_1 must bound the true error (at least 95 % of the values) and never
// exceed it by more than 100 times above the round-off floor; at the default settings and with a
// requested tolerance of 1e-6, where every lambda must also be within 1e-6 of the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "fem/parallel.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/legacy/bessel.hpp"
#include "verify/legacy/cylinder_analog.hpp"

using namespace slosh;

namespace {

constexpr int lambdas = 3;
// The claim an error bar makes: it bounds the true error for at least 95 % of the values and is
// never more than 100 times it (above the round-off floor and the truth's own uncertainty).
constexpr double required_bounded = 0.95, largest_overestimate = 100.0;
constexpr double requested_tolerance = 1e-6;
// The truth's own error is bounded by this fraction of its P4 - P5 difference on the truth mesh:
// the P5 solution's error is the P4 one times the contraction, below 1/2 wherever the estimator's
// asymptotic rule holds (docs/theory.md, "Error estimates").
constexpr double truth_contraction = 0.5;

struct Value {
    std::string name;
    double value, estimate, truth;
    double truth_uncertainty = 0; // bound on the truth's own error (0 for exact values)
    bool at_floor = false;        // the estimate is its round-off floor (max(512 eps, 10 residual))
};

struct Tank {
    std::string file;
    std::vector<double> fills; // in the case's length unit
    std::vector<int> orders;   // m solved (1 always)
};

// Truth runs: P5 on a mesh of the fine preset (P4 grading) 1/0.6 times finer in every size, a
// solution no sweep computes; their own error is checked against the exact values where they
// exist, and bounded from the P4 solution on the same mesh elsewhere.
fem::ProblemSettings truth_settings() {
    auto s = fem::preset("fine");
    s.mesh.scale = 0.6;
    return s;
}

// A truth: the P5 solution on the truth mesh with the P4 one as the "error" of each value (the
// P4 - P5 difference), or the exact values alone.
verify::FillResult truth_of(const verify::TankCase& tank, double h, const fem::ProblemSettings& s,
                            bool solve) {
    verify::FillResult t;
    t.fill_height = h;
    if (!solve)
        return t;
    fem::SloshProblem p4(tank.contour.close(), h, s);
    p4.setup();
    constexpr int truth_order = 5;
    auto p = p4.with_element_order(truth_order);
    p4.solve();
    p.solve();
    t.modes = p.modes();
    t.surface_radius = p.region().surface_radius();
    t.analog = p.analog(tank.density, tank.axial_acceleration);
    const auto a4 = p4.analog(tank.density, tank.axial_acceleration);
    t.liquid_mass = t.analog.liquid_mass;
    t.unknowns = p.space().size();
    for (std::size_t k = 0; k < t.modes.size(); ++k)
        t.kappa.push_back({t.modes[k].kappa, std::abs(t.modes[k].kappa - p4.modes()[k].kappa)});
    for (std::size_t k = 0; k < t.analog.modes.size(); ++k) {
        const auto &sm = t.analog.modes[k], &s4 = a4.modes[k];
        t.slosh_mass.push_back({sm.mass, std::abs(sm.mass - s4.mass)});
        t.slosh_depth.push_back({sm.depth, std::abs(sm.depth - s4.depth)});
    }
    return t;
}

// Whether an estimate is its round-off floor: the overestimate claim holds above the floor only.
bool at_floor(const verify::Estimate& e) {
    return e.error <= e.floor;
}

// The values of one fill, with the truth from the exact solution where one exists.
using ExactFn =
    std::function<void(double h, const verify::FillResult& r, std::vector<double>& exact)>;

std::vector<Value> values_of(const std::string& tank, const verify::FillResult& r,
                             const verify::FillResult& t, const std::vector<int>& orders,
                             const ExactFn& exact) {
    // truth vector: lambda (m, n) for every order, then m_1/M, d_1; with the uncertainties.
    std::vector<double> truth(r.modes.size() + 2, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> unsure(truth.size(), 0.0);
    if (!t.modes.empty()) {
        for (std::size_t k = 0; k < t.modes.size(); ++k) {
            truth[k] = std::sqrt(t.modes[k].kappa * t.surface_radius);
            unsure[k] = truth_contraction * 0.5 * truth[k] * t.kappa[k].error / t.kappa[k].value;
        }
        truth[r.modes.size()] = t.analog.modes[0].mass / t.liquid_mass;
        unsure[r.modes.size()] = truth_contraction * t.slosh_mass[0].error / t.liquid_mass;
        truth[r.modes.size() + 1] = t.analog.modes[0].depth;
        unsure[r.modes.size() + 1] = truth_contraction * t.slosh_depth[0].error;
    }
    if (exact) {
        const std::vector<double> solved = truth;
        exact(r.fill_height, t.modes.empty() ? r : t, truth);
        for (std::size_t k = 0; k < truth.size(); ++k)
            if (truth[k] != solved[k])
                unsure[k] = 0.0; // an exact value
    }
    std::vector<Value> out;
    char at[96];
    std::snprintf(at, sizeof at, "%s h=%.4g", tank.c_str(), r.fill_height);
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
        const double kap = r.kappa[k].value, a = r.surface_radius;
        out.push_back({std::string(at) + " lambda m=" + std::to_string(r.modes[k].m) +
                           " n=" + std::to_string(r.modes[k].n),
                       std::sqrt(kap * a), 0.5 * std::sqrt(a / kap) * r.kappa[k].error, truth[k],
                       unsure[k], at_floor(r.kappa[k])});
    }
    const double M = r.liquid_mass;
    const std::size_t im = r.modes.size(), id = im + 1;
    out.push_back({std::string(at) + " m_1/M", r.slosh_mass[0].value / M, r.slosh_mass[0].error / M,
                   truth[im], unsure[im], at_floor(r.slosh_mass[0])});
    out.push_back({std::string(at) + " d_1 [m]", r.slosh_depth[0].value, r.slosh_depth[0].error,
                   truth[id], unsure[id], at_floor(r.slosh_depth[0])});
    (void)orders;
    return out;
}

struct Coverage {
    int total = 0, bounded = 0;
    int undecided = 0;          // true error below the round-off floor or the truth's uncertainty
    int estimates_at_floor = 0; // estimates that are their round-off floor (no overestimate claim)
    double worst_under = 0, worst_over = 0; // true / estimate, estimate / true (above the floor)
    std::string under_at, over_at;
    double worst_lambda = 0;
    std::string lambda_at;
};

Coverage tally(const std::vector<Value>& values) {
    Coverage c;
    for (const auto& v : values) {
        const double err = std::abs(v.value - v.truth);
        // Truth runs carry their own round-off and discretisation error: below this the true
        // error is not known and the value counts as bounded by any estimate at least as large.
        const double floor = std::max(verify::round_off_floor(v.truth), v.truth_uncertainty);
        c.undecided += err <= floor;
        ++c.total;
        const bool ok = err <= std::max(v.estimate, floor);
        c.bounded += ok;
        const double under = err / v.estimate, over = v.estimate / std::max(err, floor);
        if (under > c.worst_under)
            c.worst_under = under, c.under_at = v.name;
        c.estimates_at_floor += v.at_floor;
        if (!v.at_floor && over > c.worst_over)
            c.worst_over = over, c.over_at = v.name;
        if (v.name.find("lambda") != std::string::npos && err / std::abs(v.truth) > c.worst_lambda)
            c.worst_lambda = err / std::abs(v.truth), c.lambda_at = v.name;
    }
    return c;
}

void print(const char* title, const std::vector<Value>& values, const Coverage& c) {
    std::printf("\n%s\n%-44s %16s %10s %10s %10s %8s\n", title, "value", "computed", "true err",
                "estimate", "truth unc", "bounded");
    for (const auto& v : values) {
        const double err = std::abs(v.value - v.truth);
        const double floor = std::max(verify::round_off_floor(v.truth), v.truth_uncertainty);
        std::printf("%-44s %16.10g %10.2e %10.2e %10.2e %8s\n", v.name.c_str(), v.value, err,
                    v.estimate, v.truth_uncertainty,
                    err <= std::max(v.estimate, floor) ? "yes" : "NO");
    }
    std::printf("%s: bounded %d of %d (%.1f %%; %d with a true error below the round-off floor or "
                "the truth's uncertainty); worst true/estimate %.3g (%s); worst estimate/true %.3g "
                "(%s; %d estimates at their round-off floor not counted); worst lambda relative "
                "error %.2e (%s)\n",
                title, c.bounded, c.total, 100.0 * c.bounded / c.total, c.undecided, c.worst_under,
                c.under_at.c_str(), c.worst_over, c.over_at.c_str(), c.estimates_at_floor,
                c.worst_lambda, c.lambda_at.c_str());
}

} // namespace

TEST(SlowErrorCoverage, EstimatesBoundTheTrueErrorOnTheVerificationTanks) {
    const std::string dir = std::string(SLOSH_SOURCE_DIR) + "/cases/";
    const double half_pi = 0.5 * M_PI;
    (void)half_pi;
    // Exact values: the cylinder's Bessel roots and closed-form analog; the 45-degree cone
    // (lambda_11 = 1, m_1 = 3/4 M); the sphere's hinge at its centre (d_n = h + 1/kappa_n).
    const ExactFn cylinder = [](double h, const verify::FillResult& t, std::vector<double>& x) {
        const double R = 1.0;
        for (std::size_t k = 0; k < t.modes.size(); ++k)
            x[k] = std::sqrt(verify::cylinder_kappa(t.modes[k].m, t.modes[k].n, R, h) * R);
        x[t.modes.size()] = verify::cylinder_slosh_mass_fraction(1, R, h);
        x[t.modes.size() + 1] = verify::cylinder_slosh_depth(1, R, h);
    };
    const ExactFn cone = [](double, const verify::FillResult& t, std::vector<double>& x) {
        for (std::size_t k = 0; k < t.modes.size(); ++k)
            if (t.modes[k].m == 1 && t.modes[k].n == 1)
                x[k] = 1.0;
        x[t.modes.size()] = 0.75;
    };
    const ExactFn sphere = [](double h, const verify::FillResult& t, std::vector<double>& x) {
        x[t.modes.size() + 1] = h + 1.0 / t.modes[0].kappa;
    };
    const struct {
        Tank tank;
        ExactFn exact;
        bool all_exact = false;
    } tanks[] = {
        {{"cylinder-flat", {0.3, 0.5, 1.0, 2.0}, {0, 1, 2}}, cylinder, true},
        {{"cone-45", {0.5, 1.5}, {1}}, cone},
        {{"sphere", {-0.8, -0.4, 0.0, 0.4, 0.8}, {1}}, sphere},
        {{"cylinder-hemispherical-bottom", {0.3, 1.0, 1.25, 2.0}, {1}}, nullptr},
        {{"spheroid-oblate", {-0.2, 0.2}, {1}}, nullptr},
        {{"spheroid-prolate", {-0.8, 0.8}, {1}}, nullptr},
        {{"cone-30", {1.0}, {1}}, nullptr},
        {{"cone-60", {1.0}, {1}}, nullptr},
        {{"overhang", {1.3, 1.6}, {1}}, nullptr},
        {{"lip", {1.3, 1.6}, {1}}, nullptr},
        {{"toroid", {-0.15, 0.15}, {1}}, nullptr},
        {{"et-lwt-lo2", {20, 60, 100, 200, 300, 400, 500, 560}, {1}}, nullptr},
    };
    std::vector<Value> at_default, at_coarse, at_tolerance;
    int cases = 0;
    for (const auto& t : tanks) {
        const auto tank = verify::load_case(dir + t.tank.file + ".toml");
        std::vector<double> fills;
        for (double h : t.tank.fills)
            fills.push_back(h * tank.length_unit);
        cases += static_cast<int>(fills.size());
        verify::SweepSettings s;
        s.jobs = 2;
        s.problem = fem::preset("medium"); // the commands' default
        s.problem.orders = t.tank.orders;
        s.problem.modes = lambdas;
        verify::SweepSettings coarse = s; // the report's default
        coarse.problem = fem::preset("coarse");
        coarse.problem.orders = t.tank.orders;
        coarse.problem.modes = lambdas;
        verify::SweepSettings tol = s;
        verify::request_tolerance(tol, requested_tolerance, 0);
        auto truth = truth_settings();
        truth.orders = t.tank.orders;
        truth.modes = lambdas;
        const auto t0 = std::chrono::steady_clock::now();
        // The truths dominate the test's time: one fill a thread, as a sweep does.
        std::vector<verify::FillResult> rt(fills.size());
        fem::parallel_for(fills.size(), s.jobs, [&](std::size_t i) {
            rt[i] = truth_of(tank, fills[i], truth, !t.all_exact);
        });
        const auto t1 = std::chrono::steady_clock::now();
        const auto rd = verify::run_sweep(tank, fills, s);
        const auto rc = verify::run_sweep(tank, fills, coarse);
        const auto rr = verify::run_sweep(tank, fills, tol);
        const auto t2 = std::chrono::steady_clock::now();
        int tol_unknowns = 0;
        for (const auto& r : rr)
            tol_unknowns = std::max(tol_unknowns, r.unknowns);
        std::fprintf(stderr,
                     "%s: truth %.1f s (%d unknowns), default and tolerance runs %.1f s (up to %d "
                     "unknowns)\n",
                     t.tank.file.c_str(), std::chrono::duration<double>(t1 - t0).count(),
                     rt[0].unknowns, std::chrono::duration<double>(t2 - t1).count(), tol_unknowns);
        for (std::size_t i = 0; i < fills.size(); ++i) {
            for (auto& v : values_of(t.tank.file, rd[i], rt[i], t.tank.orders, t.exact))
                at_default.push_back(v);
            for (auto& v : values_of(t.tank.file, rc[i], rt[i], t.tank.orders, t.exact))
                at_coarse.push_back(v);
            for (auto& v : values_of(t.tank.file, rr[i], rt[i], t.tank.orders, t.exact))
                at_tolerance.push_back(v);
            // The truth run's own error where the exact value is known.
            if (t.exact && !t.all_exact)
                for (const auto& v : values_of(t.tank.file, rt[i], rt[i], t.tank.orders, t.exact))
                    if (std::abs(v.value - v.truth) > 0)
                        EXPECT_LE(std::abs(v.value - v.truth),
                                  0.1 * requested_tolerance * std::abs(v.truth))
                            << v.name << " (truth run)";
        }
    }
    EXPECT_GE(cases, 30);
    for (const auto& [title, values] :
         {std::pair{"default settings (preset medium)", &at_default},
          std::pair{"preset coarse (the report's default)", &at_coarse},
          std::pair{"--tol 1e-6", &at_tolerance}}) {
        const Coverage c = tally(*values);
        print(title, *values, c);
        EXPECT_GE(c.bounded, required_bounded * c.total) << title;
        EXPECT_LE(c.worst_over, largest_overestimate) << title << ": " << c.over_at;
    }
    for (const auto& v : at_tolerance)
        if (v.name.find("lambda") != std::string::npos)
            EXPECT_LE(std::abs(v.value - v.truth), requested_tolerance * std::abs(v.truth))
                << v.name;
}

// After grading into the re-entrant corner under the overhang's shoulder (270 degrees), and with
// a vertex on every row of the LWT LO2 table wall and every row interval refined with the mesh,
// the P2 eigenvalue converges at the rate 2p = 4 (Babuska-Kellogg-Pitkaranta grading at the
// corner, whose ungraded rate would be 2 (pi/alpha) = 4/3; at each table row the wall is C1 with
// a curvature jump, a term rho^2 log rho in H^(3-eps), which keeps P2's rate up to a logarithm:
// docs/theory.md "Mesh"). The order is fitted (least squares of log error against log
// N^(-1/2), N the unknowns) over four meshes, each 1.5 times finer in every size than the last,
// from 1/1.5 of the coarse preset's sizes (the preset itself is still pre-asymptotic at the
// corner), against a P5 truth on a finer mesh: the error itself, not differences of non-nested
// meshes, so the fit does not carry their scatter. Before the row intervals were refined with the
// mesh, the elements at the table's closely spaced rows (1 in apart at 204 and 205 in) kept
// their size and the table wall's order was 2.88.
TEST(ErrorCoverage, ObservedOrdersAtAReEntrantCornerAndOnTheTableWall) {
    const std::string dir = std::string(SLOSH_SOURCE_DIR) + "/cases/";
    constexpr int p = 2;
    constexpr double theory = 2.0 * p;
    // Within 25 % of the theory: the band of the three-mesh rule (docs/theory.md).
    constexpr double band = 0.25;
    constexpr double ratio = 1.5;
    constexpr int meshes = 4;
    const struct {
        const char* file;
        double fill; // case unit
    } runs[] = {{"overhang", 1.3}, {"et-lwt-lo2", 300.0}};
    for (const auto& run : runs) {
        const auto tank = verify::load_case(dir + run.file + ".toml");
        const double h = run.fill * tank.length_unit;
        auto truth = truth_settings();
        truth.orders = {1};
        truth.modes = 1;
        const auto t = truth_of(tank, h, truth, true);
        const double exact = t.modes[0].kappa;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int k = 0; k < meshes; ++k) {
            auto s = fem::preset("coarse"); // P2: errors far above the truth's
            s.element_order = p;
            s.orders = {1};
            s.modes = 1;
            s.mesh.scale = std::pow(ratio, -(k + 1));
            fem::SloshProblem pr(tank.contour.close(), h, s);
            pr.setup();
            pr.solve();
            const double err = std::abs(pr.modes()[0].kappa - exact) / exact;
            // The truth's own error bound below 5 % of the error: the fit sees the mesh's error.
            constexpr double truth_share = 0.05;
            ASSERT_GT(truth_share * err, truth_contraction * t.kappa[0].error / exact)
                << run.file << ": truth not fine enough";
            const double x = -0.5 * std::log(static_cast<double>(pr.space().size())),
                         y = std::log(err);
            sx += x, sy += y, sxx += x * x, sxy += x * y;
            std::printf("%s at %g %s: P%d scale %.4f, %d unknowns, kappa_1 relative error %.3e\n",
                        run.file, run.fill, tank.length_unit_name.c_str(), p, s.mesh.scale,
                        pr.space().size(), err);
        }
        const double order = (meshes * sxy - sx * sy) / (meshes * sxx - sx * sx);
        std::printf("%s: fitted order of kappa_1 %.3f (theory %.0f)\n", run.file, order, theory);
        EXPECT_GT(order, (1.0 - band) * theory) << run.file;
        EXPECT_LT(order, (1.0 + band) * theory) << run.file;
    }
}
