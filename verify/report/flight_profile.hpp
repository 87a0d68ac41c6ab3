#pragma once
// A flight profile of one tank: per time, the axial acceleration and the propellant load, and
// per time the fill height, the first m = 1 slosh frequencies and the mechanical analog with
// their error estimates (as the Lockheed report's Saturn V study, Figs. 8-11, follows each tank's
// slosh frequencies through the flight).
#include <string>
#include <vector>

#include "verify/cases/tank_case.hpp"
#include "verify/report/sweep.hpp"

namespace slosh::verify {

struct ProfilePoint {
    int line = 0;                  // in the profile file
    double time = 0;               // s
    double axial_acceleration = 0; // m/s^2
    FillLevel load;                // propellant mass, volume, height or percent of capacity
};

/// Reads a profile CSV: a column time_s, a column axial_acceleration_<u> (u: g0, m_per_s2,
/// ft_per_s2) and one propellant column propellant_mass_<u> (kg, lb, lbm, slug),
/// propellant_volume_<u> (m3, ft3, in3, l), fill_height_<u> (m, cm, mm, in, ft) or
/// fill_percent. Times must not decrease. Throws InputError "path:line: problem".
std::vector<ProfilePoint> read_profile(const std::string& path);

struct ProfileResult {
    ProfilePoint point;
    FillResult fill; // at the point's fill and acceleration
};

struct ProfileRun {
    std::vector<ProfileResult> solved;
    /// Points with no free surface (tank empty or full), with the reason.
    std::vector<std::pair<ProfilePoint, std::string>> skipped;
};

/// Solves every point whose load leaves a free surface; the others are listed as skipped.
ProfileRun run_profile(const TankCase& tank, const std::vector<ProfilePoint>& points,
                       const SweepSettings& s);

} // namespace slosh::verify
