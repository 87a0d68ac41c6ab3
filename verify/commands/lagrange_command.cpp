// slosh lagrange: the propellant's mass and stiffness matrices in the vehicle's coordinates at
// one fill, for exact potential flow (FEM, with error estimates) and the Lockheed report's
// Lagrangian method (layers following the beam, Bessel-series slosh potentials), side by side
// with their entry-by-entry differences, and the report's named terms.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "fem/propellant_matrices.hpp"
#include "fem/slosh_problem.hpp"
#include "mesh/text_stream.hpp"
#include "verify/analysis/error_estimate.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/cases/shapes_file.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/legacy/lagrangian_method.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/output/quoting.hpp"
#include "verify/report/nastran_bulk.hpp"

namespace slosh::verify {

namespace {

struct Solved {
    fem::PropellantMatrices P;
    fem::MechanicalAnalog analog;
    double zmin = 0, surface_radius = 0, centroid_z = 0;
    double residual = 0; // largest relative eigen-residual of the modes
    int unknowns = 0;
};

Solved solve(fem::SloshProblem& p, double h, const fem::ProblemSettings& s, const TankCase& tank,
             const ShapeSet& shapes, LagrangianMethod* report) {
    p.solve();
    Solved out;
    out.surface_radius = p.region().surface_radius();
    out.centroid_z = p.region_integrals().centroid_z;
    out.unknowns = p.space().size();
    out.zmin = h;
    for (const auto& v : p.space().nodes())
        out.zmin = std::min(out.zmin, v[1]);
    for (const auto& t : shapes.tabulated)
        if (t.z_min > out.zmin || t.z_max < h)
            throw InputError(
                shapes.path + ": shape '" + t.name + "': its rows do not span the liquid (" +
                std::to_string(out.zmin / shapes.length_unit) + " to " +
                std::to_string(h / shapes.length_unit) + " " + shapes.length_unit_name + ")");
    std::vector<double> kappa;
    std::vector<const Eigen::VectorXd*> psi;
    for (const auto& m : p.modes()) {
        kappa.push_back(m.kappa), psi.push_back(&m.psi);
        out.residual = std::max(out.residual, m.residual);
    }
    const double z0 =
        std::isnan(shapes.weight_reference_z) ? out.centroid_z : shapes.weight_reference_z;
    const fem::PropellantInput in{
        tank.density, tank.axial_acceleration, h, p.region_integrals().volume, out.centroid_z, z0};
    try {
        out.P = fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, shapes.shapes,
                                         in, &p.rigid_lid_solver(), &p.impulsive_solver());
        out.analog = p.analog(tank.density, tank.axial_acceleration);
        if (report)
            *report = lagrangian_method(p.space(), h, out.surface_radius, tank.density,
                                        tank.axial_acceleration, shapes.shapes, s.modes);
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(std::string(e.what()) + " (fill " + std::to_string(h) + " m)");
    }
    return out;
}

// Unit of an entry of A (mass) or B (stiffness) between two coordinates (a length or rad) in
// the output system (verify/cases/unit_system.hpp: the report's section uses the same).
DisplayUnit entry_unit(bool stiffness, const std::string& a, const std::string& b,
                       const UnitSystem& system) {
    return propellant_entry_unit(stiffness, (a == "rad") + (b == "rad"), system);
}

} // namespace

