#include "verify/analysis/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <system_error>
#include <thread>

#include "mesh/mesher.hpp"
#include "verify/output/progress_line.hpp"

namespace slosh::verify {

int default_jobs() {
    return std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, max_jobs);
}

namespace {

struct Solved {
    std::vector<fem::Mode> modes;
    fem::MechanicalAnalog analog;
    double volume, radius;
    int unknowns;
    double residual; // largest relative eigen-residual of the modes
    std::vector<BesselSeriesMode> bessel;
    std::vector<ModeDamping> damping;
    std::vector<CapillaryModeRow> capillary;
    double capillary_fixed_mass = 0, capillary_fixed_height = 0;
};

Solved solve_one(fem::SloshProblem& p, double h, const TankCase& tank, bool ritz) {
    p.solve();
    Solved s;
    s.modes = p.modes();
    s.volume = p.region_integrals().volume;
    s.radius = p.region().surface_radius();
    s.unknowns = p.space().size();
    s.residual = 0;
    for (const auto& m : s.modes)
        s.residual = std::max(s.residual, m.residual);
    s.analog = p.analog(tank.density, tank.axial_acceleration);
    if (ritz)
        s.bessel = bessel_series(p.space(), h, s.radius, tank.density).modes;
    if (damping_method(tank) != "none")
        s.damping = mode_damping(tank, p, h, 0.0);
    if (tank.surface_tension > 0) {
        const CapillaryAnalysis c = capillary_analysis(tank, p, tank.axial_acceleration);
        s.capillary = c.modes;
        s.capillary_fixed_mass = c.fixed_mass;
        s.capillary_fixed_height = c.fixed_height;
    }
    for (auto& m : s.modes)
        m.psi.resize(0); // not needed past this point; keeps sweeps small
    return s;
}

// One mesh solved with elements of order p - 1 (when p > 1), p and p + 1: the p solution is
// reported, the other two give its error estimate (docs/theory.md, "Error estimates").
struct Hierarchy {
    Solved lower, value, higher;
    bool has_lower = false;
};

Hierarchy solve_hierarchy(const mesh::BoundaryLoop& loop, double h, const fem::ProblemSettings& ps,
                          const TankCase& tank, bool ritz) {
    fem::SloshProblem p(loop, h, ps);
    p.setup();
    Hierarchy out;
    {
        auto higher = p.with_element_order(ps.element_order + 1);
        out.higher = solve_one(higher, h, tank, false);
    }
    if (ps.element_order > 1) {
        auto lower = p.with_element_order(ps.element_order - 1);
        out.lower = solve_one(lower, h, tank, false);
        out.has_lower = true;
    }
    out.value = solve_one(p, h, tank, ritz); // last: its Bessel series and mesh are kept
    return out;
}

Estimate estimate_of(double lower, double value, double higher, double residual) {
    const double floor = round_off_floor(value, residual);
    const ErrorEstimate e = hierarchical_error(lower, value, higher, floor);
    return {value, e.error, e.observed_order, e.rule, e.observed_ratio, floor};
}

// The estimates of every value of the hierarchy's order-p solution.
FillResult estimate(const Hierarchy& hierarchy, int element_order) {
    const Solved &f = hierarchy.higher, &m = hierarchy.value;
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    // Without a lower order the estimator uses the higher difference alone (p = 1); the
    // placeholder solution is then the value itself, whose values are replaced by NaN below.
    const Solved& c = hierarchy.has_lower ? hierarchy.lower : hierarchy.value;
    const double low = hierarchy.has_lower ? 1.0 : none;
    const double res = std::max({f.residual, m.residual, hierarchy.has_lower ? c.residual : 0.0});
    FillResult r;
    r.volume = m.volume;
    r.surface_radius = m.radius;
    r.liquid_mass = m.analog.liquid_mass;
    r.unknowns = m.unknowns;
    r.estimate_unknowns = m.unknowns + f.unknowns + (hierarchy.has_lower ? c.unknowns : 0);
    r.modes = m.modes;
    r.bessel = m.bessel;
    r.element_order = element_order;
    // est(higher, value, lower): the arguments in the order of the other solutions' layout.
    auto est = [&](double a, double b, double cc) { return estimate_of(low * cc, b, a, res); };
    for (std::size_t k = 0; k < m.modes.size(); ++k)
        r.kappa.push_back(est(f.modes[k].kappa, m.modes[k].kappa, c.modes[k].kappa));
    r.analog = m.analog;
    for (std::size_t k = 0; k < m.analog.modes.size(); ++k) {
        r.slosh_mass.push_back(
            est(f.analog.modes[k].mass, m.analog.modes[k].mass, c.analog.modes[k].mass));
        r.slosh_depth.push_back(
            est(f.analog.modes[k].depth, m.analog.modes[k].depth, c.analog.modes[k].depth));
    }
    r.fixed_mass = est(f.analog.fixed_mass, m.analog.fixed_mass, c.analog.fixed_mass);
    r.fixed_height = est(f.analog.fixed_height, m.analog.fixed_height, c.analog.fixed_height);
    r.impulsive_mass =
        est(f.analog.impulsive_mass, m.analog.impulsive_mass, c.analog.impulsive_mass);
    r.fixed_inertia = est(f.analog.fixed_inertia, m.analog.fixed_inertia, c.analog.fixed_inertia);
    r.damping = m.damping;
    for (std::size_t k = 0; k < m.damping.size(); ++k)
        r.damping_ratio.push_back(
            est(f.damping[k].total(), m.damping[k].total(), c.damping[k].total()));
    r.capillary = m.capillary;
    for (std::size_t k = 0; k < m.capillary.size(); ++k) {
        r.capillary_omega.push_back(
            est(f.capillary[k].omega, m.capillary[k].omega, c.capillary[k].omega));
        r.capillary_mass.push_back(
            est(f.capillary[k].slosh_mass, m.capillary[k].slosh_mass, c.capillary[k].slosh_mass));
        r.capillary_depth.push_back(est(f.capillary[k].slosh_depth, m.capillary[k].slosh_depth,
                                        c.capillary[k].slosh_depth));
    }
    r.capillary_fixed_mass =
        est(f.capillary_fixed_mass, m.capillary_fixed_mass, c.capillary_fixed_mass);
    r.capillary_fixed_height =
        est(f.capillary_fixed_height, m.capillary_fixed_height, c.capillary_fixed_height);
    return r;
}

// The requested values of a tolerance run whose relative estimate exceeds it ("name: reached").
std::vector<std::string> values_short_of(const FillResult& r, double tolerance) {
    std::vector<std::string> out;
    auto check = [&](const std::string& name, double rel) {
        if (!(rel <= tolerance)) {
            char b[160];
            std::snprintf(b, sizeof b, "%s %.2e", name.c_str(), rel);
            out.push_back(b);
        }
    };
    for (std::size_t k = 0; k < r.modes.size(); ++k)
        // d lambda / lambda = d kappa / (2 kappa)
        check("lambda m=" + std::to_string(r.modes[k].m) + " n=" + std::to_string(r.modes[k].n),
              0.5 * r.kappa[k].error / std::abs(r.kappa[k].value));
    check("slosh mass 1", r.slosh_mass.at(0).error / std::abs(r.slosh_mass[0].value));
    for (std::size_t k = 0; k < r.capillary.size(); ++k) {
        const CapillaryModeRow& row = r.capillary[k];
        check("capillary omega m=" + std::to_string(row.m) + " n=" + std::to_string(row.n),
              r.capillary_omega[k].error / std::abs(r.capillary_omega[k].value));
        // The first m = 1 slosh mass and its depth, as at 1 g. A capillary slosh mass may sit
        // at the surface's level (half a sphere at zero gravity: at its centre), where a
        // relative depth means nothing: relative to the larger of the depth and the
        // free-surface radius, the length the mode lives on.
        if (row.m == 1 && row.n == 1) {
            check("capillary slosh mass 1",
                  r.capillary_mass[k].error / std::abs(r.capillary_mass[k].value));
            check("capillary slosh depth 1",
                  r.capillary_depth[k].error /
                      std::max(std::abs(r.capillary_depth[k].value), r.surface_radius));
        }
    }
    check("slosh depth 1", r.slosh_depth.at(0).error / std::abs(r.slosh_depth[0].value));
    return out;
}

// One fill: the element-order hierarchy on the settings' mesh; with a tolerance, a mesh
// `coarsening` times finer in every size a step until every requested value meets it or the next
// mesh's order p + 1 solution would exceed the cost limit.
FillResult solve_fill(const mesh::BoundaryLoop& loop, double h,
                      const fem::ProblemSettings& settings, const TankCase& tank,
                      const SweepSettings& s) {
    const double ratio = s.coarsening;
    for (double scale = 1.0;; scale /= ratio) {
        fem::ProblemSettings ps = settings;
        ps.mesh.scale *= scale;
        const Hierarchy hierarchy = solve_hierarchy(loop, h, ps, tank, s.bessel_series);
        FillResult r = estimate(hierarchy, settings.element_order);
        r.fill_height = h;
        r.axial_acceleration = tank.axial_acceleration;
        r.mesh_scale = scale;
        if (!(s.tolerance > 0))
            return r;
        r.short_of = values_short_of(r, s.tolerance);
        const double next_unknowns = hierarchy.higher.unknowns * ratio * ratio;
        if (r.short_of.empty() || next_unknowns > s.max_unknowns)
            return r;
    }
}

} // namespace

