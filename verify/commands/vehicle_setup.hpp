#pragma once
// What every `slosh vehicle` run starts from: its options checked and the vehicle file read.
#include <string>
#include <vector>

#include "verify/cases/unit_system.hpp"
#include "verify/vehicle/vehicle_model.hpp"

namespace slosh::verify {

struct VehicleOptions; // verify/commands/commands.hpp

/// What every `slosh vehicle` run starts from: the options checked (--format, --modes, --liquid,
/// --preset, --units; InputError naming the option) and the vehicle file read.
struct VehicleSetup {
    std::vector<LiquidKind> kinds, left_out; // left out of --liquid all by the frame
    AccelerationFrame frame = AccelerationFrame::vehicle;
    fem::ProblemSettings settings;
    VehicleModel model;
    UnitSystem system; // --units, default the vehicle file's length unit's system
};
VehicleSetup vehicle_setup(const VehicleOptions& o);

/// flat_surface_warning for each tank of `v` at the lowest axial acceleration the run solves
/// (m/s^2): the coupled modes use every tank's flat-surface modes.
std::string flat_surface_warnings(const VehicleModel& v, double lowest_acceleration);

} // namespace slosh::verify