int run_lagrange(const LagrangeOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty() || o.shapes_path.empty())
        throw InputError(
            "lagrange: --case FILE, --fill \"<value> <unit>\" and --shapes FILE are required");
    check_ritz_modes(o.modes);
    if (o.format != "table" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be table, csv or json");
    const TankCase tank = load_case(o.case_path);
    auto inputs = case_inputs(tank);
    inputs.push_back({"--shapes", o.shapes_path});
    check_outputs(
        {{"-o", o.output}, {"--nastran", o.nastran}, {"--nastran-analog", o.nastran_analog}},
        inputs);
    const ShapeSet shapes = load_shapes(o.shapes_path);
    const double h = select_fill(tank, o.fill, "--fill");
    const UnitSystem system = unit_system(o.units, tank, "--units");
    const DisplayUnit &L = system.length, &Mu = system.mass, &Au = system.acceleration;
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Ms = us ? "_slug" : "_kg";
    const auto loop = tank.contour.close();
    fem::ProblemSettings fine;
    try {
        fine = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    fine.orders = {1};
    fine.modes = o.modes;
    // The element-order hierarchy p - 1, p, p + 1 on one mesh, the order-p matrices reported (as
    // every sweep output: docs/theory.md, "Error estimates"); the matrix entries are energy
    // functionals of the rigid-lid and mode fields, estimated by the same rule as the analog's
    // values; the round-off floor counts the modes' eigen-residuals.
    LagrangianMethod R;
    fem::SloshProblem base(loop, h, fine);
    base.setup();
    auto higher = base.with_element_order(fine.element_order + 1);
    const Solved f = solve(base, h, fine, tank, shapes, &R);
    const Solved m = solve(higher, h, fine, tank, shapes, nullptr);
    const bool has_lower = fine.element_order > 1;
    Solved c = m; // p = 1: no lower order (its values are replaced by NaN below)
    if (has_lower) {
        auto lower = base.with_element_order(fine.element_order - 1);
        c = solve(lower, h, fine, tank, shapes, nullptr);
    }
    const fem::PropellantMatrices& P = f.P;
    const double residual = std::max({f.residual, m.residual, has_lower ? c.residual : 0.0});
    const Eigen::MatrixXd A = P.A(), Am = m.P.A(), Ac = c.P.A();
    const Eigen::MatrixXd B = P.B(false), Bm = m.P.B(false), Bc = c.P.B(false);
    const Eigen::MatrixXd RA = R.A(), RB = R.B();
    // The report's xi_n are tank-relative, the FEM's absolute: an entry of A with a coordinate that
    // tilts the surface (Theta_a(h) != 0) means different motions in the two, so the report's
    // value is compared with the FEM's in the report's coordinates, xi_rel,n = xi_n + c_n theta(h)
    // (fem::in_vehicle_frame), shown beside the FEM's own, and no relative difference is formed.
    const Eigen::MatrixXd A_rel = fem::in_vehicle_frame(P, h).A();
    auto tilts = [&](int i) { return i < P.q_count() && P.shapes[i].Theta(h) != 0; };
    // error(value, higher order, lower order)
    auto error = [&](double fv, double mv, double cv) {
        return hierarchical_error(has_lower ? cv : NAN, fv, mv, round_off_floor(fv, residual));
    };
    const auto labels = P.labels(), units = P.units();
    // The coordinates' units as printed: the system's length unit, or rad.
    std::vector<std::string> shown_units;
    for (const auto& u : units)
        shown_units.push_back(u == "rad" ? u : L.symbol);
    const int n = static_cast<int>(labels.size()), nq = P.q_count();
    const double z0 =
        std::isnan(shapes.weight_reference_z) ? f.centroid_z : shapes.weight_reference_z;

    struct Entry {
        std::string matrix;
        int i, j;
        std::string unit;
        double fem;
        ErrorEstimate error;
        double report;
        double fem_tank_relative; // the FEM in the report's coordinates (= fem where they agree)
        bool coordinates_differ;
    };
    std::vector<Entry> entries;
    // An entry in the output unit: the value, its error and the report's value divided by it.
    auto entry = [&](const std::string& matrix, int i, int j, bool stiffness, double fv,
                     ErrorEstimate e, double report, double fv_relative = NAN) {
        const DisplayUnit u = entry_unit(stiffness, units[i], units[j], system);
        e.error /= u.si;
        const bool differ = matrix == "A" && (tilts(i) || tilts(j));
        return Entry{
            matrix, i, j, u.symbol, fv / u.si, e, report / u.si, (differ ? fv_relative : fv) / u.si,
            differ};
    };
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            entries.push_back(entry("A", i, j, false, A(i, j), error(A(i, j), Am(i, j), Ac(i, j)),
                                    RA(i, j), A_rel(i, j)));
            if (i >= nq && j >= nq)
                entries.push_back(
                    entry("B", i, j, true, B(i, j), error(B(i, j), Bm(i, j), Bc(i, j)), RB(i, j)));
        }
    for (int i = 0; i < nq; ++i)
        for (int j = i; j < nq; ++j)
            entries.push_back(entry("B_g", i, j, true, P.B_g(i, j),
                                    error(P.B_g(i, j), m.P.B_g(i, j), c.P.B_g(i, j)), NAN));
    // No inf or NaN leaves with exit 0: shapes far beyond the tank's scale (a beam of 1e-300 m,
    // a rotation about 1e300 m) overflow double precision in the matrices.
    for (const auto& e : entries)
        if (!std::isfinite(e.fem) || std::isinf(e.error.error) ||
            (e.matrix != "B_g" && !std::isfinite(e.report)))
            throw fem::NumericalError(
                "lagrange: " + e.matrix + "(" + labels[e.i] + ", " + labels[e.j] +
                ") is not a finite number: the shapes of " + o.shapes_path +
                " overflow double precision at this tank's scale (check their lengths and values)");
    for (const auto& nt : R.named)
        if (!std::isfinite(nt.value))
            throw fem::NumericalError("lagrange: the report's " + nt.name +
                                      " is not finite: the "
                                      "shapes of " +
                                      o.shapes_path + " overflow double precision");

    slosh::mesh::TextStream t;
    char b[512];
    const std::string conventions = "coordinates: the shapes' q_a (unit " + L.symbol +
                                    " or rad), then xi_n = "
                                    "free-surface elevation (" +
                                    L.symbol +
                                    ") at the outer contact "
                                    "line r = a of m = 1 mode n; T = qdot^T A qdot / 2, P = q^T B "
                                    "q / 2. A and B without the weight terms; "
                                    "B_g (FEM) holds the liquid's weight on the deflected beam "
                                    "(beam held axially at the weight reference), to "
                                    "add when the vehicle model does not already carry the "
                                    "axial-acceleration terms. FEM: exact potential "
                                    "flow, xi_n the absolute elevation; report's method: layers "
                                    "follow the beam and its chord, xi_n relative to "
                                    "the tank (docs/theory.md).";
    if (o.format == "table") {
        t << "slosh lagrange: " << tank.name << ", fill " << o.fill << ", shapes " << o.shapes_path
          << "\n";
        const char* l = L.symbol.c_str();
        std::snprintf(b, sizeof b,
                      "liquid mass %.9g %s, surface radius %.9g %s, centre of mass z %.9g %s, "
                      "weight reference z %.9g %s, a_x %.9g %s, %d unknowns (order %d)\n",
                      Mu.from_si(P.liquid_mass), Mu.symbol.c_str(), L.from_si(f.surface_radius), l,
                      L.from_si(f.centroid_z), l, L.from_si(z0), l,
                      Au.from_si(tank.axial_acceleration), Au.symbol.c_str(), f.unknowns,
                      fine.element_order);
        t << b << conventions
          << "\nFEM error: three-mesh estimate (meshes 1.5 and 2.25 times coarser; docs/theory.md, "
             "\"Error estimates\")."
          << "\n\nslosh modes (Ritz basis error = report's method against the FEM):\n";
        for (int k = 0; k < P.x_count(); ++k) {
            std::snprintf(
                b, sizeof b,
                "  xi_%d: kappa FEM %.10g 1/%s, Ritz %.10g 1/%s (relative difference %+.2e)\n",
                k + 1, P.kappa[k] * L.si, L.symbol.c_str(), R.kappa[k] * L.si, L.symbol.c_str(),
                (R.kappa[k] - P.kappa[k]) / P.kappa[k]);
            t << b;
        }
        t << "\nxi_rel,n = xi_n + c_n theta(h): the FEM in the report's tank-relative coordinates "
             "(c_n = X_n / N_n, theta(h) the coordinates' chord rotation at the surface); "
             "difference = report's method - FEM (xi_rel); no relative difference where the "
             "coordinates differ (*)\n";
        std::snprintf(b, sizeof b, "%-4s %-16s %-16s %-9s %17s %11s %18s %17s %17s %10s\n", "",
                      "row", "column", "unit", "FEM", "FEM error", "FEM (xi_rel)",
                      "report's method", "difference", "relative");
        t << b;
        // Entries the report's method does not have, and relative differences of zero entries,
        // print as "-".
        auto number = [](double v, const char* format) {
            char x[64];
            if (std::isnan(v))
                return std::string("-");
            std::snprintf(x, sizeof x, format, v + 0.0); // + 0.0: no "-0"
            return std::string(x);
        };
        for (const auto& e : entries) {
            const double d = e.report - e.fem_tank_relative;
            const std::string rel =
                e.coordinates_differ ? "*" : number(e.fem != 0 ? d / std::abs(e.fem) : NAN, "%.2e");
            std::snprintf(
                b, sizeof b, "%-4s %-16s %-16s %-9s %17s %11s %18s %17s %17s %10s\n",
                e.matrix.c_str(), labels[e.i].c_str(), labels[e.j].c_str(), e.unit.c_str(),
                number(e.fem, "%.10g").c_str(), number(e.error.error, "%.2e").c_str(),
                number(e.fem_tank_relative, "%.10g").c_str(), number(e.report, "%.10g").c_str(),
                number(d, "%.10g").c_str(), rel.c_str());
            t << b;
        }
        t << "\nreport's named terms (dimensionless; T = pi a^3 rho {...} eq. A.2, P = (pi/2) rho "
             "a_x a^2 sum p_nm xi_n "
             "xi_m eq. A.7, lambda_n = kappa_n a):\n";
        for (const auto& nt : R.named) {
            std::snprintf(b, sizeof b, "  %-8s (eq. %s) %17.10g\n", nt.name.c_str(),
                          nt.where.c_str(), nt.value);
            t << b;
        }
    } else if (o.format == "csv") {
        t << "matrix,row,column,unit,fem,fem_error,fem_tank_relative,report_method,difference\n";
        // Entries the report's method does not have are empty fields.
        for (const auto& e : entries) {
            std::snprintf(b, sizeof b, "%s,%s,%s,%s,%.12g,%.3g,", e.matrix.c_str(),
                          csv_field(labels[e.i]).c_str(), csv_field(labels[e.j]).c_str(),
                          e.unit.c_str(), e.fem + 0.0, e.error.error);
            t << b;
            if (!std::isnan(e.report)) {
                std::snprintf(b, sizeof b, "%.12g,%.12g,%.12g", e.fem_tank_relative + 0.0,
                              e.report + 0.0, e.report - e.fem_tank_relative + 0.0);
                t << b;
            } else {
                t << ",,";
            }
            t << "\n";
        }
    } else {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        j["case"] = tank.name;
        j["fill" + Ls] = L.from_si(h);
        j["shapes"] = o.shapes_path;
        j["conventions"] = conventions;
        j["liquid_mass" + Ms] = Mu.from_si(P.liquid_mass);
        j["surface_radius" + Ls] = L.from_si(f.surface_radius);
        j["weight_reference_z" + Ls] = L.from_si(z0);
        j["axial_acceleration" + std::string(us ? "_ft_per_s2" : "_m_per_s2")] =
            Au.from_si(tank.axial_acceleration);
        for (int i = 0; i < n; ++i)
            json_append(j, "coordinates", {{"name", labels[i]}, {"unit", shown_units[i]}});
        for (int k = 0; k < P.x_count(); ++k)
            json_append(j, "kappa_per" + Ls,
                        {{"fem", P.kappa[k] * L.si}, {"report_method", R.kappa[k] * L.si}});
        for (const auto& e : entries) {
            nlohmann::ordered_json je{{"matrix", e.matrix},
                                      {"row", labels[e.i]},
                                      {"column", labels[e.j]},
                                      {"unit", e.unit},
                                      {"fem", e.fem},
                                      {"fem_error", e.error.error},
                                      {"fem_error_rule", to_string(e.error.rule)}};
            if (!std::isnan(e.report)) {
                je["fem_tank_relative"] = e.fem_tank_relative;
                je["report_method"] = e.report;
                je["difference"] = e.report - e.fem_tank_relative;
                je["coordinates_differ"] = e.coordinates_differ;
            }
            json_append(j, "entries", je);
        }
        for (const auto& nt : R.named)
            json_append(
                j, "named_terms",
                {{"name", nt.name}, {"equation", nt.where}, {"unit", "1"}, {"value", nt.value}});
        // The analog with the sweep's column names (slug ft^2 and lbf/ft as NSTS 08209 prints
        // them in US units).
        const fem::MechanicalAnalog& an = f.analog;
        constexpr double foot = foot_m;
        j["analog"] = {{"fixed_mass" + Ms, Mu.from_si(an.fixed_mass)},
                       {"fixed_height" + Ls, L.from_si(an.fixed_height)},
                       {us ? "fixed_inertia_slug_ft2" : "fixed_inertia_kg_m2",
                        system.inertia.from_si(an.fixed_inertia)}};
        const double spring_si = us ? system.force.si / foot : 1.0;
        for (const auto& s : an.modes)
            json_append(j["analog"], "modes",
                        {{"n", s.n},
                         {"mass" + Ms, Mu.from_si(s.mass)},
                         {us ? "spring_lbf_per_ft" : "spring_n_per_m", s.spring / spring_si},
                         {"height" + Ls, L.from_si(s.height)}});
        t << j.dump(2) << "\n";
    }
    OutputFiles files; // written together, only when everything succeeded
    if (!o.nastran.empty() || !o.nastran_analog.empty()) {
        const NastranIds ids;
        char run[160];
        std::snprintf(run, sizeof run,
                      " (%.10g m), %d unknowns (order %d); liquid mass %.10g kg, a_x %.10g m/s^2.",
                      h, f.unknowns, fine.element_order, P.liquid_mass, tank.axial_acceleration);
        const std::vector<std::string> header = {"slosh lagrange: case " + tank.name + ", shapes " +
                                                 o.shapes_path + ", preset " + o.preset +
                                                 ", fill " + o.fill + run};
        try {
            if (!o.nastran.empty()) {
                NastranMatrices nm;
                nm.header = header;
                nm.header.push_back(conventions);
                nm.labels = labels;
                nm.units = units;
                nm.dofs = nastran_dofs(shapes.shapes, P.x_count(), ids);
                nm.A = A;
                nm.B = B;
                nm.B_g = P.B_g;
                files.add(o.nastran, nastran_matrices(nm, ids));
            }
            if (!o.nastran_analog.empty())
                files.add(
                    o.nastran_analog,
                    nastran_analog(f.analog, tank_grid_height(shapes.shapes, z0), header, ids));
        } catch (const std::runtime_error& e) {
            throw fem::NumericalError(e.what());
        }
    }
    if (o.output.empty())
        out << t.str();
    else
        files.add(o.output, t.str());
    files.commit();
    return 0;
}

} // namespace slosh::verify
