#pragma once
// What every `slosh vehicle` run starts from: its options checked and the vehicle file read.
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

} // namespace slosh::verify
