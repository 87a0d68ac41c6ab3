// slosh bench: accuracy and cost of the flat-bottom cylinder over element orders and mesh sizes.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "fem/slosh_problem.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/legacy/bessel.hpp"

#include <chrono>
#include <thread>

namespace slosh::verify {

namespace {
double peak_memory_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

mesh::BoundaryLoop cylinder(double radius, double height) {
    mesh::Contour c;
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{0, 0}, mesh::Point{radius, 0}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{radius, 0}, mesh::Point{radius, height}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{radius, height}, mesh::Point{0, height}));
    return c.close();
}

fem::Ordering ordering_of(const std::string& name) {
    for (auto o : {fem::Ordering::surface_last, fem::Ordering::amd, fem::Ordering::metis,
                   fem::Ordering::nested_dissection, fem::Ordering::automatic})
        if (name == fem::to_string(o))
            return o;
    throw InputError("--orderings: unknown ordering '" + name +
                     "' (surface-last, amd, metis, nesdis, auto)");
}

fem::Factorization factorization_of(const std::string& name) {
    for (auto f : {fem::Factorization::simplicial, fem::Factorization::supernodal})
        if (name == fem::to_string(f))
            return f;
    throw InputError("--factorizations: unknown factor kind '" + name +
                     "' (simplicial, supernodal)");
}
} // namespace

namespace {
int bench_sweep(const BenchOptions& o, std::ostream& out) {
    const TankCase tank = load_case(o.sweep_case);
    if (tank.table_walls.empty())
        throw InputError(o.sweep_case + ": the sweep benchmark needs a table wall");
    const auto loop = tank.contour.close();
    std::vector<double> fills;
    for (double z : tank.table_walls[0].z)
        if (z > loop.z_min + 1e-9 * loop.length_scale && z < loop.z_max - 1e-9 * loop.length_scale)
            fills.push_back(z);
    SweepSettings s;
    s.problem = fem::preset("medium");
    s.problem.orders = {1};
    s.problem.modes = 5;
    s.jobs = o.jobs > 0 ? o.jobs : default_jobs();
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_sweep(tank, fills, s);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long unknowns = 0;
    for (const auto& f : r)
        unknowns += f.unknowns;
    char line[512];
    std::snprintf(
        line, sizeof line,
        "slosh bench: sweep of %s over %zu table rows, m = 1, 5 modes, analog and error estimate, "
        "P%d, %d threads\n%s\n"
        "wall time %.3f s, %.1f ms per fill, mean %ld unknowns per reported mesh, peak memory %.1f "
        "MiB\n",
        tank.name.c_str(), fills.size(), s.problem.element_order, s.jobs,
        hierarchy_estimate_sentence().c_str(), wall, 1e3 * wall / static_cast<double>(fills.size()),
        unknowns / static_cast<long>(fills.size()), peak_memory_mib());
    out << line;
    return 0;
}
} // namespace

int run_bench(const BenchOptions& o, std::ostream& out) {
    // The cylinder is defined in metres: SI unless --units us asks for inches (checked for the
    // sweep benchmark too, which prints no length).
    TankCase metres;
    metres.length_unit_name = "m";
    const DisplayUnit L = unit_system(o.units, metres, "--units").length;
    if (!o.sweep_case.empty())
        return bench_sweep(o, out);
    if (!(o.depth_ratio > 0.0))
        throw InputError("--depth must be positive");
    if (o.modes < 1 || o.m < 0 || o.repeats < 1)
        throw InputError("--modes, --m, --repeats out of range");
    if (o.threads < 1)
        throw InputError("--threads must be at least 1");
    std::vector<fem::Ordering> orderings;
    std::vector<fem::Factorization> factorizations;
    for (const auto& n : o.orderings)
        orderings.push_back(ordering_of(n));
    for (const auto& n : o.factorizations)
        factorizations.push_back(factorization_of(n));
    if (orderings.empty() || factorizations.empty())
        throw InputError("--orderings, --factorizations: give at least one");
    constexpr double radius = 1.0;
    const double depth = o.depth_ratio * radius;
    const auto loop = cylinder(radius, 2.0 * depth);
    char line[512];
    std::snprintf(line, sizeof line,
                  "slosh bench: flat-bottom cylinder R = %g %s, h/R = %g, m = %d, first %d modes, "
                  "best of %d runs, assembly on %d thread%s\n",
                  L.from_si(radius), L.symbol.c_str(), o.depth_ratio, o.m, o.modes, o.repeats,
                  o.threads, o.threads == 1 ? "" : "s");
    out << line;
    out << "   P  size [a]  triangles  unknowns  ordering      factor  mesh [s]  assembly [s]  "
           "factor [s]  eigen [s]"
           "  total [s]  peak mem [MiB]  max rel error [-]\n";
    for (int p : o.element_orders)
        for (double hs : o.sizes)
            for (fem::Ordering ordering : orderings)
                for (fem::Factorization factorization : factorizations) {
                    // The condensed factor is simplicial: one row, not one per factor kind.
                    if (ordering == fem::Ordering::surface_last &&
                        factorization != factorizations.front())
                        continue;
                    fem::ProblemSettings s;
                    s.element_order = p;
                    s.mesh.surface_size = hs;
                    s.mesh.global_size = 2.5 * hs;
                    s.orders = {o.m};
                    s.modes = o.modes;
                    s.threads = o.threads;
                    s.eigen.ordering = ordering;
                    s.surface_last_factors = false; // modes only: the ordering asked for
                    s.eigen.factorization = factorization;
                    check_orders(s.orders, s, "--m"); // an order the mesh resolves
                    fem::Timings best{1e300, 1e300, 1e300, 1e300};
                    double best_total = 1e300, err = 0;
                    std::size_t tris = 0;
                    int dofs = 0;
                    for (int k = 0; k < o.repeats; ++k) {
                        fem::SloshProblem problem(loop, depth, s);
                        problem.setup();
                        problem.solve();
                        const auto& t = problem.timings();
                        const double total =
                            t.meshing + t.assembly + t.factorization + t.eigensolution;
                        if (total < best_total)
                            best_total = total, best = t;
                        tris = problem.triangulation().triangles.size();
                        dofs = problem.space().size();
                        err = 0;
                        for (const auto& md : problem.modes())
                            err = std::max(
                                err, std::abs(md.kappa / cylinder_kappa(md.m, md.n, radius, depth) -
                                              1.0));
                    }
                    std::snprintf(line, sizeof line,
                                  "%4d %9.4f %10zu %9d  %-8s %10s %9.4f %13.4f %11.4f %10.4f "
                                  "%10.4f %15.1f %18.3e\n",
                                  p, hs, tris, dofs, fem::to_string(ordering).c_str(),
                                  fem::to_string(factorization).c_str(), best.meshing,
                                  best.assembly, best.factorization, best.eigensolution, best_total,
                                  peak_memory_mib(), err);
                    out << line << std::flush;
                }
    return 0;
}

} // namespace slosh::verify