void request_tolerance(SweepSettings& s, double relative, int element_order) {
    // Above 1 % the estimate's own assumption (values in the asymptotic range) is not met.
    constexpr double loosest = 1e-2;
    if (!(relative > 0.0) || !(relative <= loosest))
        throw InputError("--tol must be in (0, 0.01] (relative)");
    // Refused before any work: the refinement would run to the cost limit for nothing.
    if (relative < relative_round_off_floor()) {
        char b[160];
        std::snprintf(b, sizeof b,
                      "--tol %.3g is below the round-off floor %.2g of every error estimate: no "
                      "mesh reaches it (give at least %.2g)",
                      relative, relative_round_off_floor(), relative_round_off_floor());
        throw InputError(b);
    }
    s.tolerance = relative;
    s.problem.element_order = element_order != 0 ? element_order : tolerance_element_order;
    s.problem.mesh.element_order = s.problem.element_order;
}

std::string tolerance_shortfall(const TankCase& tank, const SweepSettings& s,
                                const std::vector<FillResult>& results) {
    std::string out;
    for (const auto& r : results) {
        if (r.short_of.empty())
            continue;
        char b[256];
        std::snprintf(b, sizeof b,
                      "fill %.10g %s: tolerance %.3g not reached at the cost limit (%d unknowns, "
                      "next mesh over %d):",
                      r.fill_height / tank.length_unit, tank.length_unit_name.c_str(), s.tolerance,
                      r.unknowns, s.max_unknowns);
        out += b;
        for (std::size_t k = 0; k < r.short_of.size(); ++k)
            out += (k ? ", " : " ") + r.short_of[k];
        out += "\n";
    }
    return out;
}

