// slosh export-vtk: mode shapes reconstructed in 3-D, phi = Psi(r, z) cos(m theta), with the
// free-surface elevation of each mode, eta = kappa phi on F (zero elsewhere), as a .vtu file.
#include <cstdio>
#include <iostream>
#include <ostream>

#include "fem/slosh_problem.hpp"
#include "mesh/revolve.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/mode_fields.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/commands/commands.hpp"
#include "verify/commands/order_check.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/output_paths.hpp"

namespace slosh::verify {

namespace {

// The largest .vtu written, in bytes: the grid's fields are held in memory twice (values, then
// their text) before the file is staged, so a few GiB of output would exhaust this kind of
// machine after minutes of solving.
constexpr double max_vtu_bytes = 2.0 * (1ull << 30);
constexpr double bytes_per_value = 8.0; // a double: the binary encoding's size, ASCII's at least

// Refused before the solve, from the mesh: points of the revolved grid times the fields per point
// (phi and eta of every mode of every order).
void check_output_size(int vertices, const ExportVtkOptions& o) {
    const double points = static_cast<double>(vertices) * o.segments;
    const double fields = 2.0 * static_cast<double>(o.orders.size()) * o.modes;
    const double bytes = points * fields * bytes_per_value;
    if (bytes <= max_vtu_bytes)
        return;
    char b[320];
    std::snprintf(b, sizeof b,
                  "export-vtk: the file would hold %.3g points x %.0f fields, at least %.3g GiB "
                  "(at most %.0f GiB): give fewer --segments, --modes or --orders, or a coarser "
                  "--preset",
                  points, fields, bytes / (1ull << 30), max_vtu_bytes / (1ull << 30));
    throw InputError(b);
}

} // namespace

int run_export_vtk(const ExportVtkOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty() || o.output.empty())
        throw InputError("export-vtk: --case FILE, --fill \"<value> <unit>\" and -o FILE.vtu are required");
    if (o.segments < 3 || o.segments > 720) throw InputError("--segments must be 3..720");
    mesh::VtkEncoding encoding;
    try {
        encoding = mesh::vtk_encoding(o.vtk_format);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--vtk-format: ") + e.what());
    }
    const TankCase tank = load_case(o.case_path);
    std::cerr << flat_surface_warning(tank.axial_acceleration, tank.surface_tension, o.case_path,
                                      "slosh export-vtk");
    check_outputs({{"-o", o.output}}, case_inputs(tank));
    const UnitSystem system = unit_system(o.units, tank, "--units");
    const double h = select_fill(tank, o.fill, "--fill");
    auto s = fem::preset(o.preset);
    check_orders(o.orders, s, "--orders");
    s.orders = o.orders;
    s.modes = o.modes;
    fem::SloshProblem p(tank.contour.close(), h, s);
    p.setup();
    check_output_size(p.space().vertex_count(), o);
    p.solve();
    // The wedges are linear: the fields at the mesh vertices.
    const ModeFields f =
        mode_fields(p, tank.axial_acceleration, system.length, p.space().vertex_count());
    std::vector<mesh::RevolvedField> fields;
    for (const auto& pf : f.point)
        fields.push_back({pf.name, pf.m, pf.values});
    mesh::VtuGrid grid =
        mesh::revolved_grid(p.triangulation(), o.segments, fields, system.length.si);
    grid.field_data = f.field;
    write_file_atomic(o.output, mesh::vtu_text(grid, encoding));
    const std::string& L = system.length.symbol;
    out << "slosh export-vtk: wrote " << o.output << " (" << p.modes().size() << " modes, "
        << o.segments << " segments around the axis, coordinates in " << L
        << "; fields phi_mM_nN_per_" << L << " [1/" << L
        << "] and free-surface elevation eta_mM_nN_per_" << L << "2 [1/" << L
        << "^2], for s(Psi, Psi) = 1; field data kappa [1/" << L
        << "], lambda [-], f [Hz] per mode)\n";
    return 0;
}

} // namespace slosh::verify
