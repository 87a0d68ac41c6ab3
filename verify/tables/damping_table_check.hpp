#pragma once
// Validation of an NSTS 08209 damping table (section 3.3.1.3: damping ratio in percent against
// surface height, interpolated linearly in height): garbled and non-monotone rows, the rises
// that mark the surface passing a ring baffle (their heights), and the decay constant fitted
// between rises against Miles's exp(-4.6 d/R) with R the tank radius at the baffle.
#include <string>
#include <vector>

#include "verify/tables/table_check.hpp"

namespace slosh::verify {

struct InferredBaffle {
    double below_in = 0, above_in = 0; // the rows between which the damping rises (in)
    double height_in = 0;              // inferred baffle height: the midpoint (in)
    double radius_in = 0;              // tank radius there, from the slosh table (in)
    bool radius_gap = false;           // that radius interpolates across unreadable rows
    int row = 0, line = 0;             // the first row above the rise
};

struct DecayFit {
    int baffle = 0; // index into baffles
    int rows = 0;   // rows in the fit
    double from_in = 0, to_in = 0;
    double decay_per_in = 0; // c of damping ~ exp(-c h), least squares on ln(damping)
    double miles_per_in = 0; // 4.6 / R at the baffle
};

struct DampingTableCheck {
    std::string table, title, radius_table;
    int rows = 0, kept = 0;
    std::vector<double> height_in, damping_percent; // the kept rows
    std::vector<InferredBaffle> baffles;
    std::vector<DecayFit> fits;
    double floor_percent = 0; // smallest damping of the kept rows
    std::vector<Finding> findings;
    /// Damping ratio (dimensionless) at a height, linear between the kept rows, constant beyond.
    double damping_ratio_at(double height_in) const;
};

/// Checks a damping table (its .meta.toml has kind = "damping"); `radius_table` is the slosh
/// parameter table whose surface_radius_in gives R (empty: the table of the same tank beside
/// it: lwt-lo2-slosh.csv for the LO2 tables, lwt-lh2 / slwt-lh2-slosh.csv for the LH2 ones).
DampingTableCheck check_damping_table(const std::string& csv_path,
                                      const std::string& radius_table = "");

/// Whether the table is a damping table (it has a damping_percent column).
bool is_damping_table(const std::string& csv_path);

} // namespace slosh::verify
