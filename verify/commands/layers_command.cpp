// slosh layers: lateral force distribution over propellant layers for the first m = 1 modes,
// from the FEM mode's wall pressure and from the Bessel-series Ritz functions (the Lockheed
// report's eqs. 3.9-3.14: cumulative coefficient up to each layer and its per-layer difference).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <sstream>

#include "fem/force_distribution.hpp"
#include "fem/propellant_matrices.hpp"
#include "fem/quadrature.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/text_stream.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/legacy/bessel_series.hpp"
#include "verify/legacy/lagrangian_method.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/output_paths.hpp"

namespace slosh::verify {

namespace {

// The three coefficient families of the report's eqs. 3.9-3.13 (coupling note, section 4), per
// layer: cumulative lateral force on the wall below each layer top per unit lateral acceleration
// (A, kg), per unit angular acceleration about z_ref (B, kg m), slosh coordinates held, and per
// unit a_x xi_n (C, kg/m); the force on the tank is minus the coefficient times the acceleration.
// FEM: the wall pressure of chi_a and psi_n, with the wall moment about z_ref beside it; the
// report's method: the layers' lateral momentum (rigid part rho pi int W r^2 dz by the divergence
// theorem) and the Ritz modes' wall pressure.
// Gauss points across a layer's cut: the Ritz functions J_1(j r) e^{j z} of the ten-function
// basis oscillate at most a few times across the radius.
constexpr int cut_points = 32;
// Bisection steps for the wall's radius at a height: 2^-60 of an edge's parameter range.
constexpr int bisection_steps = 60;

// The liquid's section radius at height z below the free surface: the largest radius where a
// wall edge crosses z.
double section_radius(const fem::FunctionSpace& V, double z) {
    double R = 0;
    for (const auto& e : V.boundary()) {
        if (e.tag != mesh::BoundaryTag::wall)
            continue;
        double t0 = 0, t1 = 1;
        double z0 = V.edge_point(e, t0).z, z1 = V.edge_point(e, t1).z;
        if ((z0 - z) * (z1 - z) > 0)
            continue;
        for (int k = 0; k < bisection_steps; ++k) {
            const double tm = 0.5 * (t0 + t1), zm = V.edge_point(e, tm).z;
            if ((z0 - z) * (zm - z) <= 0)
                t1 = tm, z1 = zm;
            else
                t0 = tm, z0 = zm;
        }
        R = std::max(R, V.edge_point(e, 0.5 * (t0 + t1)).r);
    }
    return R;
}

std::string families(const LayersOptions& o, const TankCase& tank, fem::SloshProblem& p, double h,
                     const std::vector<double>& tops, const UnitSystem& system) {
    const double a = p.region().surface_radius(), zg = p.region_integrals().centroid_z;
    const double z_ref =
        o.about.empty() ? zg : coordinate_in_range(parse_length(o.about, "--about"), "--about");
    const std::vector<fem::DeflectionShape> shapes{fem::rigid_translation("lateral"),
                                                   fem::rigid_rotation(z_ref, "angular")};
    std::vector<double> kappa;
    std::vector<const Eigen::VectorXd*> psi;
    for (const auto& m : p.modes())
        kappa.push_back(m.kappa), psi.push_back(&m.psi);
    const fem::PropellantInput in{
        tank.density, tank.axial_acceleration, h, p.region_integrals().volume, zg, zg};
    const auto P = fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, shapes, in,
                                            &p.rigid_lid_solver(), &p.impulsive_solver());
    const auto R =
        lagrangian_method(p.space(), h, a, tank.density, tank.axial_acceleration, shapes, o.modes);
    const double rho = tank.density, pi = std::numbers::pi;
    const auto& V = p.space();
    auto nodal = [&](const Eigen::VectorXd& u) {
        return [&V, &u](const fem::SurfaceEdge& e, double t) {
            return V.edge_point(e, t).value(e, u, V.order());
        };
    };
    BesselSeriesOptions bo;
    auto ritz = [&, bo](int n) {
        const Eigen::VectorXd c = R.coefficients.col(n);
        return [c, bo, h, a](const fem::SurfaceEdge&, double, double r, double z) {
            return bessel_series_mode(c, bo, h, a, r, z);
        };
    };
    struct Row {
        std::string family, coordinate, unit, moment_unit;
        std::vector<double> fem, moment, report, report_moment;
        double si = 1.0, moment_si = 1.0; // SI units per output unit of the force and moment
    };
    std::vector<Row> rows;
    // rho pi int r u dz below each top, and the moment rho pi int u r ((z - z_ref) dz + r dr).
    auto force_of = [&](auto u) {
        return fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge& e, double t, const fem::EdgePoint& q) {
                return rho * pi * q.r * u(e, t) * q.dz;
            },
            tops);
    };
    auto moment_of = [&](auto u) {
        return fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge& e, double t, const fem::EdgePoint& q) {
                return rho * pi * u(e, t) * q.r * ((q.z - z_ref) * q.dz + q.r * q.dr);
            },
            tops);
    };
    auto rigid = [&](const fem::DeflectionShape& s) {
        return fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge&, double, const fem::EdgePoint& q) {
                return rho * pi * s.W(q.z) * q.r * q.r * q.dz;
            },
            tops);
    };
    // The report's moments: the layers' share of A[angular][a] (eq. A.1 with the layer velocity
    // of eq. 3.2), rho pi int (2 (z - z_ref) W_a + r^2 Theta^c_a) r dr dz below each top, as the
    // wall integral rho pi int ((z - z_ref) W_a r^2 + Theta^c_a r^4 / 4) dz (Green's theorem in
    // r: the cuts, the surface and the axis have dz = 0 or r = 0).
    auto rigid_moment = [&](const fem::DeflectionShape& s) {
        return fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge&, double, const fem::EdgePoint& q) {
                const double r2 = q.r * q.r;
                return rho * pi * ((q.z - z_ref) * s.W(q.z) * r2 + s.layer_rotation * r2 * r2 / 4) *
                       q.dz;
            },
            tops);
    };
    rows.push_back({"A", "lateral", "kg", "kg m", force_of(nodal(P.chi[0])),
                    moment_of(nodal(P.chi[0])), rigid(shapes[0]), rigid_moment(shapes[0])});
    rows.push_back({"B", "angular", "kg m", "kg m^2", force_of(nodal(P.chi[1])),
                    moment_of(nodal(P.chi[1])), rigid(shapes[1]), rigid_moment(shapes[1])});
    for (int n = 0; n < o.modes; ++n) {
        rows.push_back({"C",
                        "xi_" + std::to_string(n + 1),
                        "kg/m",
                        "kg",
                        force_of(nodal(P.psi[n])),
                        moment_of(nodal(P.psi[n])),
                        {},
                        {}});
    }
    // The report's slosh family: the Ritz modes' wall pressure, and as moment the layers' share
    // of kappa_n A[angular][xi_n], rho pi int [(z - z_ref)(psi_r + psi/r) - r psi_z] r dr dz
    // below each top: by Green's theorem the wall moment of the pressure minus
    // rho pi int_0^R r^2 psi dr across the top (the layer's cut, or the free surface above h),
    // R the section's radius there (the section a disc about the axis, as the report's layers).
    const fem::LineRule cut_rule = fem::gauss_legendre(cut_points);
    std::vector<double> cut_radius;
    for (double top : tops)
        cut_radius.push_back(top >= h ? a : section_radius(V, top));
    for (int n = 0; n < o.modes; ++n) {
        const auto f = ritz(n);
        rows[2 + n].report = fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge& e, double t, const fem::EdgePoint& q) {
                return rho * pi * q.r * f(e, t, q.r, q.z) * q.dz;
            },
            tops);
        rows[2 + n].report_moment = fem::wall_integral_below(
            V,
            [&](const fem::SurfaceEdge& e, double t, const fem::EdgePoint& q) {
                return rho * pi * f(e, t, q.r, q.z) * q.r * ((q.z - z_ref) * q.dz + q.r * q.dr);
            },
            tops);
        for (std::size_t k = 0; k < tops.size(); ++k) {
            const double z = std::min(tops[k], h), radius = cut_radius[k];
            double cut = 0;
            for (std::size_t g = 0; g < cut_rule.x.size(); ++g) {
                const double r = radius * cut_rule.x[g];
                cut += cut_rule.w[g] * radius * r * r * f(V.boundary().front(), 0.0, r, z);
            }
            rows[2 + n].report_moment[k] -= rho * pi * cut;
        }
    }
    // The coefficients in the system asked for: mass, mass x length, mass / length, with the
    // length unit of the system (slug in, not slug ft, beside heights in inches).
    const DisplayUnit &Lu = system.length, &Mu = system.mass;
    const double u = Lu.si;
    const std::string& un = Lu.symbol;
    const std::string M = Mu.symbol, ML = M + " " + un, ML2 = ML + "^2", M_L = M + "/" + un;
    for (auto& r : rows) {
        if (r.family == "A")
            r.unit = M, r.si = Mu.si, r.moment_unit = ML, r.moment_si = Mu.si * u;
        else if (r.family == "B")
            r.unit = ML, r.si = Mu.si * u, r.moment_unit = ML2, r.moment_si = Mu.si * u * u;
        else
            r.unit = M_L, r.si = Mu.si / u, r.moment_unit = M, r.moment_si = Mu.si;
        for (auto* v : {&r.fem, &r.report})
            for (double& x : *v)
                x /= r.si;
        for (auto* v : {&r.moment, &r.report_moment})
            for (double& x : *v)
                x /= r.moment_si;
    }
    slosh::mesh::TextStream t;
    char b[512];
    if (o.format == "text") {
        t << "slosh layers --families: " << tank.name << ", fill " << o.fill << ", " << o.layers
          << " layers from the lowest point\n";
        std::snprintf(b, sizeof b,
                      "rotation about z_ref = %.9g %s; slosh coordinates xi_n = elevation at the "
                      "contact line (%s)\n",
                      z_ref / u, un.c_str(), un.c_str());
        t << b;
        t << "coefficients of the report's eqs. 3.9-3.13: force on the wall below the layer top = "
             "-(coefficient) x (lateral\n"
             "acceleration | angular acceleration | a_x xi_n), slosh coordinates held; FEM wall "
             "pressure (exact potential flow)\n"
             "and the report's method (layers following the beam, Ritz modes); the moments about "
             "z_ref of both beside them\n";
        for (const auto& r : rows) {
            const std::string U = " [" + r.unit + "]", MU = " [" + r.moment_unit + "]";
            std::snprintf(b, sizeof b, "\n%s (%s)\n%14s %24s %24s %24s %24s %24s %24s\n",
                          r.family.c_str(), r.coordinate.c_str(), ("top [" + un + "]").c_str(),
                          ("FEM cum" + U).c_str(), ("FEM layer" + U).c_str(),
                          ("FEM moment cum" + MU).c_str(), ("report cum" + U).c_str(),
                          ("report layer" + U).c_str(), ("report moment cum" + MU).c_str());
            t << b;
            for (int k = 0; k < o.layers; ++k) {
                std::snprintf(b, sizeof b, "%14.6g %24.9g %24.9g %24.9g %24.9g %24.9g %24.9g\n",
                              tops[k] / u, r.fem[k], r.fem[k] - (k ? r.fem[k - 1] : 0.0),
                              r.moment[k], r.report[k], r.report[k] - (k ? r.report[k - 1] : 0.0),
                              r.report_moment[k]);
                t << b;
            }
        }
    } else {
        t << "family,coordinate,layer,top_" << un
          << ",unit,fem_cumulative,fem_layer,fem_moment_cumulative,moment_unit,report_cumulative,"
             "report_layer,report_moment_cumulative\n";
        for (const auto& r : rows)
            for (int k = 0; k < o.layers; ++k) {
                std::snprintf(b, sizeof b,
                              "%s,%s,%d,%.10g,%s,%.12g,%.12g,%.12g,%s,%.12g,%.12g,%.12g\n",
                              r.family.c_str(), r.coordinate.c_str(), k + 1, tops[k] / u,
                              r.unit.c_str(), r.fem[k], r.fem[k] - (k ? r.fem[k - 1] : 0.0),
                              r.moment[k], r.moment_unit.c_str(), r.report[k],
                              r.report[k] - (k ? r.report[k - 1] : 0.0), r.report_moment[k]);
                t << b;
            }
    }
    return t.str();
}

} // namespace

