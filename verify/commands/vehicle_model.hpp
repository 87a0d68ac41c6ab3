#pragma once
// The vehicle file turned into the coupled system: beam nodes at the stations, their
// subdivisions and the lumped masses; rigid joints share a node, spring joints join two; each
// tank solved once (m = 1 slosh modes) and attached in the representation asked for.
#include <memory>
#include <string>
#include <vector>

#include "fem/coupled_vehicle.hpp"
#include "fem/slosh_problem.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/vehicle_file.hpp"

namespace slosh::verify {

enum class LiquidKind { fem, analog, frozen };
std::string liquid_name(LiquidKind k);
/// "fem", "analog", "frozen"; throws InputError naming --liquid.
LiquidKind liquid_kind(const std::string& name);
/// The representations `--liquid` asks for: one, or every one for "all" (in LiquidKind order).
std::vector<LiquidKind> liquid_kinds(const std::string& option);

struct TankSolution {
    std::string name;
    int beam = 0;
    double offset = 0, fill_height = 0; // m
    double z_bottom = 0;                // m, the liquid's lowest point (tank frame)
    double liquid_mass = 0;             // kg
    double centroid_z = 0;              // m (tank frame)
    std::vector<double> kappa;          // 1/m
    std::unique_ptr<fem::SloshProblem> problem;
    fem::MechanicalAnalog analog;
    /// Frozen liquid as layer points (vehicle heights): the mesh's quadrature points, scaled to
    /// the exact volume (the straight-sided triangles miss a sliver of a curved wall).
    std::vector<fem::CoupledVehicle::PointMass> layers;
};

struct VehicleOptions; // verify/commands/commands.hpp

/// What every `slosh vehicle` run starts from: the options checked (--format, --modes, --liquid,
/// --preset, --units; InputError naming the option) and the vehicle file read.
struct VehicleSetup {
    std::vector<LiquidKind> kinds;
    fem::ProblemSettings settings;
    VehicleModel model;
    UnitSystem system; // --units, default the vehicle file's length unit's system
};
VehicleSetup vehicle_setup(const VehicleOptions& o);

/// The structure of the vehicle file; throws InputError for an inconsistent model.
fem::BeamStructure build_structure(const VehicleModel& v);

/// Each tank's m = 1 problem at its fill (the model's axial acceleration); throws InputError
/// when the liquid does not lie on its beam, fem::NumericalError when a solve fails.
std::vector<TankSolution> solve_tanks(const VehicleModel& v, const fem::ProblemSettings& s);

/// The coupled system with every tank in one representation.
fem::CoupledVehicle couple(const VehicleModel& v, const fem::BeamStructure& structure,
                           std::vector<TankSolution>& tanks, LiquidKind kind);

/// The elastic modes of the vehicle with every tank in one representation, and what labels them.
struct VehicleRun {
    LiquidKind kind = LiquidKind::fem;
    std::vector<std::string> labels, units; // per coordinate (units: m or rad)
    std::vector<double> coordinate_z;       // m (beam coordinates), NaN for slosh coordinates
    std::vector<fem::CoupledMode> modes;
};

/// The `count` lowest elastic modes (all when 0); throws fem::NumericalError naming the file and
/// the representation when the eigen-solution fails.
VehicleRun solve_vehicle(const VehicleModel& v, const fem::BeamStructure& structure,
                         std::vector<TankSolution>& tanks, LiquidKind kind, int count);

/// The conventions of every vehicle output, in the output's length unit `L` and mass unit `M`.
std::string vehicle_conventions(const std::string& L, const std::string& M);

} // namespace slosh::verify
