#include "verify/commands/vehicle_setup.hpp"

#include <filesystem>
#include <stdexcept>

#include "verify/cases/surface_tension.hpp"
#include "verify/cases/units.hpp"
#include "verify/commands/commands.hpp"
#include "verify/output/output_paths.hpp"

namespace slosh::verify {

VehicleSetup vehicle_setup(const VehicleOptions& o) {
    if (o.format != "table" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be table, csv or json");
    if (o.modes < 1)
        throw InputError("--modes must be at least 1");
    VehicleSetup s;
    s.frame = acceleration_frame(o.frame);
    s.kinds = liquid_kinds(o.liquid, s.frame, &s.left_out);
    try {
        s.settings = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    s.model = load_vehicle(o.model);
    // Every output against every input (the model, its tanks' case files and tables, the
    // profile) and against each other, before any work.
    std::vector<NamedPath> inputs = {{"--model", o.model}, {"--profile", o.profile}};
    for (const auto& k : s.model.tanks)
        for (const auto& in : case_inputs(k.tank))
            inputs.push_back(in);
    const std::string svg =
        o.chart.empty() ? "" : std::filesystem::path(o.chart).replace_extension(".svg").string();
    check_outputs({{"-o", o.output},
                   {"--shapes", o.shapes},
                   {"--chart", o.chart},
                   {"--chart (its SVG)", svg},
                   {"--nastran", o.nastran}},
                  inputs);
    TankCase own; // the vehicle file's length unit picks the default system
    own.length_unit_name = s.model.length_unit_name;
    s.system = unit_system(o.units, own, "--units");
    return s;
}

std::string flat_surface_warnings(const VehicleModel& v, double lowest_acceleration) {
    std::string out;
    for (const auto& k : v.tanks)
        out += flat_surface_warning(lowest_acceleration, k.tank.surface_tension,
                                    k.case_path + " (tank " + k.name + ")", "slosh vehicle");
    return out;
}

} // namespace slosh::verify
