// slosh lagrange: the propellant's mass and stiffness matrices in the vehicle's coordinates at
// one fill, for exact potential flow (FEM, with error estimates) and the Lockheed report's
// Lagrangian method (layers following the beam, Bessel-series slosh potentials), side by side
// with their entry-by-entry differences, and the report's named terms. The matrices come from
// verify/analysis/lagrange_analysis; this file parses the options and prints them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/lagrange_analysis.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/export/nastran_liquid.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/bond_number_json.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/number_text.hpp"
#include "verify/output/output_paths.hpp"
#include "verify/output/quoting.hpp"
#include "verify/vehicle/vehicle_model.hpp"

namespace slosh::verify {

namespace {

// What every format prints: the options, the fill, the element order and the analysis.
struct Run {
    const LagrangeOptions& o;
    const TankCase& tank;
    double h;
    int element_order;
    const UnitSystem& system;
    const LagrangeAnalysis& an;
    std::string conventions;
};

// The coordinates and matrices as printed, lengths in `length` (the system's unit symbol).
std::string conventions(const std::string& L_symbol) {
    return "coordinates: the shapes' q_a (unit " + L_symbol +
           " or rad), then xi_n = "
           "free-surface elevation (" +
           L_symbol +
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
}

std::string table_text(const Run& r) {
    const TankCase& tank = r.tank;
    const LagrangeOptions& o = r.o;
    const LagrangeAnalysis& an = r.an;
    const fem::PropellantMatrices& P = an.matrices;
    const LagrangianMethod& R = an.report;
    const auto& labels = an.labels;
    const DisplayUnit &L = r.system.length, &Mu = r.system.mass, &Au = r.system.acceleration;
    slosh::mesh::TextStream t;
    char b[512];
    t << "slosh lagrange: " << tank.name << ", fill " << o.fill << ", shapes " << o.shapes_path
      << "\n";
    const char* l = L.symbol.c_str();
    std::snprintf(b, sizeof b,
                  "liquid mass %.9g %s, surface radius %.9g %s, centre of mass z %.9g %s, "
                  "weight reference z %.9g %s, a_x %.9g %s, %d unknowns (order %d)\n",
                  Mu.from_si(P.liquid_mass), Mu.symbol.c_str(), L.from_si(an.surface_radius), l,
                  L.from_si(an.centroid_z), l, L.from_si(an.weight_reference_z), l,
                  Au.from_si(tank.axial_acceleration), Au.symbol.c_str(), an.unknowns,
                  r.element_order);
    t << b
      << bond_number_text(bond_number(tank.density, tank.axial_acceleration, an.surface_radius,
                                      tank.surface_tension))
      << "\n"
      << r.conventions << "\nFEM error: " << hierarchy_estimate_sentence()
      << "\n\nslosh modes (Ritz basis error = report's method against the FEM):\n";
    for (int k = 0; k < P.x_count(); ++k) {
        std::snprintf(
            b, sizeof b,
            "  xi_%d: kappa FEM %.10g 1/%s, Ritz %.10g 1/%s (relative difference %+.2e)\n", k + 1,
            P.kappa[k] * L.si, L.symbol.c_str(), R.kappa[k] * L.si, L.symbol.c_str(),
            (R.kappa[k] - P.kappa[k]) / P.kappa[k]);
        t << b;
    }
    t << "\nxi_rel,n = xi_n + c_n theta(h): the FEM in the report's tank-relative coordinates "
         "(c_n = X_n / N_n, theta(h) the coordinates' chord rotation at the surface); "
         "difference = report's method - FEM (xi_rel); no relative difference where the "
         "coordinates differ (*)\n";
    std::snprintf(b, sizeof b, "%-4s %-16s %-16s %-9s %17s %11s %18s %17s %17s %10s\n", "", "row",
                  "column", "unit", "FEM", "FEM error", "FEM (xi_rel)", "report's method",
                  "difference", "relative");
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
    // An entry far below the bound its matrix's diagonal sets on it is round-off: "0"
    // (matrix_entry_text).
    auto bound = [&an](const LagrangeEntry& e, double LagrangeEntry::*value) {
        double rr = NAN, cc = NAN;
        for (const auto& d : an.entries)
            if (d.matrix == e.matrix && d.i == d.j) {
                rr = d.i == e.i ? d.*value : rr;
                cc = d.i == e.j ? d.*value : cc;
            }
        const double b = std::sqrt(std::abs(rr * cc));
        return std::isfinite(b) ? b : 0.0;
    };
    auto entry = [](double v, double b) {
        return std::isnan(v) ? std::string("-") : matrix_entry_text(v, b);
    };
    for (const auto& e : an.entries) {
        const double d = e.report - e.fem_tank_relative;
        const double b_fem = bound(e, &LagrangeEntry::fem),
                     b_rel = bound(e, &LagrangeEntry::fem_tank_relative),
                     b_rep = bound(e, &LagrangeEntry::report);
        const bool same = std::abs(d) <= matrix_round_off * std::max(b_rel, b_rep);
        const std::string rel = e.coordinates_differ ? "*"
                                : same && e.fem != 0
                                    ? "0"
                                    : number(e.fem != 0 ? d / std::abs(e.fem) : NAN, "%.2e");
        std::snprintf(b, sizeof b, "%-4s %-16s %-16s %-9s %17s %11s %18s %17s %17s %10s\n",
                      e.matrix.c_str(), labels[e.i].c_str(), labels[e.j].c_str(), e.unit.c_str(),
                      entry(e.fem, b_fem).c_str(), number(e.error.error, "%.2e").c_str(),
                      entry(e.fem_tank_relative, b_rel).c_str(), entry(e.report, b_rep).c_str(),
                      (std::isnan(d) ? std::string("-")
                       : same        ? std::string("0")
                                     : number(d, "%.10g"))
                          .c_str(),
                      rel.c_str());
        t << b;
    }
    t << "\nreport's named terms (dimensionless; T = pi a^3 rho {...} eq. A.2, P = (pi/2) rho "
         "a_x a^2 sum p_nm xi_n "
         "xi_m eq. A.7, lambda_n = kappa_n a):\n";
    for (const auto& nt : R.named) {
        std::snprintf(b, sizeof b, "  %-8s (eq. %s) %17.10g\n", nt.name.c_str(), nt.where.c_str(),
                      nt.value);
        t << b;
    }
    return t.str();
}

std::string csv_text(const Run& r) {
    const auto& labels = r.an.labels;
    slosh::mesh::TextStream t;
    char b[512];
    t << "matrix,row_coordinate,column,unit,fem,fem_error,fem_tank_relative,report_method,"
         "difference\n";
    // Entries the report's method does not have are empty fields.
    for (const auto& e : r.an.entries) {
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
    return t.str();
}

std::string json_text(const Run& r) {
    const LagrangeAnalysis& an = r.an;
    const fem::PropellantMatrices& P = an.matrices;
    const LagrangianMethod& R = an.report;
    const auto& labels = an.labels;
    const DisplayUnit &L = r.system.length, &Mu = r.system.mass, &Au = r.system.acceleration;
    const UnitSystem& system = r.system;
    const double h = r.h;
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Ms = us ? "_slug" : "_kg";
    const int n = static_cast<int>(labels.size());
    slosh::mesh::TextStream t;
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    j["case"] = r.tank.name;
    j["fill" + Ls] = L.from_si(h);
    j["shapes"] = r.o.shapes_path;
    j["conventions"] = r.conventions;
    j["element_order"] = r.element_order;
    j["error_estimate"] = hierarchy_estimate_sentence();
    j["liquid_mass" + Ms] = Mu.from_si(P.liquid_mass);
    j["surface_radius" + Ls] = L.from_si(an.surface_radius);
    j["weight_reference_z" + Ls] = L.from_si(an.weight_reference_z);
    j["axial_acceleration" + std::string(us ? "_ft_per_s2" : "_m_per_s2")] =
        Au.from_si(r.tank.axial_acceleration);
    j[bond_number_key] = bond_number_json(bond_number(r.tank.density, r.tank.axial_acceleration,
                                                      an.surface_radius, r.tank.surface_tension));
    // The coordinates' units as printed: the system's length unit, or rad.
    for (int i = 0; i < n; ++i)
        json_append(j, "coordinates",
                    {{"name", labels[i]}, {"unit", an.units[i] == "rad" ? an.units[i] : L.symbol}});
    for (int k = 0; k < P.x_count(); ++k)
        json_append(j, "kappa_per" + Ls,
                    {{"fem", P.kappa[k] * L.si}, {"report_method", R.kappa[k] * L.si}});
    for (const auto& e : an.entries) {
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
    const fem::MechanicalAnalog& analog = an.analog;
    constexpr double foot = foot_m;
    j["analog"] = {{"fixed_mass" + Ms, Mu.from_si(analog.fixed_mass)},
                   {"fixed_height" + Ls, L.from_si(analog.fixed_height)},
                   {us ? "fixed_inertia_slug_ft2" : "fixed_inertia_kg_m2",
                    system.inertia.from_si(analog.fixed_inertia)}};
    const double spring_si = us ? system.force.si / foot : 1.0;
    for (const auto& s : analog.modes)
        json_append(j["analog"], "modes",
                    {{"n", s.n},
                     {"mass" + Ms, Mu.from_si(s.mass)},
                     {us ? "spring_lbf_per_ft" : "spring_n_per_m", s.spring / spring_si},
                     {"height" + Ls, L.from_si(s.height)}});
    t << j.dump(2) << "\n";
    return t.str();
}

// --nastran and --nastran-analog: the matrices as DMIG and the analog as CONM2/CELAS2 cards, in
// one acceleration frame on one tank grid (verify/export/nastran_liquid.hpp).
void add_nastran(OutputFiles& files, const Run& r, const ShapeSet& shapes,
                 const NastranChoice& choice) {
    const TankCase& tank = r.tank;
    const LagrangeOptions& o = r.o;
    const LagrangeAnalysis& an = r.an;
    const fem::PropellantMatrices& P = an.matrices;
    const double h = r.h;
    // The run in the file's units (the fill as a height: the header names no other unit).
    const NastranUnits& u = choice.units;
    char run[256];
    std::snprintf(run, sizeof run,
                  "fill height %.10g %s, %d unknowns (order %d); liquid mass %.10g %s, a_x %.10g "
                  "%s.",
                  u.length_of(h), u.length_symbol.c_str(), an.unknowns, r.element_order,
                  u.mass_of(P.liquid_mass), u.mass_symbol.c_str(),
                  u.acceleration_of(tank.axial_acceleration), u.acceleration_symbol().c_str());
    const std::vector<std::string> header = {"slosh lagrange: case " + tank.name + ", shapes " +
                                             o.shapes_path + ", preset " + o.preset + ", " + run};
    const double grid_z = tank_grid_height(shapes.shapes, an.weight_reference_z);
    try {
        if (!o.nastran.empty()) {
            NastranLiquid nm;
            nm.header = header;
            nm.labels = an.labels;
            nm.units = an.units;
            nm.shapes = shapes.shapes;
            nm.grids = shapes.grids;
            nm.grid_z = grid_z;
            nm.liquid_mass = P.liquid_mass;
            if (choice.frame == AccelerationFrame::vehicle) {
                const fem::PropellantMatrices V = fem::in_vehicle_frame(P, h);
                nm.A = V.A();
                nm.B = V.B(false);
            } else {
                nm.A = an.A;
                nm.B = an.B;
                nm.B_g = P.B_g;
            }
            files.add(o.nastran, nastran_liquid_matrices(nm, choice));
        }
        if (!o.nastran_analog.empty())
            files.add(o.nastran_analog,
                      nastran_liquid_analog(analog_in_frame(an.analog, choice.frame), grid_z,
                                            header, choice));
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(e.what());
    }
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
    if (!(tank.axial_acceleration > 0))
        throw InputError(o.case_path +
                         ": axial_acceleration is 0 (zero gravity): the propellant matrices are "
                         "the flat-surface model's, whose slosh stiffness is the liquid's weight, "
                         "none there (the capillary-gravity modes and their analog: slosh modes)");
    std::cerr << flat_surface_warning(tank.axial_acceleration, tank.surface_tension, o.case_path,
                                      "slosh lagrange");
    auto inputs = case_inputs(tank);
    inputs.push_back({"--shapes", o.shapes_path});
    check_outputs(
        {{"-o", o.output}, {"--nastran", o.nastran}, {"--nastran-analog", o.nastran_analog}},
        inputs);
    const NastranOptions& no = o.nastran_options;
    const NastranChoice choice =
        nastran_choice(no.frame, AccelerationFrame::vehicle, no.position, no.axis, no.grid,
                       no.id_base, no.prefix, no.motion, no.units, no.dialect);
    const ShapeSet shapes = load_shapes(o.shapes_path);
    const double h = select_fill(tank, o.fill, "--fill");
    const UnitSystem system = unit_system(o.units, tank, "--units");
    fem::ProblemSettings fine;
    try {
        fine = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    fine.orders = {1};
    fine.modes = o.modes;
    const LagrangeAnalysis an = lagrange_analysis(tank, h, shapes, fine, system);
    const Run r{o, tank, h, fine.element_order, system, an, conventions(system.length.symbol)};
    const std::string text = o.format == "table" ? table_text(r)
                             : o.format == "csv" ? csv_text(r)
                                                 : json_text(r);
    OutputFiles files; // written together, only when everything succeeded
    if (!o.nastran.empty() || !o.nastran_analog.empty())
        add_nastran(files, r, shapes, choice);
    if (o.output.empty())
        out << text;
    else
        files.add(o.output, text);
    files.commit();
    return 0;
}

} // namespace slosh::verify
