// slosh export-vtk: mode shapes reconstructed in 3-D, phi = Psi(r, z) cos(m theta), with the
// free-surface elevation of each mode, eta = kappa phi on F (zero elsewhere), as a .vtu file.
#include <cstdio>
#include <ostream>

#include "fem/slosh_problem.hpp"
#include "mesh/revolve.hpp"
#include "verify/report/atomic_file.hpp"
#include "verify/report/output_paths.hpp"
#include "verify/commands/commands.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/commands/order_check.hpp"

namespace slosh::verify {

int run_export_vtk(const ExportVtkOptions& o, std::ostream& out) {
    if (o.case_path.empty() || o.fill.empty() || o.output.empty())
        throw InputError("export-vtk: --case FILE, --fill \"<value> <unit>\" and -o FILE.vtu are required");
    if (o.segments < 3 || o.segments > 720) throw InputError("--segments must be 3..720");
    const TankCase tank = load_case(o.case_path);
    check_outputs({{"-o", o.output}}, case_inputs(tank));
    const double h = parse_length(o.fill, "--fill");
    auto s = fem::preset(o.preset);
    check_orders(o.orders, s, "--orders");
    s.orders = o.orders;
    s.modes = o.modes;
    fem::SloshProblem p(tank.contour.close(), h, s);
    p.setup();
    p.solve();
    const int nv = p.space().vertex_count();
    std::vector<bool> on_surface(static_cast<std::size_t>(nv), false);
    for (int i : p.space().surface_dofs())
        if (i < nv) on_surface[i] = true;
    std::vector<mesh::RevolvedField> fields;
    for (const auto& md : p.modes()) {
        char tag[64];
        std::snprintf(tag, sizeof tag, "m%d_n%d", md.m, md.n);
        mesh::RevolvedField phi{std::string("phi_").append(tag), md.m,
                                std::vector<double>(md.psi.data(), md.psi.data() + nv)};
        mesh::RevolvedField eta{std::string("eta_").append(tag), md.m, std::vector<double>(static_cast<std::size_t>(nv), 0.0)};
        for (int i = 0; i < nv; ++i)
            if (on_surface[i]) eta.values[i] = md.kappa * md.psi[i];
        fields.push_back(std::move(phi));
        fields.push_back(std::move(eta));
    }
    write_file_atomic(o.output, mesh::revolved_vtu(p.triangulation(), o.segments, fields));
    out << "slosh export-vtk: wrote " << o.output << " (" << p.modes().size() << " modes, " << o.segments
        << " segments around the axis; fields phi_mM_nN [1/m] and free-surface elevation eta_mM_nN [1/m^2], "
           "for s(Psi, Psi) = 1)\n";
    return 0;
}

} // namespace slosh::verify