int run_layers(const LayersOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty())
        throw InputError("layers: --case FILE and --fill \"<value> <unit>\" are required");
    if (o.layers < 1 || o.layers > 1000)
        throw InputError("--layers must be 1..1000");
    check_ritz_modes(o.modes); // the report's slosh family is among the outputs
    if (o.format != "text" && o.format != "csv")
        throw InputError("--format must be text or csv");
    const TankCase tank = load_case(o.case_path);
    check_outputs({{"-o", o.output}}, case_inputs(tank));
    const double h = select_fill(tank, o.fill, "--fill");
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
    for (const auto& v : p.space().nodes())
        zmin = std::min(zmin, v[1]);
    std::vector<double> tops;
    for (int k = 1; k <= o.layers; ++k)
        tops.push_back(zmin + (h - zmin) * k / o.layers);
    if (o.families) {
        const std::string text =
            families(o, tank, p, h, tops, unit_system(o.units, tank, "--units"));
        if (o.output.empty())
            out << text;
        else
            write_file_atomic(o.output, text);
        return 0;
    }
    std::vector<std::vector<double>> fem_c, ritz_c;
    for (int n = 0; n < o.modes; ++n) {
        fem_c.push_back(fem::lateral_force_below(p.space(), p.modes()[n].psi, tops));
        if (n < static_cast<int>(ritz.modes.size())) {
            const Eigen::VectorXd c = ritz.modes[n].coefficients;
            ritz_c.push_back(fem::lateral_force_below(
                p.space(),
                [&](double r, double z) { return bessel_series_mode(c, bo, h, a, r, z); }, tops));
        }
    }
    const UnitSystem system = unit_system(o.units, tank, "--units");
    const double u = system.length.si;
    const std::string& un = system.length.symbol;
    // The coefficients have the unit 1/length (per output length unit: times u).
    for (auto* table : {&fem_c, &ritz_c})
        for (auto& mode : *table)
            for (double& c : mode)
                c *= u;
    const std::string per = "[1/" + un + "]";
    slosh::mesh::TextStream t;
    char b[256];
    if (o.format == "text") {
        std::snprintf(b, sizeof b, "%.6g %s", h / u, un.c_str());
        t << "slosh layers: " << tank.name << ", fill " << o.fill << " (h = " << b << "), "
          << o.layers << " layers from the lowest point\n";
        t << "coefficient C_n(z) = pi int_{W below z} r Psi_n dz / X_n " << per
          << " (cumulative, eq. 3.9 form) and its\n"
             "layer share C_n(z_m) - C_n(z_m-1) (eq. 3.14); FEM from the wall pressure, Ritz from "
             "the Bessel series\n";
        for (int n = 0; n < o.modes; ++n) {
            std::snprintf(
                b, sizeof b, "\nmode %d: FEM lambda %.6f, Bessel-series lambda %.6f\n", n + 1,
                std::sqrt(p.modes()[n].kappa * a),
                n < static_cast<int>(ritz.modes.size()) ? std::sqrt(ritz.modes[n].kappa * a) : NAN);
            t << b;
            std::snprintf(b, sizeof b, "%14s %16s %16s %16s %16s", ("top [" + un + "]").c_str(),
                          ("FEM cum " + per).c_str(), ("FEM layer " + per).c_str(),
                          ("Ritz cum " + per).c_str(), ("Ritz layer " + per).c_str());
            t << b
              << (tank.has_station ? "  " + std::string("station [") + un + "]" : std::string())
              << "\n";
            for (int k = 0; k < o.layers; ++k) {
                const double f = fem_c[n][k], fp = k ? fem_c[n][k - 1] : 0.0;
                const bool has = n < static_cast<int>(ritz_c.size());
                const double r = has ? ritz_c[n][k] : NAN,
                             rp = has ? (k ? ritz_c[n][k - 1] : 0.0) : NAN;
                std::snprintf(b, sizeof b, "%14.6g %16.9g %16.9g %16.9g %16.9g", tops[k] / u, f,
                              f - fp, r, r - rp);
                t << b;
                if (tank.has_station) {
                    std::snprintf(b, sizeof b, " %14.6g", tank.station(tops[k]) / u);
                    t << b;
                }
                t << "\n";
            }
        }
    } else {
        t << "mode,layer,top_" << un << ",fem_cumulative_per_" << un << ",fem_layer_per_" << un
          << ",ritz_cumulative_per_" << un << ",ritz_layer_per_" << un << "\n";
        for (int n = 0; n < o.modes; ++n)
            for (int k = 0; k < o.layers; ++k) {
                const bool has = n < static_cast<int>(ritz_c.size());
                std::snprintf(b, sizeof b, "%d,%d,%.10g,%.10g,%.10g,%.10g,%.10g\n", n + 1, k + 1,
                              tops[k] / u, fem_c[n][k], fem_c[n][k] - (k ? fem_c[n][k - 1] : 0.0),
                              has ? ritz_c[n][k] : NAN,
                              has ? ritz_c[n][k] - (k ? ritz_c[n][k - 1] : 0.0) : NAN);
                t << b;
            }
    }
    if (o.output.empty())
        out << t.str();
    else
        write_file_atomic(o.output, t.str());
    return 0;
}

} // namespace slosh::verify
