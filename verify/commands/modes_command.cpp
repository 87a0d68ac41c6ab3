#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <thread>

#include "fem/slosh_problem.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/mesher.hpp"
#include "mesh/text_stream.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/analysis/fill_modes.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/mode_damping.hpp"
#include "verify/analysis/mode_fields.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/bond_number_json.hpp"
#include "verify/output/json_append.hpp"
#include "verify/output/meniscus_csv.hpp"
#include "verify/output/output_paths.hpp"

namespace slosh::verify {

namespace {

std::string format_row(const char* fmt, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

// The capillary-gravity modes of one fill: a table after the flat-surface one and the JSON
// object "capillary" (docs/user-guide.md, "Low gravity").
void print_capillary(const CapillaryAnalysis& c, const UnitSystem& system, double ax,
                     std::ostream& table, nlohmann::ordered_json& jf) {
    const DisplayUnit &L = system.length, &Mu = system.mass, &F = system.force;
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Ms = us ? "_slug" : "_kg",
                      Ks = us ? "_lbf_per_in" : "_n_per_m";
    const bool curved = c.meniscus == "curved";
    const mesh::Meniscus& sh = c.shape;
    // An annular surface names each of its lines (the outermost first).
    std::string walls = format_row("wall curvature %.6g 1/%s at the line", c.wall_curvature * L.si,
                                   L.symbol.c_str());
    if (c.contacts.size() > 1) {
        walls = "annular surface, wall curvature";
        for (std::size_t k = 0; k < c.contacts.size(); ++k)
            walls += format_row("%s %.6g 1/%s at r = %.6g %s", k ? "," : "",
                                c.contacts[k].wall_curvature * L.si, L.symbol.c_str(),
                                L.from_si(c.contacts[k].r), L.symbol.c_str());
    }
    table << format_row("capillary-gravity modes: %s meniscus, contact angle %.6g deg, %s "
                        "contact %s, %s\n",
                        c.meniscus.c_str(), c.contact_angle * 180.0 / M_PI, c.contact_line.c_str(),
                        c.contacts.size() > 1 ? "lines" : "line", walls.c_str());
    if (curved)
        table << format_row("static meniscus (Young-Laplace at the fill's volume, Bond number Bo "
                            "= %.6g [-] on the flat surface's radius): apex height %.6g %s, "
                            "contact point r = %.6g %s, z = %.6g %s (%.6g %s along the "
                            "meniscus); the flat surface of the same volume at %.6g %s\n",
                            c.bond_number, L.from_si(sh.apex_height), L.symbol.c_str(),
                            L.from_si(sh.contact.p.r), L.symbol.c_str(), L.from_si(sh.contact.p.z),
                            L.symbol.c_str(), L.from_si(sh.contact.s), L.symbol.c_str(),
                            L.from_si(sh.flat_height), L.symbol.c_str())
              << format_row("mesh under the meniscus: %zu triangles, %d unknowns\n", c.triangles,
                            c.unknowns)
              << (c.held_at_corner
                      ? format_row("the meniscus meets the wall at a corner: %.6g deg to the wall "
                                   "below it, %.6g deg to the wall above; the case's angle "
                                   "lies between, so the edge holds the line (Gibbs's condition) "
                                   "and the modes take it pinned\n",
                                   sh.contact.contact_angle * 180.0 / M_PI,
                                   sh.corner_angle_beyond * 180.0 / M_PI)
                      : std::string());
    for (const auto& z : c.neutral)
        table << format_row("m = %d: a zero-frequency mode, %s (exact at zero gravity; its "
                            "omega^2 on this mesh %.3g rad^2/s^2); the modes below are the "
                            "others\n",
                            z.m, z.what.c_str(), z.omega2_on_mesh);
    table << "   m   n  omega [rad/s]         f [Hz]  flat omega [rad/s]  residual [-]\n";
    nlohmann::ordered_json jc = nlohmann::ordered_json::object();
    jc["meniscus"] = c.meniscus;
    jc["contact_angle_deg"] = c.contact_angle * 180.0 / M_PI;
    jc["contact_line"] = c.contact_line;
    jc["held_at_corner"] = c.held_at_corner;
    if (c.held_at_corner)
        jc["corner_angle_beyond_deg"] = sh.corner_angle_beyond * 180.0 / M_PI;
    jc["bond_number"] = c.bond_number;
    jc["apex_height" + Ls] = L.from_si(sh.apex_height);
    jc["contact_radius" + Ls] = L.from_si(sh.contact.p.r);
    jc["contact_height" + Ls] = L.from_si(sh.contact.p.z);
    jc["contact_arc_length" + Ls] = L.from_si(sh.contact.s);
    jc["flat_surface_height" + Ls] = L.from_si(sh.flat_height);
    jc["wall_curvature" + (us ? std::string("_per_in") : std::string("_per_m"))] =
        c.wall_curvature * L.si;
    if (c.contacts.size() > 1)
        for (const auto& p : c.contacts)
            json_append(jc, "contact_lines",
                        {{"radius" + Ls, L.from_si(p.r)},
                         {"height" + Ls, L.from_si(p.z)},
                         {"wall_curvature" + (us ? std::string("_per_in") : std::string("_per_m")),
                          p.wall_curvature * L.si}});
    jc["triangles"] = c.triangles;
    jc["unknowns"] = c.unknowns;
    for (const auto& z : c.neutral)
        json_append(
            jc, "zero_frequency_modes",
            {{"m", z.m}, {"what", z.what}, {"omega2_on_mesh_rad2_per_s2", z.omega2_on_mesh}});
    for (const auto& r : c.modes) {
        table << format_row("%4d %3d %14.8g %14.8g %19.8g %13.2e\n", r.m, r.n, r.omega,
                            r.omega / (2 * M_PI), r.omega_flat, r.residual);
        nlohmann::ordered_json jm = {{"m", r.m},
                                     {"n", r.n},
                                     {"omega_rad_per_s", r.omega},
                                     {"frequency_hz", r.omega / (2 * M_PI)},
                                     {"flat_surface_omega_rad_per_s", r.omega_flat},
                                     {"residual", r.residual}};
        if (r.m == 1) {
            jm["slosh_mass" + Ms] = Mu.from_si(r.slosh_mass);
            // A spring in force per length: the unit system's force over its length.
            jm["spring" + Ks] = r.spring * L.si / F.si;
            jm["slosh_depth" + Ls] = L.from_si(r.slosh_depth);
            jm["slosh_height" + Ls] = L.from_si(r.slosh_height);
            if (r.has_pendulum) {
                jm["pendulum_length" + Ls] = L.from_si(r.pendulum_length);
                jm["hinge_below_surface" + Ls] = L.from_si(r.hinge_depth);
            } else {
                jm["pendulum_length" + Ls] = nullptr;
                jm["hinge_below_surface" + Ls] = nullptr;
            }
        }
        json_append(jc, "modes", jm);
    }
    bool lateral = false;
    for (const auto& r : c.modes)
        lateral = lateral || r.m == 1;
    if (lateral) {
        table << format_row("lateral analog (m = 1): slosh masses from the modal force, springs "
                            "k = m omega^2, depths below the flat surface of the same volume from "
                            "the modal moment%s\n",
                            ax > 0 ? ", pendulum length a_x / omega^2 and its hinge's depth"
                                   : "; no pendulum at zero gravity (a pendulum's only restoring "
                                     "force is its weight)");
        const std::string Lb = "[" + L.symbol + "]";
        table << format_row("   n %18s %22s %18s%s\n", ("slosh mass [" + Mu.symbol + "]").c_str(),
                            ("spring [" + F.symbol + "/" + L.symbol + "]").c_str(),
                            ("depth " + Lb).c_str(),
                            ax > 0 ? format_row(" %22s %18s", ("pendulum length " + Lb).c_str(),
                                                ("hinge depth " + Lb).c_str())
                                         .c_str()
                                   : "");
        for (const auto& r : c.modes)
            if (r.m == 1)
                table << format_row("%4d %18.8g %22.8g %18.8g", r.n, Mu.from_si(r.slosh_mass),
                                    r.spring * L.si / F.si, L.from_si(r.slosh_depth))
                      << (r.has_pendulum
                              ? format_row(" %22.8g %18.8g", L.from_si(r.pendulum_length),
                                           L.from_si(r.hinge_depth))
                              : std::string())
                      << "\n";
        if (c.has_fixed_mass) {
            table << format_row("fixed mass %.8g %s at z = %.8g %s (the liquid's mass less the "
                                "slosh masses above, at the height that keeps its centre of "
                                "mass)\n",
                                Mu.from_si(c.fixed_mass), Mu.symbol.c_str(),
                                L.from_si(c.fixed_height), L.symbol.c_str());
            jc["fixed_mass" + Ms] = Mu.from_si(c.fixed_mass);
            jc["fixed_mass_height" + Ls] = L.from_si(c.fixed_height);
        }
    }
    jf["capillary"] = jc;
}

} // namespace

int run_modes(const ModesOptions& o, std::ostream& out) {
    if (o.case_path.empty() == o.contour_path.empty())
        throw InputError("give exactly one of --case FILE or --contour FILE");
    if (o.modes < 1)
        throw InputError("--modes must be at least 1");
    if (o.orders.empty())
        throw InputError("--orders: give at least one azimuthal order");
    for (int m : o.orders)
        if (m < 0)
            throw InputError("--orders: azimuthal orders must be >= 0");
    if (o.format != "table" && o.format != "json")
        throw InputError("--format must be 'table' or 'json'");

    TankCase tank =
        o.case_path.empty() ? load_contour_file(o.contour_path) : load_case(o.case_path);
    const std::string source = o.case_path.empty() ? o.contour_path : o.case_path;
    std::vector<NamedPath> inputs{{"--case", o.case_path}, {"--contour", o.contour_path}};
    for (const auto& in : case_inputs(tank))
        inputs.push_back(in);
    check_outputs(
        {{"-o", o.output}, {"--vtu", o.vtu}, {"--msh", o.msh}, {"--meniscus-csv", o.meniscus_csv}},
        inputs);
    if (!o.acceleration.empty())
        tank.axial_acceleration =
            tank.surface_tension > 0
                ? parse_acceleration_or_zero(o.acceleration, "--accel") // capillarity restores
                : parse_acceleration(o.acceleration, "--accel");
    std::vector<double> fills;
    std::vector<std::string> given; // the fill as the user wrote it, when not a height
    for (const auto& f : o.fills) {
        fills.push_back(select_fill(tank, f, "--fill"));
        given.push_back(parse_fill(f, "--fill").quantity == FillQuantity::height ? "" : f);
    }
    if (fills.empty()) {
        fills = tank.fills;
        given = tank.fill_given;
    }
    given.resize(fills.size());
    if (fills.empty())
        throw InputError(source + ": no fill height: give --fill \"<value> <unit>\"");
    if ((!o.vtu.empty() || !o.msh.empty()) && fills.size() != 1)
        throw InputError("--vtu/--msh need exactly one fill height");
    if (!o.meniscus_csv.empty() && !(tank.surface_tension > 0))
        throw InputError("--meniscus-csv: " + source +
                         " has no liquid.surface_tension: the static meniscus needs one");
    if (!o.meniscus_csv.empty() && fills.size() != 1)
        throw InputError("--meniscus-csv needs exactly one fill height");

    const double amplitude =
        o.wave_amplitude.empty() ? 0.0 : parse_length(o.wave_amplitude, "--wave-amplitude");
    if (!o.wave_amplitude.empty() && !(amplitude > 0))
        throw InputError("--wave-amplitude must be positive");
    const std::string method = damping_method(tank);
    const bool damping = method != "none";
    if (damping && !(tank.axial_acceleration > 0))
        throw InputError("--accel: damping (a viscosity or baffles) at zero gravity is not "
                         "computed: give an acceleration above 0");

    fem::ProblemSettings settings;
    try {
        settings = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    if (o.element_order != 0) {
        if (o.element_order < 1 || o.element_order > fem::max_element_order)
            throw InputError("--element-order must be 1.." +
                             std::to_string(fem::max_element_order));
        settings.element_order = o.element_order;
    }
    if (o.mesh_size != 0) {
        if (!(o.mesh_size > 0.0) || !(o.mesh_size <= 1.0))
            throw InputError("--mesh-size must be in (0, 1] (relative to the free-surface radius)");
        settings.mesh.global_size *= o.mesh_size / settings.mesh.surface_size;
        settings.mesh.surface_size = o.mesh_size;
    }
    check_orders(o.orders, settings, "--orders");
    settings.orders = o.orders;
    settings.modes = o.modes;
    // One fill at a time, so both cores go inside the solve (results do not depend on it).
    settings.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // Modes only, no analog: the factor that also serves the impulsive problems does not pay.
    settings.surface_last_factors = false;

    const UnitSystem system = unit_system(o.units, tank, "--units");
    mesh::VtkEncoding encoding;
    try {
        encoding = mesh::vtk_encoding(o.vtk_format);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--vtk-format: ") + e.what());
    }

    const mesh::BoundaryLoop loop = tank.contour.close();
    const double ax = tank.axial_acceleration;
    std::cerr << low_gravity_warning(ax, tank.surface_tension, source);
    const double u = tank.length_unit;
    const std::string& un = tank.length_unit_name;

    // JSON keys end with the unit of the system asked for (user guide, "Column names").
    const bool us = system.name == "us";
    const std::string Ls = us ? "_in" : "_m", Vs = us ? "_ft3" : "_m3", Ms = us ? "_slug" : "_kg",
                      As = us ? "_ft_per_s2" : "_m_per_s2", perL = us ? "_per_in" : "_per_m";
    // Kinematic viscosity: length^2 per second, in m^2/s or ft^2/s (ft as NSTS 08209's ft^3).
    constexpr double foot = foot_m;
    const DisplayUnit nu_unit = us ? DisplayUnit{"ft^2/s", foot * foot} : DisplayUnit{"m^2/s", 1.0};
    const std::string nus = us ? "_ft2_per_s" : "_m2_per_s";
    const DisplayUnit& Lj = system.length;

    // Objects made whole before they are filled, arrays by json_append
    // (verify/output/json_append.hpp: a null value turned into a container crashes under an
    // allocation failure; tests/alloc).
    nlohmann::ordered_json json = nlohmann::ordered_json::object();
    json["case"] = tank.name;
    json["source"] = source;
    json["axial_acceleration" + As] = system.acceleration.from_si(ax);
    const DisplayUnit sigma_unit = us ? DisplayUnit{"lbf/in", lbf_per_in} : DisplayUnit{"N/m", 1.0};
    if (tank.surface_tension > 0) {
        json[us ? "surface_tension_lbf_per_in" : "surface_tension_n_per_m"] =
            sigma_unit.from_si(tank.surface_tension);
        json["contact_angle_deg"] = tank.contact_angle * 180.0 / M_PI;
        json["contact_line"] = tank.contact_line;
    }
    const int element_order = o.tolerance != 0 && o.element_order == 0
                                  ? verify::tolerance_element_order
                                  : settings.element_order;
    json["element_order"] = element_order;
    if (o.tolerance != 0) {
        // Only a tolerance run estimates errors (the sweep's estimator chooses the mesh).
        json["tolerance"] = o.tolerance;
        json["error_estimate"] = hierarchy_estimate_sentence();
    }
    json["damping_method"] = method;
    if (tank.kinematic_viscosity > 0)
        json["kinematic_viscosity" + nus] = nu_unit.from_si(tank.kinematic_viscosity);
    if (!tank.baffles.empty()) {
        // 0: the amplitude-free form of Miles's relation
        json["wave_amplitude" + Ls] = Lj.from_si(amplitude);
        for (const auto& b : tank.baffles)
            json_append(json, "baffles",
                        {{"height" + Ls, Lj.from_si(b.height)},
                         {"width" + Ls, Lj.from_si(b.width)},
                         {"inner_radius" + Ls, Lj.from_si(b.inner_radius)},
                         {"label", b.label}});
    }
    slosh::mesh::TextStream table;
    table << "slosh modes: " << tank.name
          << (tank.description.empty() ? "" : " - " + tank.description) << "\n";
    const DisplayUnit &L = system.length, &Vu = system.volume, &Mu = system.mass,
                      &Au = system.acceleration;
    table << format_row("axial acceleration %.6g %s, P%d elements\n", Au.from_si(ax),
                        Au.symbol.c_str(), element_order);
    if (o.tolerance != 0)
        table << hierarchy_estimate_sentence() << "\n";
    if (tank.surface_tension > 0)
        table << format_row("surface tension %.6g %s, contact angle %.6g deg, contact line %s\n",
                            sigma_unit.from_si(tank.surface_tension), sigma_unit.symbol.c_str(),
                            tank.contact_angle * 180.0 / M_PI, tank.contact_line.c_str());

    if (damping) {
        table << "damping: " << method;
        if (tank.kinematic_viscosity > 0)
            table << format_row(", kinematic viscosity %.6g %s",
                                nu_unit.from_si(tank.kinematic_viscosity), nu_unit.symbol.c_str());
        if (!tank.baffles.empty())
            table << format_row(", %zu ring baffle(s), ", tank.baffles.size())
                  << (amplitude > 0 ? format_row("wave amplitude %.6g %s at the wall",
                                                 Lj.from_si(amplitude), Lj.symbol.c_str())
                                    : std::string("amplitude-free Miles form"));
        table << "\n";
    }

    OutputFiles outputs; // written together, only after every fill succeeded
    for (std::size_t i = 0; i < fills.size(); ++i) {
        const double h = fills[i];
        // With a tolerance: the sweep's estimator finds the mesh and order that meet it (or
        // stops at its cost limit), and that discretisation is solved and printed.
        std::string accuracy;
        fem::ProblemSettings at = settings;
        if (o.tolerance != 0) {
            const auto d =
                discretisation_for_tolerance(tank, h, settings, o.tolerance, o.element_order);
            at = d.problem;
            accuracy = d.reached() ? format_row("tolerance %.3g relative: reached (largest "
                                                "lambda estimate %.2e relative)\n",
                                                o.tolerance, d.largest_lambda_estimate)
                                   : d.shortfall;
            if (!d.reached())
                std::cerr << d.shortfall;
        }
        fem::SloshProblem problem(loop, h, at);
        try {
            problem.setup();
            problem.solve();
        } catch (const mesh::MeshError& e) {
            throw mesh::MeshError("case " + tank.name + ", fill " + format_row("%.10g", h / u) +
                                  " " + un + ": " + e.what());
        } catch (const fem::NumericalError& e) {
            throw fem::NumericalError("case " + tank.name + ": " + e.what());
        }
        const double a = problem.region().surface_radius();
        const double V = problem.region_integrals().volume;
        const double bond = bond_number(tank.density, ax, a, tank.surface_tension);
        table << "\n"
              << (given[i].empty() ? "" : "fill " + given[i] + ": ")
              << format_row("fill h = %.6g %s, free-surface radius a = %.6g %s, liquid volume %.6g "
                            "%s, liquid "
                            "mass %.6g %s\n",
                            L.from_si(h), L.symbol.c_str(), L.from_si(a), L.symbol.c_str(),
                            Vu.from_si(V), Vu.symbol.c_str(), Mu.from_si(V * tank.density),
                            Mu.symbol.c_str())
              << (tank.has_station ? format_row("free surface at station %.6g %s\n",
                                                L.from_si(tank.station(h)), L.symbol.c_str())
                                   : std::string())
              << bond_number_text(bond) << "\n"
              << format_row("mesh: %zu triangles, %d unknowns\n",
                            problem.triangulation().triangles.size(), problem.space().size())
              << accuracy
              << format_row(
                     "   m   n %18s    lambda [-]  omega [rad/s]         f [Hz]  residual [-]",
                     ("kappa [1/" + L.symbol + "]").c_str())
              << (damping ? "  zeta_wall [-]  zeta_baffles [-]" : "") << "\n";
        const std::vector<ModeValues> values = fill_modes(tank, problem, h, ax, damping, amplitude);
        nlohmann::ordered_json jf = nlohmann::ordered_json::object();
        jf["fill_height" + Ls] = L.from_si(h);
        if (!given[i].empty())
            jf["fill_given"] = given[i];
        if (tank.has_station)
            jf["surface_station" + Ls] = L.from_si(tank.station(h));
        jf["surface_radius" + Ls] = L.from_si(a);
        jf[bond_number_key] = bond_number_json(bond);
        jf["liquid_volume" + Vs] = Vu.from_si(V);
        jf["liquid_mass" + Ms] = Mu.from_si(V * tank.density);
        jf["triangles"] = problem.triangulation().triangles.size();
        jf["unknowns"] = problem.space().size();
        jf["status"] = "converged";
        if (o.tolerance != 0)
            jf["tolerance_reached"] = accuracy.rfind("tolerance", 0) == 0;
        for (const ModeValues& v : values) {
            // kappa has the unit 1/length: per output unit it is kappa times the unit's length.
            table << format_row("%4d %3d %18.12g %13.10f %14.8g %14.8g %13.2e", v.m, v.n,
                                v.kappa * L.si, v.lambda, v.omega, v.frequency, v.residual)
                  << (damping ? format_row(" %14.6e %17.6e", v.damping.wall, v.damping.baffles)
                              : "")
                  << "\n";
            nlohmann::ordered_json jm = {{"m", v.m},
                                         {"n", v.n},
                                         {"kappa" + perL, v.kappa * L.si},
                                         {"lambda", v.lambda},
                                         {"omega_rad_per_s", v.omega},
                                         {"frequency_hz", v.frequency},
                                         {"residual", v.residual}};
            if (damping) {
                jm["damping_ratio_wall"] = v.damping.wall;
                jm["damping_ratio_baffles"] = v.damping.baffles;
                jm["damping_ratio"] = v.damping.total();
            }
            json_append(jf, "modes", jm);
        }
        if (tank.surface_tension > 0) {
            const CapillaryAnalysis c = capillary_analysis(tank, problem, ax);
            print_capillary(c, system, ax, table, jf);
            if (!o.meniscus_csv.empty())
                outputs.add(o.meniscus_csv, meniscus_csv(c.shape));
        }
        json_append(json, "fills", jf);
        // Mesh files carry every node of the element order solved, in the output length unit.
        const mesh::NodalMesh nodal = problem.space().nodal_mesh();
        if (!o.msh.empty())
            outputs.add(o.msh, mesh::gmsh_text(nodal, system.length.si));
        if (!o.vtu.empty()) {
            mesh::VtuGrid grid = mesh::meridian_grid(nodal, system.length.si);
            const ModeFields f = mode_fields(problem, ax, system.length, problem.space().size());
            for (const auto& pf : f.point)
                grid.point_data.emplace_back(pf.name, pf.values);
            grid.field_data = f.field;
            outputs.add(o.vtu, mesh::vtu_text(grid, encoding));
        }
    }
    const std::string text = o.format == "json" ? json.dump(2) + "\n" : table.str();
    if (!o.output.empty())
        outputs.add(o.output, text);
    outputs.commit();
    if (o.output.empty())
        out << text;
    return 0;
}

} // namespace slosh::verify