ToleranceDiscretisation discretisation_for_tolerance(const TankCase& tank, double fill,
                                                     const fem::ProblemSettings& settings,
                                                     double relative, int element_order) {
    SweepSettings ss;
    ss.problem = settings;
    ss.problem.surface_last_factors = true; // the estimates include the analog's
    request_tolerance(ss, relative, element_order);
    ss.jobs = 1;
    const auto r = run_sweep(tank, {fill}, ss);
    ToleranceDiscretisation out;
    out.problem = ss.problem;
    out.problem.mesh.scale *= r[0].mesh_scale;
    // lambda = sqrt(kappa a): its relative error is half kappa's.
    for (const auto& kappa : r[0].kappa)
        out.largest_lambda_estimate =
            std::max(out.largest_lambda_estimate, 0.5 * kappa.error / kappa.value);
    out.shortfall = tolerance_shortfall(tank, ss, r);
    return out;
}

std::vector<FillResult> run_sweep(const TankCase& tank, const std::vector<double>& fills,
                                  const SweepSettings& s) {
    if (fills.empty())
        throw InputError("sweep: no fill levels");
    const mesh::BoundaryLoop loop = tank.contour.close();
    // Every fill must lie inside the tank before any work starts (ContourError names it).
    for (double h : fills)
        mesh::clip(loop, h);
    fem::ProblemSettings fine = s.problem;
    bool has_m1 = false;
    for (int m : fine.orders)
        has_m1 |= m == 1;
    if (!has_m1)
        fine.orders.push_back(1);
    std::vector<FillResult> out(fills.size());
    std::vector<std::exception_ptr> errors(fills.size());
    std::atomic<std::size_t> next{0};
    ProgressLine progress("sweep", "fills", fills.size(), s.progress);
    auto worker = [&] {
        for (std::size_t i; (i = next++) < fills.size();) {
            try {
                out[i] = solve_fill(loop, fills[i], fine, tank, s);
            } catch (...) {
                errors[i] = std::current_exception();
            }
            progress.step();
        }
    };
    if (s.jobs < 1 || s.jobs > max_jobs)
        throw InputError("-j: give 1.." + std::to_string(max_jobs) + " threads");
    const int jobs = std::min<int>(s.jobs, static_cast<int>(fills.size()));
    std::vector<std::thread> pool;
    try {
        for (int j = 1; j < jobs; ++j)
            pool.emplace_back(worker);
    } catch (const std::system_error& e) {
        next = fills.size(); // the started workers finish their fill and stop
        for (auto& t : pool)
            t.join();
        throw ResourceError("cannot start " + std::to_string(jobs) + " worker threads (" +
                            e.code().message() + "): give fewer with -j");
    }
    worker();
    for (auto& t : pool)
        t.join();
    for (std::size_t i = 0; i < fills.size(); ++i)
        if (errors[i]) {
            char at[64];
            std::snprintf(at, sizeof at, "fill %.10g m: ", fills[i]);
            try {
                std::rethrow_exception(errors[i]);
            } catch (const mesh::MeshError& e) {
                throw mesh::MeshError(at + std::string(e.what()));
            } catch (const fem::NumericalError&) {
                throw; // names its fill already
            } catch (const fem::OutOfMemoryError& e) {
                throw fem::OutOfMemoryError(at + std::string(e.what()));
            } catch (const std::bad_alloc&) {
                throw; // a resource failure (exit 6), not a numerical one
            } catch (const InputError& e) {
                throw InputError(at + std::string(e.what()));
            } catch (const std::exception& e) {
                throw fem::NumericalError(at + std::string(e.what()));
            }
        }
    return out;
}

