// Coverage of the capillary-gravity error estimates under a curved meniscus (issue 35, item 7):
// the sweep's element-order hierarchy (verify/analysis/sweep.cpp) estimates omega and the m = 1
// slosh mass; on tanks other than the flat cylinder, with the meniscus curved, each estimate at
// a coarse discretisation must bound the true error, measured against a reference solve much
// finer, and exceed it by no more than a stated factor.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "mesh/liquid_region.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/analysis/sweep.hpp"

using namespace slosh;

namespace {

constexpr double deg = std::numbers::pi / 180;
constexpr double rho = 1000, sigma = 0.05; // kg/m^3, N/m

struct Curved {
    const char* name;
    const char* file;       // cases/*.toml: the wall
    double fill;            // m: the flat surface of the liquid's volume
    double theta_deg, bond; // Bo on the flat surface's radius
};

// The flat fill of a sphere of radius 1 m centred at 0 that holds `fraction` of its volume:
// the cap of height t = h + 1 holds pi t^2 (3 - t) / 3 (Newton from the equator).
double sphere_fill(double fraction) {
    double t = 1.0;
    for (int k = 0; k < 50; ++k)
        t -= (t * t * (3 - t) - 4 * fraction) / (6 * t - 3 * t * t);
    return t - 1.0;
}

verify::TankCase tank_of(const Curved& c, double surface_radius) {
    verify::TankCase t = verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/" + c.file);
    t.density = rho;
    t.surface_tension = sigma;
    t.contact_angle = c.theta_deg * deg;
    t.axial_acceleration = c.bond * sigma / (rho * surface_radius * surface_radius);
    return t;
}

// The values compared: omega of every row, the first m = 1 slosh mass and its depth. `scale`:
// what the tolerance is relative to (the value; for the depth the larger of it and the
// free-surface radius, as --tol has it).
struct Value {
    std::string name;
    double value, estimate, truth, truth_uncertainty, scale;
};

struct Reference {
    std::vector<verify::CapillaryModeRow> rows, check; // order 6 and 5 on the reference mesh
    int unknowns = 0;
};

// P6 and P5 on a mesh of the liquid under the meniscus made with the fine preset's sizes graded
// for P5 (capillary_analysis meshes it from the problem's settings). The flat-surface modes are
// not solved: capillary_analysis reads them only for the omega_flat column, not compared here,
// and on the sphere they cost ten times the capillary solve (76,691 P5 unknowns flat, 7,186
// under the meniscus).
Reference reference(const verify::TankCase& tank, double h, const fem::ProblemSettings& s) {
    fem::SloshProblem p5(tank.contour.close(), h, s);
    p5.setup();
    auto p6 = p5.with_element_order(6);
    Reference r;
    const auto a6 = verify::capillary_analysis(tank, p6, tank.axial_acceleration);
    r.rows = a6.modes;
    r.unknowns = a6.unknowns;
    r.check = verify::capillary_analysis(tank, p5, tank.axial_acceleration).modes;
    return r;
}

std::vector<Value> values_of(const std::string& at, const verify::FillResult& f,
                             const Reference& ref) {
    std::vector<Value> out;
    EXPECT_EQ(f.capillary.size(), ref.rows.size()) << at;
    for (std::size_t k = 0; k < std::min(f.capillary.size(), ref.rows.size()); ++k) {
        const auto &row = f.capillary[k], &t = ref.rows[k], &t5 = ref.check[k];
        EXPECT_EQ(row.m, t.m);
        EXPECT_EQ(row.n, t.n);
        const std::string mode = " m=" + std::to_string(row.m) + " n=" + std::to_string(row.n);
        out.push_back({at + " omega" + mode, row.omega, f.capillary_omega[k].error, t.omega,
                       std::abs(t.omega - t5.omega), std::abs(t.omega)});
        if (row.m == 1 && row.n == 1) {
            out.push_back({at + " slosh mass" + mode, row.slosh_mass, f.capillary_mass[k].error,
                           t.slosh_mass, std::abs(t.slosh_mass - t5.slosh_mass),
                           std::abs(t.slosh_mass)});
            out.push_back({at + " slosh depth" + mode, row.slosh_depth, f.capillary_depth[k].error,
                           t.slosh_depth, std::abs(t.slosh_depth - t5.slosh_depth),
                           std::max(std::abs(t.slosh_depth), f.surface_radius)});
        }
    }
    return out;
}

fem::ProblemSettings reference_settings() {
    fem::ProblemSettings s = fem::preset("fine");
    s.element_order = 5;
    s.mesh.element_order = 5;
    s.orders = {0, 1};
    s.modes = 2;
    return s;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The sweep at one fill with the coarse preset's sizes at element order p (the hierarchy p - 1,
// p, p + 1 on its mesh), m = 0 and 1, two modes each.
verify::SweepSettings coarse_at(int p) {
    verify::SweepSettings s;
    s.problem = fem::preset("coarse");
    s.problem.element_order = p;
    s.problem.mesh.element_order = p;
    s.problem.orders = {0, 1};
    s.problem.modes = 2;
    return s;
}

const Curved curved_cases[] = {
    {"sphere 40 %, 60 deg, zero g", "sphere.toml", sphere_fill(0.4), 60, 0},
    {"sphere 40 %, 60 deg, Bo 1", "sphere.toml", sphere_fill(0.4), 60, 1},
    {"cylinder R = h = 1 m, 45 deg, Bo 10", "cylinder-flat.toml", 1.0, 45, 10},
    {"45-deg cone, h 1 m, 60 deg, Bo 1", "cone-45.toml", 1.0, 60, 1},
    {"oblate spheroid, h 0.2 m, 60 deg, Bo 1", "spheroid-oblate.toml", 0.2, 60, 1},
};

verify::TankCase curved_tank(const Curved& c) {
    const verify::TankCase plain =
        verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/" + c.file);
    return tank_of(c, mesh::clip(plain.contour.close(), c.fill).surface_radius());
}

// The claim the bars make, as tested: every estimate bounds its true error, and none exceeds it
// by more than this factor. The asymptotic rule's bound is 2 |d+| / (1 - |rho|), twice the error
// of a geometric contraction; measured 1.50 to 3.01 times the true error here for omega and the
// slosh mass. The slosh depth of the sphere at zero gravity (its mass above the surface) falls
// from P2 to P3 by only 0.46, no contraction the sharp rule can take: its P3 bar is the
// conservative rule's, 14.2 times the true error; the other depths 1.08 to 2.33. A bar that wide
// still covers; the looser factor is allowed for the depths alone.
constexpr double largest_overestimate = 5, largest_depth_overestimate = 20;
// The reference's own error (bounded by its P5 - P6 difference: the P6 error is rho / (1 - rho)
// times it, at most equal for a contraction rho <= 1/2) at most this share of each true error,
// so that every effectivity index is measured to 5 %.
constexpr double reference_share = 0.05;

} // namespace

// Five curved menisci: the sphere at 40 % of its volume, 60 degrees, at zero gravity (the rigid
// rotation about the centre reported apart: its rows are the modes above it) and at Bo = 1 on the
// flat surface's radius; the cylinder R = h = 1 m at 45 degrees and Bo = 10 (the case of
// CapillaryAnalysis.CurvedMeniscusModesConvergeAtOrderFour); the 45-degree cone filled to 1 m at
// 60 degrees and Bo = 1 (a sloped wall: the meniscus meets it where the volume puts it); the
// oblate spheroid (semi-axes 1 m and 0.5 m) filled to 0.2 m at 60 degrees and Bo = 1 (a wall
// whose curvature varies along it). For each, the sweep at the coarse preset's sizes with P2
// and P3 (the report's default and the commands'), against the reference: omega of m = 0, 1 and
// n = 1, 2 and the first m = 1 slosh mass and its depth.
TEST(CapillaryErrorCoverage, EstimatesBoundTheTrueErrorUnderACurvedMeniscus) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Value> values;
    for (const auto& c : curved_cases) {
        const verify::TankCase tank = curved_tank(c);
        const auto tr = std::chrono::steady_clock::now();
        const Reference ref = reference(tank, c.fill, reference_settings());
        const double ref_seconds = seconds_since(tr);
        for (int p : {2, 3}) {
            const auto f = verify::run_sweep(tank, {c.fill}, coarse_at(p)).at(0);
            for (auto& v : values_of(std::string(c.name) + " P" + std::to_string(p), f, ref))
                values.push_back(v);
        }
        std::printf("%s: reference P6, %d unknowns, %.1f s\n", c.name, ref.unknowns, ref_seconds);
    }
    std::printf("%-54s %16s %10s %10s %10s %6s\n", "value (rad/s, kg, m)", "computed", "true err",
                "estimate", "ref unc", "eff");
    double lowest = 1e300, highest = 0;
    for (const auto& v : values) {
        const double err = std::abs(v.value - v.truth), eff = v.estimate / err;
        std::printf("%-54s %16.10g %10.2e %10.2e %10.2e %6.2f\n", v.name.c_str(), v.value, err,
                    v.estimate, v.truth_uncertainty, eff);
        lowest = std::min(lowest, eff);
        highest = std::max(highest, eff);
        EXPECT_LE(v.truth_uncertainty, reference_share * err) << v.name << ": reference too coarse";
        EXPECT_GE(v.estimate, err) << v.name;
        const bool depth = v.name.find("slosh depth") != std::string::npos;
        EXPECT_LE(v.estimate, (depth ? largest_depth_overestimate : largest_overestimate) * err)
            << v.name;
    }
    EXPECT_EQ(values.size(), 60u);
    std::printf("%zu values: effectivity (estimate / true error) %.2f to %.2f; %.1f s\n",
                values.size(), lowest, highest, seconds_since(t0));
}

