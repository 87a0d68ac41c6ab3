#include "verify/analysis/flight_profile.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "mesh/liquid_region.hpp"
#include "verify/cases/fill_level.hpp"
#include "verify/output/progress_line.hpp"
#include "verify/tables/csv_table.hpp"

namespace slosh::verify {

namespace {

// Column-name unit suffixes (pandas-friendly names) as the unit parsers spell them.
const std::map<std::string, std::string>& suffix_units() {
    static const std::map<std::string, std::string> t = {{"g0", "g0"},
                                                         {"m_per_s2", "m/s^2"},
                                                         {"ft_per_s2", "ft/s^2"},
                                                         {"kg", "kg"},
                                                         {"lb", "lb"},
                                                         {"lbm", "lbm"},
                                                         {"slug", "slug"},
                                                         {"m3", "m^3"},
                                                         {"ft3", "ft^3"},
                                                         {"in3", "in^3"},
                                                         {"l", "l"},
                                                         {"m", "m"},
                                                         {"cm", "cm"},
                                                         {"mm", "mm"},
                                                         {"in", "in"},
                                                         {"ft", "ft"}};
    return t;
}

std::string unit_of(const std::string& column, const std::string& prefix,
                    const std::string& where) {
    const std::string suffix = column.substr(prefix.size());
    const auto it = suffix_units().find(suffix);
    if (it == suffix_units().end())
        throw InputError(where + ": column '" + column + "': unknown unit suffix '" + suffix + "'");
    return it->second;
}

bool starts(const std::string& s, const std::string& p) {
    return s.rfind(p, 0) == 0;
}

} // namespace

std::string acceleration_column_unit(const std::string& column, const std::string& where) {
    const std::string prefix = "axial_acceleration_";
    return starts(column, prefix) ? unit_of(column, prefix, where) : "";
}

std::string load_column_unit(const std::string& column, const std::string& where) {
    for (const char* p : {"propellant_mass_", "propellant_volume_", "fill_height_"})
        if (starts(column, p))
            return unit_of(column, p, where);
    return column == "fill_percent" ? "%" : "";
}

FillLevel parse_load(const std::string& column, const std::string& unit, const std::string& cell,
                     const std::string& where) {
    // An empty tank is a point of the profile (no slosh), not an error.
    if (!starts(column, "fill_height_") && parse_number(cell, where) == 0.0)
        return {FillQuantity::volume, 0.0, "0 " + unit};
    return parse_fill(cell + " " + unit, where);
}

std::optional<double> free_surface_height(const TankCase& tank, const mesh::BoundaryLoop& loop,
                                          const FillLevel& load, const std::string& where,
                                          std::string& why) {
    if (load.quantity != FillQuantity::height && load.value == 0.0) {
        why = "tank empty";
        return std::nullopt;
    }
    try {
        const double h = fill_height(tank, loop, load, where);
        mesh::clip(loop, h); // a height outside the tank has no free surface
        return h;
    } catch (const InputError& e) {
        why = std::string("no free surface: ") + e.what();
    } catch (const mesh::ContourError& e) {
        why = std::string("no free surface: ") + e.what();
    }
    return std::nullopt;
}

std::vector<ProfilePoint> read_profile(const std::string& path) {
    const CsvTable t = read_csv(path);
    const std::size_t time = t.column("time_s");
    std::size_t accel = t.header.size(), load = t.header.size();
    std::string accel_unit, load_unit;
    for (std::size_t c = 0; c < t.header.size(); ++c) {
        const std::string& h = t.header[c];
        if (const std::string u = acceleration_column_unit(h, path); !u.empty()) {
            accel = c;
            accel_unit = u;
        }
        if (const std::string u = load_column_unit(h, path); !u.empty()) {
            if (load != t.header.size())
                throw InputError(path + ": more than one propellant column");
            load = c;
            load_unit = u;
        }
    }
    if (accel == t.header.size())
        throw InputError(path + ": no column axial_acceleration_<unit> (g0, m_per_s2, ft_per_s2)");
    if (load == t.header.size())
        throw InputError(
            path + ": no propellant column (propellant_mass_<unit>, propellant_volume_<unit>, "
                   "fill_height_<unit> or fill_percent)");
    std::vector<ProfilePoint> points;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const std::string where = path + ":" + std::to_string(t.lines[i]);
        ProfilePoint p;
        p.line = t.lines[i];
        p.time = parse_number(t.rows[i][time], where + ": time_s");
        p.axial_acceleration =
            parse_acceleration(t.rows[i][accel] + " " + accel_unit, where + ": " + t.header[accel]);
        p.load =
            parse_load(t.header[load], load_unit, t.rows[i][load], where + ": " + t.header[load]);
        check_time_order(points.empty() ? nullptr : &points.back().time, p.time, t.rows[i][time],
                         where);
        points.push_back(p);
    }
    if (points.empty())
        throw InputError(path + ": no rows");
    return points;
}

void check_time_order(const double* previous, double time, const std::string& cell,
                      const std::string& where) {
    if (previous && time < *previous)
        throw InputError(where + ": time_s decreases (" + cell + " s after " +
                         std::to_string(*previous) + " s)");
}

ProfileRun run_profile(const TankCase& tank, const std::vector<ProfilePoint>& points,
                       const SweepSettings& s) {
    const auto loop = tank.contour.close();
    ProfileRun run;
    SweepSettings one = s;
    one.progress = false;
    auto solve = [&](const ProfilePoint& p) {
        const std::string where = "profile line " + std::to_string(p.line);
        std::string why;
        const auto h = free_surface_height(tank, loop, p.load, where, why);
        if (!h) {
            run.skipped.emplace_back(p, why);
            return;
        }
        TankCase at = tank;
        at.axial_acceleration = p.axial_acceleration;
        run.solved.push_back({p, run_sweep(at, {*h}, one).front()});
    };
    ProgressLine progress("profile", "times", points.size(), s.progress);
    for (const auto& p : points) {
        solve(p);
        progress.step();
    }
    return run;
}

// f = sqrt(kappa a_x) / 2 pi, so df = f dkappa / (2 kappa).
std::pair<double, double> slosh_frequency(const FillResult& r, int n) {
    for (std::size_t k = 0; k < r.modes.size(); ++k)
        if (r.modes[k].m == 1 && r.modes[k].n == n) {
            const double kappa = r.kappa[k].value;
            const double f = std::sqrt(kappa * r.axial_acceleration) / (2.0 * std::numbers::pi);
            return {f, 0.5 * f * r.kappa[k].error / kappa};
        }
    throw fem::NumericalError("profile: m = 1 mode " + std::to_string(n) + " was not solved");
}

} // namespace slosh::verify