std::vector<FillResult> run_sweep_at(const TankCase& tank, const std::vector<double>& fills,
                                     const SweepSettings& s,
                                     const std::vector<double>& accelerations) {
    std::vector<FillResult> results;
    try {
        for (double a : accelerations) {
            TankCase at_a = tank;
            at_a.axial_acceleration = a;
            auto part = run_sweep(at_a, fills, s);
            results.insert(results.end(), std::make_move_iterator(part.begin()),
                           std::make_move_iterator(part.end()));
        }
    } catch (const mesh::MeshError& e) {
        throw mesh::MeshError("case " + tank.name + ": " + e.what());
    } catch (const fem::NumericalError& e) {
        throw fem::NumericalError("case " + tank.name + ": " + e.what());
    }
    return results;
}

} // namespace slosh::verify

namespace slosh::verify {

Estimate lambda_of(const FillResult& r, int m, int n) {
    for (std::size_t k = 0; k < r.modes.size(); ++k)
        if (r.modes[k].m == m && r.modes[k].n == n) {
            const double kappa = r.kappa.at(k).value, a = r.surface_radius;
            return {std::sqrt(kappa * a), 0.5 * std::sqrt(a / kappa) * r.kappa.at(k).error};
        }
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    return {none, none};
}

} // namespace slosh::verify