// `--tol` on a curved meniscus (the cylinder at 45 degrees and Bo = 10): a tolerance the coarse
// preset's P4 does not meet at once, so that the sweep refines the mesh; the values it then
// reports meet the tolerance against the reference.
TEST(CapillaryErrorCoverage, ToleranceIsMetUnderACurvedMeniscus) {
    constexpr double tolerance = 1e-9;
    const Curved& c = curved_cases[2];
    const verify::TankCase tank = curved_tank(c);
    const Reference ref = reference(tank, c.fill, reference_settings());
    verify::SweepSettings s = coarse_at(2);
    verify::request_tolerance(s, tolerance, 0);
    const auto f = verify::run_sweep(tank, {c.fill}, s).at(0);
    EXPECT_TRUE(f.short_of.empty());
    EXPECT_EQ(f.element_order, verify::tolerance_element_order);
    EXPECT_LT(f.mesh_scale, 1.0) << "the tolerance did not need a finer mesh: it tests nothing";
    for (const auto& v : values_of(c.name, f, ref)) {
        const double err = std::abs(v.value - v.truth);
        std::printf("--tol %.0e, P%d at mesh scale %.3f: %-44s relative error %.2e, estimate "
                    "%.2e (reference %.1e)\n",
                    tolerance, f.element_order, f.mesh_scale, v.name.c_str(),
                    err / std::abs(v.truth), v.estimate / std::abs(v.value),
                    v.truth_uncertainty / std::abs(v.truth));
        EXPECT_LE(v.truth_uncertainty, reference_share * tolerance * v.scale) << v.name;
        EXPECT_LE(err, tolerance * v.scale) << v.name;
    }
    // Stopped at the first mesh by the cost limit, the sweep names every capillary value short
    // of the tolerance: each omega and the first m = 1 slosh mass, as at 1 g (the depth's
    // estimate, relative to the surface radius, is below it already on that mesh).
    s.max_unknowns = 1;
    const auto stopped = verify::run_sweep(tank, {c.fill}, s).at(0);
    EXPECT_EQ(stopped.mesh_scale, 1.0);
    std::string names;
    for (const auto& v : stopped.short_of)
        names += v + "; ";
    for (const char* name :
         {"capillary omega m=0 n=1", "capillary omega m=0 n=2", "capillary omega m=1 n=1",
          "capillary omega m=1 n=2", "capillary slosh mass 1"})
        EXPECT_NE(names.find(name), std::string::npos) << name << " not in: " << names;
}
