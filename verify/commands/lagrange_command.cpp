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
#include "verify/cases/shapes_file.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/commands/commands.hpp"
#include "verify/report/error_estimate.hpp"
#include "verify/legacy/lagrangian_method.hpp"
#include "verify/report/atomic_file.hpp"
#include "verify/report/nastran_bulk.hpp"
#include "verify/report/output_paths.hpp"
#include "verify/report/sweep.hpp"

namespace slosh::verify {

namespace {

constexpr int max_ritz_modes = 10;

struct Solved {
    fem::PropellantMatrices P;
    fem::MechanicalAnalog analog;
    double zmin = 0, surface_radius = 0, centroid_z = 0;
    double residual = 0; // largest relative eigen-residual of the modes
    int unknowns = 0;
};

Solved solve(fem::SloshProblem& p, double h, const fem::ProblemSettings& s,
             const TankCase& tank, const ShapeSet& shapes, LagrangianMethod* report) {
    p.solve();
    Solved out;
    out.surface_radius = p.region().surface_radius();
    out.centroid_z = p.region().centroid_z();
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
    const fem::PropellantInput in{tank.density,        tank.axial_acceleration, h,
                                  p.region().volume(), out.centroid_z,          z0};
    try {
        out.P =
            fem::propellant_matrices(p.space(), p.stiffness_of(1), kappa, psi, shapes.shapes, in);
        out.analog = p.analog(tank.density, tank.axial_acceleration);
        if (report)
            *report = lagrangian_method(p.space(), h, out.surface_radius, tank.density,
                                        tank.axial_acceleration, shapes.shapes, s.modes);
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(std::string(e.what()) + " (fill " + std::to_string(h) + " m)");
    }
    return out;
}

// Unit of an entry of A (mass) or B (stiffness) between two coordinates (m or rad).
std::string entry_unit(bool stiffness, const std::string& a, const std::string& b) {
    const int angles = (a == "rad") + (b == "rad");
    static const char* mass[] = {"kg", "kg m", "kg m^2"};
    static const char* spring[] = {"N/m", "N", "N m"};
    return stiffness ? spring[angles] : mass[angles];
}

} // namespace

int run_lagrange(const LagrangeOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty() || o.shapes_path.empty())
        throw InputError(
            "lagrange: --case FILE, --fill \"<value> <unit>\" and --shapes FILE are required");
    if (o.modes < 1 || o.modes > max_ritz_modes)
        throw InputError("--modes must be 1..10 (the Ritz basis has 10 functions)");
    if (o.format != "table" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be table, csv or json");
    const TankCase tank = load_case(o.case_path);
    auto inputs = case_inputs(tank);
    inputs.push_back({"--shapes", o.shapes_path});
    check_outputs(
        {{"-o", o.output}, {"--nastran", o.nastran}, {"--nastran-analog", o.nastran_analog}},
        inputs);
    const ShapeSet shapes = load_shapes(o.shapes_path);
    const double h = parse_length(o.fill, "--fill");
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
    // error(value, higher order, lower order)
    auto error = [&](double fv, double mv, double cv) {
        return hierarchical_error(has_lower ? cv : NAN, fv, mv, round_off_floor(fv, residual));
    };
    const auto labels = P.labels(), units = P.units();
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
    };
    std::vector<Entry> entries;
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
            entries.push_back({"A", i, j, entry_unit(false, units[i], units[j]), A(i, j),
                               error(A(i, j), Am(i, j), Ac(i, j)), RA(i, j)});
            if (i >= nq && j >= nq)
                entries.push_back({"B", i, j, entry_unit(true, units[i], units[j]), B(i, j),
                                   error(B(i, j), Bm(i, j), Bc(i, j)), RB(i, j)});
        }
    for (int i = 0; i < nq; ++i)
        for (int j = i; j < nq; ++j)
            entries.push_back({"B_g", i, j, entry_unit(true, units[i], units[j]), P.B_g(i, j),
                               error(P.B_g(i, j), m.P.B_g(i, j), c.P.B_g(i, j)), NAN});

    std::ostringstream t;
    char b[512];
    const std::string conventions = "coordinates: the shapes' q_a (unit m or rad), then xi_n = "
                                    "free-surface elevation (m) at the outer contact "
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
        std::snprintf(b, sizeof b,
                      "liquid mass %.9g kg, surface radius %.9g m, centre of mass z %.9g m, weight "
                      "reference z %.9g "
                      "m, a_x %.9g m/s^2, %d unknowns (order %d)\n",
                      P.liquid_mass, f.surface_radius, f.centroid_z, z0, tank.axial_acceleration,
                      f.unknowns, fine.element_order);
        t << b << conventions
          << "\nFEM error: three-mesh estimate (meshes 1.5 and 2.25 times coarser; docs/theory.md, "
             "\"Error estimates\")."
          << "\n\nslosh modes (Ritz basis error = report's method against the FEM):\n";
        for (int k = 0; k < P.x_count(); ++k) {
            std::snprintf(
                b, sizeof b,
                "  xi_%d: kappa FEM %.10g 1/m, Ritz %.10g 1/m (relative difference %+.2e)\n", k + 1,
                P.kappa[k], R.kappa[k], (R.kappa[k] - P.kappa[k]) / P.kappa[k]);
            t << b;
        }
        std::snprintf(b, sizeof b, "\n%-4s %-16s %-16s %-7s %17s %11s %17s %17s %10s\n", "", "row",
                      "column", "unit", "FEM", "FEM error", "report's method", "difference",
                      "relative");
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
            const double d = e.report - e.fem;
            std::snprintf(b, sizeof b, "%-4s %-16s %-16s %-7s %17s %11s %17s %17s %10s\n",
                          e.matrix.c_str(), labels[e.i].c_str(), labels[e.j].c_str(),
                          e.unit.c_str(), number(e.fem, "%.10g").c_str(),
                          number(e.error.error, "%.2e").c_str(), number(e.report, "%.10g").c_str(),
                          number(d, "%.10g").c_str(),
                          number(e.fem != 0 ? d / std::abs(e.fem) : NAN, "%.2e").c_str());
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
        t << "matrix,row,column,unit,fem,fem_error,report_method,difference\n";
        // Entries the report's method does not have are empty fields.
        for (const auto& e : entries) {
            std::snprintf(b, sizeof b, "%s,%s,%s,%s,%.12g,%.3g,", e.matrix.c_str(),
                          labels[e.i].c_str(), labels[e.j].c_str(), e.unit.c_str(), e.fem + 0.0,
                          e.error.error);
            t << b;
            if (!std::isnan(e.report)) {
                std::snprintf(b, sizeof b, "%.12g,%.12g", e.report + 0.0, e.report - e.fem + 0.0);
                t << b;
            } else {
                t << ",";
            }
            t << "\n";
        }
    } else {
        nlohmann::ordered_json j;
        j["case"] = tank.name;
        j["fill_m"] = h;
        j["shapes"] = o.shapes_path;
        j["conventions"] = conventions;
        j["liquid_mass_kg"] = P.liquid_mass;
        j["surface_radius_m"] = f.surface_radius;
        j["weight_reference_z_m"] = z0;
        j["axial_acceleration_m_per_s2"] = tank.axial_acceleration;
        for (int i = 0; i < n; ++i)
            j["coordinates"].push_back({{"name", labels[i]}, {"unit", units[i]}});
        for (int k = 0; k < P.x_count(); ++k)
            j["kappa_per_m"].push_back({{"fem", P.kappa[k]}, {"report_method", R.kappa[k]}});
        for (const auto& e : entries) {
            nlohmann::ordered_json je{{"matrix", e.matrix},    {"row", labels[e.i]},
                                      {"column", labels[e.j]}, {"unit", e.unit},
                                      {"fem", e.fem},          {"fem_error", e.error.error},
                                      {"fem_error_rule", to_string(e.error.rule)}};
            if (!std::isnan(e.report))
                je["report_method"] = e.report;
            j["entries"].push_back(je);
        }
        for (const auto& nt : R.named)
            j["named_terms"].push_back(
                {{"name", nt.name}, {"equation", nt.where}, {"value", nt.value}});
        const fem::MechanicalAnalog& an = f.analog;
        j["analog"] = {{"fixed_mass_kg", an.fixed_mass},
                       {"fixed_height_m", an.fixed_height},
                       {"fixed_inertia_kg_m2", an.fixed_inertia}};
        for (const auto& s : an.modes)
            j["analog"]["modes"].push_back(
                {{"n", s.n},
                 {"mass_kg", s.mass},
                 {"spring_N_per_m", s.spring},
                 {"height_m", s.height}});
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
                files.add(o.nastran_analog,
                          nastran_analog(f.analog, tank_grid_height(shapes.shapes, z0), header,
                                         ids));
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
