// slosh layers: lateral force distribution over propellant layers for the first m = 1 modes,
// from the FEM mode's wall pressure and from the Bessel-series Ritz functions (the Lockheed
// report's eqs. 3.9-3.14: cumulative coefficient up to each layer and its per-layer difference).
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "fem/force_distribution.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/report/atomic_file.hpp"
#include "verify/report/output_paths.hpp"
#include "verify/legacy/bessel_series.hpp"
#include "verify/commands/commands.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

int run_layers(const LayersOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty()) throw InputError("layers: --case FILE and --fill \"<value> <unit>\" are required");
    if (o.layers < 1 || o.layers > 1000) throw InputError("--layers must be 1..1000");
    if (o.modes < 1 || o.modes > 10) throw InputError("--modes must be 1..10 (the Ritz basis has 10 functions)");
    if (o.format != "text" && o.format != "csv") throw InputError("--format must be text or csv");
    const TankCase tank = load_case(o.case_path);
    check_outputs({{"-o", o.output}}, case_inputs(tank));
    const double h = parse_length(o.fill, "--fill");
    const auto loop = tank.contour.close();
    auto s = fem::preset(o.preset);
    s.orders = {1};
    s.modes = o.modes;
    fem::SloshProblem p(loop, h, s);
    p.setup();
    p.solve();
    const double a = p.region().surface_radius();
    BesselSeriesOptions bo;
    bo.modes = o.modes;
    const auto ritz = bessel_series(p.space(), h, a, tank.density, bo);
    // Layers of equal height from the lowest point of the liquid to the surface.
    double zmin = h;
    for (const auto& v : p.space().nodes()) zmin = std::min(zmin, v[1]);
    std::vector<double> tops;
    for (int k = 1; k <= o.layers; ++k) tops.push_back(zmin + (h - zmin) * k / o.layers);
    std::vector<std::vector<double>> fem_c, ritz_c;
    for (int n = 0; n < o.modes; ++n) {
        fem_c.push_back(fem::lateral_force_below(p.space(), p.modes()[n].psi, tops));
        if (n < static_cast<int>(ritz.modes.size())) {
            const Eigen::VectorXd c = ritz.modes[n].coefficients;
            ritz_c.push_back(fem::lateral_force_below(
                p.space(), [&](double r, double z) { return bessel_series_mode(c, bo, h, a, r, z); }, tops));
        }
    }
    const double u = tank.length_unit;
    const std::string& un = tank.length_unit_name;
    std::ostringstream t;
    char b[256];
    if (o.format == "text") {
        t << "slosh layers: " << tank.name << ", fill " << o.fill << ", " << o.layers << " layers from the lowest point\n";
        t << "coefficient C_n(z) = pi int_{W below z} r Psi_n dz / X_n [1/m] (cumulative, eq. 3.9 form) and its\n"
             "layer share C_n(z_m) - C_n(z_m-1) (eq. 3.14); FEM from the wall pressure, Ritz from the Bessel series\n";
        for (int n = 0; n < o.modes; ++n) {
            std::snprintf(b, sizeof b, "\nmode %d: FEM lambda %.6f, Bessel-series lambda %.6f\n", n + 1,
                          std::sqrt(p.modes()[n].kappa * a),
                          n < static_cast<int>(ritz.modes.size()) ? std::sqrt(ritz.modes[n].kappa * a) : NAN);
            t << b;
            std::snprintf(b, sizeof b, "%14s %16s %16s %16s %16s\n", ("top [" + un + "]").c_str(), "FEM cum [1/m]",
                          "FEM layer [1/m]", "Ritz cum [1/m]", "Ritz layer [1/m]");
            t << b;
            for (int k = 0; k < o.layers; ++k) {
                const double f = fem_c[n][k], fp = k ? fem_c[n][k - 1] : 0.0;
                const bool has = n < static_cast<int>(ritz_c.size());
                const double r = has ? ritz_c[n][k] : NAN, rp = has ? (k ? ritz_c[n][k - 1] : 0.0) : NAN;
                std::snprintf(b, sizeof b, "%14.6g %16.9g %16.9g %16.9g %16.9g\n", tops[k] / u, f, f - fp, r, r - rp);
                t << b;
            }
        }
    } else {
        t << "mode,layer,top_" << un << ",fem_cumulative_per_m,fem_layer_per_m,ritz_cumulative_per_m,ritz_layer_per_m\n";
        for (int n = 0; n < o.modes; ++n)
            for (int k = 0; k < o.layers; ++k) {
                const bool has = n < static_cast<int>(ritz_c.size());
                std::snprintf(b, sizeof b, "%d,%d,%.10g,%.10g,%.10g,%.10g,%.10g\n", n + 1, k + 1, tops[k] / u, fem_c[n][k],
                              fem_c[n][k] - (k ? fem_c[n][k - 1] : 0.0), has ? ritz_c[n][k] : NAN,
                              has ? ritz_c[n][k] - (k ? ritz_c[n][k - 1] : 0.0) : NAN);
                t << b;
            }
    }
    if (o.output.empty()) out << t.str();
    else write_file_atomic(o.output, t.str());
    return 0;
}

} // namespace slosh::verify
