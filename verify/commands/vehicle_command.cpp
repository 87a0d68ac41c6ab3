// slosh vehicle: coupled modes of a free-free vehicle (beams, joints, lumped masses) with its
// tanks' liquid in one of four representations (exact potential flow, the report's Lagrangian
// method, spring-mass analog, frozen), or all side by side with their differences, with the axial
// acceleration along the vehicle or fixed in space.
#include <iostream>
#include <optional>
#include <ostream>

#include "verify/commands/commands.hpp"
#include "verify/commands/vehicle_setup.hpp"
#include "verify/export/nastran_vehicle.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/report/vehicle_report.hpp"
#include "verify/vehicle/vehicle_tables.hpp"

namespace slosh::verify {

int run_vehicle(const VehicleOptions& o, std::ostream& out) {
    if (o.model.empty())
        throw InputError("vehicle: --model FILE is required");
    if (o.pdf && o.report.empty())
        throw InputError("vehicle: --pdf needs --report DIR (it prints the report's vehicle.html)");
    if (!o.profile.empty())
        return run_vehicle_flight(o, out); // verify/commands/vehicle_flight_command.cpp
    if (!o.chart.empty())
        throw InputError("vehicle: --chart needs --profile (the chart is of a flight)");
    const VehicleSetup setup = vehicle_setup(o);
    const std::vector<LiquidKind>& kinds = setup.kinds;
    const fem::ProblemSettings& settings = setup.settings;
    const VehicleModel& v = setup.model;
    const UnitSystem& system = setup.system;
    const AccelerationFrame frame = setup.frame;
    std::cerr << flat_surface_warnings(v, v.axial_acceleration);
    std::optional<NastranChoice> nastran;
    if (!o.nastran.empty()) {
        const NastranOptions& no = o.nastran_options;
        if (kinds.size() != 1)
            throw InputError("--nastran: the deck holds one representation of the liquid: give "
                             "--liquid fem, lagrangian, analog or frozen");
        if (!no.frame.empty() && no.frame != frame_name(frame))
            throw InputError("--nastran-frame " + no.frame +
                             ": the deck is the model solved, in "
                             "--frame " +
                             frame_name(frame) + " (give --frame " + no.frame + ")");
        nastran = nastran_choice(no.frame, frame, no.position, no.axis, no.grid, no.id_base,
                                 no.prefix, no.motion, no.units, no.dialect);
        if (nastran->dialect == NastranDialect::cosmic)
            throw InputError(cosmic_vehicle_refusal);
        if (nastran->three_d)
            throw InputError("--nastran-motion 3d: the vehicle deck is slosh vehicle's model, "
                             "lateral motion in one plane (give --nastran-motion planar)");
        if (nastran->placement.attach_grid != 0)
            throw InputError("--nastran-grid: the vehicle deck defines all its grids (give the "
                             "vehicle's place with --nastran-position and --nastran-axis)");
    }
    const std::string conv = vehicle_state_conventions(system, frame, setup.left_out);
    // The report's folder is decided before the solve (a refused folder costs nothing) and
    // staged aside: a failing solve leaves no folder.
    std::optional<VehicleReport> report;
    if (!o.report.empty())
        report.emplace(o.report, o.pdf);
    VehicleState state =
        solve_vehicle_state(v, settings, kinds, frame, static_cast<std::size_t>(o.modes));
    const std::string text = vehicle_state_output(v, state, system, conv, o.format);
    OutputFiles files;
    if (!o.shapes.empty())
        files.add(o.shapes, vehicle_shapes_csv(state, system, o.modes));
    // The report first (its drawing is what fails most), then the files together: a failure
    // leaves none of them.
    if (report)
        report->write({v, state.solved.structure, state.solved.tanks, state.solved.runs, system,
                       state.listed, state.solved.structure_mass, o.preset, state.errors});
    if (nastran) {
        try {
            files.add(o.nastran, nastran_vehicle_deck(v, state.solved.structure, state.solved.tanks,
                                                      kinds.front(), *nastran, o.modes,
                                                      {"slosh vehicle: " + v.name + " (" + v.path +
                                                       "), preset " + o.preset + ", liquid " +
                                                       liquid_name(kinds.front()) + "."}));
        } catch (const InputError&) {
            throw;
        } catch (const std::runtime_error& e) {
            throw fem::NumericalError(e.what());
        }
    }
    if (!o.output.empty())
        files.add(o.output, text);
    files.commit();
    if (o.output.empty())
        out << text;
    return 0;
}

} // namespace slosh::verify
