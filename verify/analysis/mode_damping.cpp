#include "verify/analysis/mode_damping.hpp"
#include "mesh/text_stream.hpp"

#include <cmath>
#include <sstream>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {
std::string metres(double v) {
    slosh::mesh::TextStream os;
    os.precision(6);
    os << v << " m";
    return os.str();
}
} // namespace

std::vector<fem::RingBaffle> submerged_baffles(const TankCase& tank,
                                               const fem::SloshProblem& problem, double fill) {
    std::vector<fem::RingBaffle> out;
    for (const auto& b : tank.baffles) {
        if (b.height >= fill)
            continue;
        const double wall = fem::wall_radius_at(problem.space(), b.height);
        const double inner = b.width > 0 ? wall - b.width : b.inner_radius;
        const std::string name = tank.path + ":" + std::to_string(b.line) + ": baffle" +
                                 (b.label.empty() ? "" : " '" + b.label + "'");
        if (!(wall > 0))
            throw InputError(name + ": no wetted wall at its height " + metres(b.height));
        if (!(inner >= 0) || !(inner < wall))
            throw InputError(name + ": its inner radius " + metres(inner) +
                             " is not inside the wall (radius " + metres(wall) + " at its height)");
        out.push_back({b.height, inner, b.label});
    }
    return out;
}

std::vector<ModeDamping> mode_damping(const TankCase& tank, const fem::SloshProblem& problem,
                                      double fill, double wave_amplitude) {
    const auto baffles = submerged_baffles(tank, problem, fill);
    std::vector<ModeDamping> out;
    for (const auto& md : problem.modes()) {
        ModeDamping d;
        const double omega = std::sqrt(md.kappa * tank.axial_acceleration);
        if (tank.kinematic_viscosity > 0)
            d.wall = fem::boundary_layer_damping_ratio(
                fem::wall_dissipation_factor(problem.space(), md.m, md.kappa, md.psi),
                tank.kinematic_viscosity, omega);
        for (const auto& b : baffles)
            d.baffles += fem::baffle_damping_ratio(problem.space(), md.m, md.kappa, md.psi, b, fill,
                                                   wave_amplitude);
        if (!std::isfinite(d.total()))
            throw fem::NumericalError("damping of mode m=" + std::to_string(md.m) +
                                      " n=" + std::to_string(md.n) + " is not finite");
        out.push_back(d);
    }
    return out;
}

std::string damping_method(const TankCase& tank) {
    const bool wall = tank.kinematic_viscosity > 0, baffles = !tank.baffles.empty();
    if (wall && baffles)
        return "stokes-layer+baffles";
    if (wall)
        return "stokes-layer";
    if (baffles)
        return "baffles";
    return "none";
}

} // namespace slosh::verify
