#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "fem/slosh_problem.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/mesher.hpp"
#include "verify/report/atomic_file.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

namespace {

std::string format_row(const char* fmt, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

void check_finite(double v, const std::string& what) {
    if (!std::isfinite(v)) throw fem::NumericalError(what + " is not finite");
}

} // namespace

int run_modes(const ModesOptions& o, std::ostream& out) {
    if (o.case_path.empty() == o.contour_path.empty())
        throw InputError("give exactly one of --case FILE or --contour FILE");
    if (o.modes < 1) throw InputError("--modes must be at least 1");
    if (o.format != "table" && o.format != "json") throw InputError("--format must be 'table' or 'json'");

    TankCase tank = o.case_path.empty() ? load_contour_file(o.contour_path) : load_case(o.case_path);
    const std::string source = o.case_path.empty() ? o.contour_path : o.case_path;
    if (!o.acceleration.empty()) tank.axial_acceleration = parse_acceleration(o.acceleration, "--accel");
    std::vector<double> fills;
    for (const auto& f : o.fills) fills.push_back(parse_length(f, "--fill"));
    if (fills.empty()) fills = tank.fills;
    if (fills.empty()) throw InputError(source + ": no fill height: give --fill \"<value> <unit>\"");
    if ((!o.vtu.empty() || !o.msh.empty()) && fills.size() != 1)
        throw InputError("--vtu/--msh need exactly one fill height");

    fem::ProblemSettings settings;
    try {
        settings = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    if (o.element_order != 0) {
        if (o.element_order < 1 || o.element_order > fem::max_order)
            throw InputError("--element-order must be 1.." + std::to_string(fem::max_order));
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

    const mesh::BoundaryLoop loop = tank.contour.close();
    const double ax = tank.axial_acceleration;
    const double u = tank.length_unit;
    const std::string& un = tank.length_unit_name;

    nlohmann::ordered_json json;
    json["case"] = tank.name;
    json["source"] = source;
    json["axial_acceleration_m_per_s2"] = ax;
    json["element_order"] = settings.element_order;
    std::ostringstream table;
    table << "slosh modes: " << tank.name << (tank.description.empty() ? "" : " - " + tank.description) << "\n";
    table << format_row("axial acceleration %.6g m/s^2, P%d elements\n", ax, settings.element_order);

    std::vector<std::string> files; // (path, content) written only after every fill succeeded
    std::vector<std::pair<std::string, std::string>> pending;
    for (double h : fills) {
        fem::SloshProblem problem(loop, h, settings);
        try {
            problem.setup();
            problem.solve();
        } catch (const mesh::MeshError& e) {
            throw mesh::MeshError("case " + tank.name + ", fill " + format_row("%.10g", h / u) + " " + un + ": " + e.what());
        } catch (const fem::NumericalError& e) {
            throw fem::NumericalError("case " + tank.name + ": " + e.what());
        }
        const double a = problem.region().surface_radius();
        const double V = problem.region().volume();
        table << "\n"
              << format_row("fill h = %.6g %s (%.6g m), free-surface radius a = %.6g m, liquid volume %.6g m^3\n",
                            h / u, un.c_str(), h, a, V)
              << format_row("mesh: %zu triangles, %d unknowns\n", problem.triangulation().triangles.size(),
                            problem.space().size())
              << "   m   n        kappa [1/m]    lambda [-]  omega [rad/s]         f [Hz]  residual [-]\n";
        nlohmann::ordered_json jf;
        jf["fill_height_m"] = h;
        jf["fill_height"] = {{"value", h / u}, {"unit", un}};
        jf["surface_radius_m"] = a;
        jf["liquid_volume_m3"] = V;
        jf["triangles"] = problem.triangulation().triangles.size();
        jf["unknowns"] = problem.space().size();
        jf["status"] = "converged";
        for (const auto& md : problem.modes()) {
            const double lambda = std::sqrt(md.kappa * a), omega = std::sqrt(md.kappa * ax);
            const double f = omega / (2.0 * M_PI);
            for (double v : {md.kappa, lambda, omega, f, md.residual})
                check_finite(v, "mode m=" + std::to_string(md.m) + " n=" + std::to_string(md.n));
            table << format_row("%4d %3d %18.12g %13.10f %14.8g %14.8g %13.2e\n", md.m, md.n, md.kappa, lambda,
                                omega, f, md.residual);
            jf["modes"].push_back({{"m", md.m},
                                   {"n", md.n},
                                   {"kappa_per_m", md.kappa},
                                   {"lambda", lambda},
                                   {"omega_rad_per_s", omega},
                                   {"frequency_hz", f},
                                   {"residual", md.residual}});
        }
        json["fills"].push_back(jf);
        if (!o.msh.empty())
            pending.emplace_back(o.msh, mesh::gmsh_text(problem.triangulation(), settings.element_order == 1 ? 1 : 2));
        if (!o.vtu.empty()) {
            std::map<std::string, std::vector<double>> data;
            const int nv = problem.space().vertex_count();
            for (const auto& md : problem.modes())
                data["psi_m" + std::to_string(md.m) + "_n" + std::to_string(md.n)] =
                    std::vector<double>(md.psi.data(), md.psi.data() + nv);
            pending.emplace_back(o.vtu, mesh::vtu_text(problem.triangulation(), 1, data));
        }
    }
    const std::string text = o.format == "json" ? json.dump(2) + "\n" : table.str();
    for (const auto& [path, content] : pending) write_file_atomic(path, content);
    if (o.output.empty()) out << text;
    else write_file_atomic(o.output, text);
    return 0;
}

} // namespace slosh::verify
