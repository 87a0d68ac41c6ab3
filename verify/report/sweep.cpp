#include "verify/report/sweep.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "mesh/mesher.hpp"

namespace slosh::verify {

double richardson_error(double fine, double coarse, double ratio, double order) {
    // Roache's grid convergence index for two grids (J. Fluids Eng. 116 (1994) 405): safety
    // factor 3, because two unstructured meshes are not nested and the observed order is not
    // measured.
    constexpr double two_grid_safety = 3.0;
    return two_grid_safety * std::abs(fine - coarse) / (std::pow(ratio, order) - 1.0);
}

namespace {

struct Solved {
    std::vector<fem::Mode> modes;
    fem::MechanicalAnalog analog;
    double volume, radius;
    int unknowns;
    std::vector<BesselSeriesMode> bessel;
};

Solved solve_one(const mesh::BoundaryLoop& loop, double h, const fem::ProblemSettings& ps, const TankCase& tank,
                 bool ritz) {
    fem::SloshProblem p(loop, h, ps);
    p.setup();
    p.solve();
    Solved s;
    s.modes = p.modes();
    s.volume = p.region().volume();
    s.radius = p.region().surface_radius();
    s.unknowns = p.space().size();
    s.analog = p.analog(tank.density, tank.axial_acceleration);
    if (ritz) s.bessel = bessel_series(p.space(), h, s.radius, tank.density).modes;
    for (auto& m : s.modes) m.psi.resize(0); // not needed past this point; keeps sweeps small
    return s;
}

} // namespace

std::vector<FillResult> run_sweep(const TankCase& tank, const std::vector<double>& fills, const SweepSettings& s) {
    if (fills.empty()) throw InputError("sweep: no fill levels");
    const mesh::BoundaryLoop loop = tank.contour.close();
    // Every fill must lie inside the tank before any work starts (ContourError names it).
    for (double h : fills) mesh::clip(loop, h);
    fem::ProblemSettings fine = s.problem;
    bool has_m1 = false;
    for (int m : fine.orders) has_m1 |= m == 1;
    if (!has_m1) fine.orders.push_back(1);
    fem::ProblemSettings coarse = fine;
    coarse.mesh.scale *= s.coarsening;
    // Orders of convergence for the estimate: 2p for eigenvalues; p for the analog's
    // functionals, a conservative rate because the impulsive problems are singular at the
    // contact line (docs/theory.md, "Error estimates").
    const double p = fine.element_order;

    std::vector<FillResult> out(fills.size());
    std::vector<std::exception_ptr> errors(fills.size());
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex print;
    auto worker = [&] {
        for (std::size_t i; (i = next++) < fills.size();) {
            try {
                const Solved f = solve_one(loop, fills[i], fine, tank, s.bessel_series);
                const Solved c = solve_one(loop, fills[i], coarse, tank, false);
                FillResult r;
                r.fill_height = fills[i];
                r.volume = f.volume;
                r.surface_radius = f.radius;
                r.liquid_mass = f.analog.liquid_mass;
                r.unknowns = f.unknowns;
                r.modes = f.modes;
                r.bessel = f.bessel;
                for (std::size_t k = 0; k < f.modes.size(); ++k)
                    r.kappa.push_back({f.modes[k].kappa, richardson_error(f.modes[k].kappa, c.modes[k].kappa, s.coarsening, 2 * p)});
                r.analog = f.analog;
                auto est = [&](double a, double b) { return Estimate{a, richardson_error(a, b, s.coarsening, p)}; };
                for (std::size_t k = 0; k < f.analog.modes.size(); ++k) {
                    r.slosh_mass.push_back(est(f.analog.modes[k].mass, c.analog.modes[k].mass));
                    r.slosh_depth.push_back(est(f.analog.modes[k].depth, c.analog.modes[k].depth));
                }
                r.fixed_mass = est(f.analog.fixed_mass, c.analog.fixed_mass);
                r.fixed_height = est(f.analog.fixed_height, c.analog.fixed_height);
                r.impulsive_mass = est(f.analog.impulsive_mass, c.analog.impulsive_mass);
                r.fixed_inertia = est(f.analog.fixed_inertia, c.analog.fixed_inertia);
                out[i] = std::move(r);
            } catch (...) {
                errors[i] = std::current_exception();
            }
            const std::size_t d = ++done;
            if (s.progress) {
                std::lock_guard<std::mutex> lock(print);
                std::fprintf(stderr, "\rsweep: %zu/%zu fills", d, fills.size());
                if (d == fills.size()) std::fprintf(stderr, "\n");
            }
        }
    };
    const int jobs = std::max(1, std::min<int>(s.jobs, static_cast<int>(fills.size())));
    std::vector<std::thread> pool;
    for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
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
            } catch (const std::exception& e) {
                throw fem::NumericalError(at + std::string(e.what()));
            }
        }
    return out;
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
