// slosh vehicle: coupled modes of a free-free vehicle (beams, joints, lumped masses) with its
// tanks' liquid in one of three representations (exact potential flow, spring-mass analog,
// frozen), or all three side by side with their differences.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <sstream>

#include "verify/commands/commands.hpp"
#include "verify/commands/vehicle_model.hpp"
#include "verify/report/atomic_file.hpp"

namespace slosh::verify {

namespace {

// Above this share of the mode's energy in the structure a mode is a bending mode (for matching
// the frozen liquid's modes, which have no slosh, with the others').
constexpr double bending_share = 0.5;

struct Run {
    LiquidKind kind;
    std::vector<std::string> labels, units;
    std::vector<double> coordinate_z; // m (beam coordinates), NaN for slosh coordinates
    std::vector<fem::CoupledMode> modes;
};

const std::string conventions =
    "free-free vehicle, lateral motion in one plane; the two rigid-body modes are projected out "
    "and never listed. No axial-acceleration (weight) terms on the structure. Mode shapes are "
    "scaled to a largest beam deflection of 1 m; the generalized mass is shape^T M shape (kg) in "
    "that scaling. Energy shares: the mode's potential energy stored in the structure (bending, "
    "joint springs) and in each tank's slosh stiffness, summing to 1. Liquid: fem = exact "
    "potential flow (xi_n the free-surface elevation at the wall, m); analog = slosh masses on "
    "springs at z_n and the fixed mass m_0 at z_0 with I_0 (x_n the mass's lateral displacement, "
    "m); frozen = the liquid as a solid moving with the beam (no slosh).";

Run run_one(const VehicleModel& v, const fem::BeamStructure& s, std::vector<TankSolution>& tanks,
            LiquidKind kind, int count) {
    const fem::CoupledVehicle c = couple(v, s, tanks, kind);
    Run r;
    r.kind = kind;
    r.labels = c.labels();
    r.units = c.units();
    for (int i = 0; i < c.size(); ++i)
        r.coordinate_z.push_back(i < s.dof_count() ? s.node_z(i / 2) : NAN);
    try {
        r.modes = c.modes(v.reference_z, count);
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(v.path + ": " + liquid_name(kind) + " liquid: " + e.what());
    }
    return r;
}

std::string fixed(double x, const char* format) {
    char b[64];
    std::snprintf(b, sizeof b, format, x + 0.0);
    return b;
}

} // namespace

int run_vehicle(const VehicleOptions& o, std::ostream& out) {
    if (o.model.empty())
        throw InputError("vehicle: --model FILE is required");
    if (o.format != "table" && o.format != "csv" && o.format != "json")
        throw InputError("--format must be table, csv or json");
    if (o.modes < 1)
        throw InputError("--modes must be at least 1");
    std::vector<LiquidKind> kinds;
    if (o.liquid == "all")
        kinds = {LiquidKind::fem, LiquidKind::analog, LiquidKind::frozen};
    else
        kinds = {liquid_kind(o.liquid)};
    fem::ProblemSettings settings;
    try {
        settings = fem::preset(o.preset);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--preset: ") + e.what());
    }
    const VehicleModel v = load_vehicle(o.model);
    const fem::BeamStructure s = build_structure(v);
    std::vector<TankSolution> tanks = solve_tanks(v, settings);
    std::vector<Run> runs;
    for (LiquidKind k : kinds)
        runs.push_back(run_one(v, s, tanks, k, 0)); // all: the frozen matching needs them

    const std::size_t listed = static_cast<std::size_t>(o.modes);
    auto shown = [listed](const Run& r) { return std::min(r.modes.size(), listed); };
    double structure_mass = 0;
    {
        const Eigen::MatrixXd R = s.rigid_modes(0);
        structure_mass = R.col(0).dot(s.mass() * R.col(0));
    }

    std::ostringstream t;
    char b[512];
    if (o.format == "table") {
        t << "slosh vehicle: " << v.name << " (" << v.path << ")\n";
        if (!v.description.empty())
            t << v.description << "\n";
        std::snprintf(b, sizeof b,
                      "structure: %d nodes, %zu elements, mass %.6g kg; axial acceleration %.6g "
                      "m/s^2; reference z %.6g m\n",
                      s.node_count(), s.elements().size(), structure_mass, v.axial_acceleration,
                      v.reference_z);
        t << b;
        for (std::size_t i = 0; i < tanks.size(); ++i) {
            const auto& k = tanks[i];
            std::snprintf(
                b, sizeof b,
                "tank %s: case %s, fill %s (height %.6g m), liquid mass %.6g kg, on "
                "beam '%s' from z %.6g m to %.6g m, %zu slosh modes (first %.6g Hz "
                "tank-fixed)\n",
                k.name.c_str(), v.tanks[i].case_path.c_str(), v.tanks[i].fill_text.c_str(),
                k.fill_height, k.liquid_mass, v.beams[k.beam].name.c_str(), k.z_bottom + k.offset,
                k.fill_height + k.offset, k.kappa.size(),
                std::sqrt(v.axial_acceleration * k.kappa.front()) / (2 * std::numbers::pi));
            t << b;
        }
        t << conventions << "\n";
        for (const auto& r : runs) {
            t << "\nliquid: " << liquid_name(r.kind) << "\n";
            std::snprintf(b, sizeof b, "%5s %15s %15s %22s %10s", "mode", "frequency (Hz)",
                          "omega (rad/s)", "generalized mass (kg)", "structure");
            t << b;
            for (const auto& k : tanks)
                t << " " << k.name << " slosh";
            t << "\n";
            for (std::size_t m = 0; m < shown(r); ++m) {
                const auto& md = r.modes[m];
                std::snprintf(b, sizeof b, "%5zu %15.8g %15.8g %22.8g %10.4f", m + 1, md.frequency,
                              std::sqrt(md.omega2), md.generalized_mass, md.structure_share);
                t << b;
                for (std::size_t k = 0; k < tanks.size(); ++k) {
                    const int width = static_cast<int>(tanks[k].name.size() + 6);
                    std::snprintf(b, sizeof b, " %*.4f", width, md.tank_shares[k]);
                    t << b;
                }
                t << "\n";
            }
        }
        if (runs.size() > 1) {
            const Run& f = runs[0];
            t << "\ndifferences from fem (relative frequency differences). analog: the k-th mode "
                 "against fem's k-th (both have the same slosh coordinates); frozen: its k-th "
                 "mode against fem's k-th bending mode (structure share above "
              << bending_share << "):\n";
            std::snprintf(b, sizeof b, "%5s %15s %15s %11s %8s %15s %15s %11s\n", "mode",
                          "fem (Hz)", "analog (Hz)", "difference", "| bend", "fem (Hz)",
                          "frozen (Hz)", "difference");
            t << b;
            std::vector<std::size_t> bending;
            for (std::size_t m = 0; m < f.modes.size(); ++m)
                if (f.modes[m].structure_share > bending_share)
                    bending.push_back(m);
            const std::size_t rows =
                std::min(listed, std::max(f.modes.size(), runs[2].modes.size()));
            for (std::size_t m = 0; m < rows; ++m) {
                std::string a1 = "-", a2 = "-", a3 = "-", z1 = "-", z2 = "-", z3 = "-";
                if (m < f.modes.size() && m < runs[1].modes.size()) {
                    a1 = fixed(f.modes[m].frequency, "%.8g");
                    a2 = fixed(runs[1].modes[m].frequency, "%.8g");
                    a3 = fixed((runs[1].modes[m].frequency - f.modes[m].frequency) /
                                   f.modes[m].frequency,
                               "%+.2e");
                }
                if (m < bending.size() && m < runs[2].modes.size()) {
                    const double ff = f.modes[bending[m]].frequency;
                    z1 = fixed(ff, "%.8g") + " #" + std::to_string(bending[m] + 1);
                    z2 = fixed(runs[2].modes[m].frequency, "%.8g");
                    z3 = fixed((runs[2].modes[m].frequency - ff) / ff, "%+.2e");
                }
                std::snprintf(b, sizeof b, "%5zu %15s %15s %11s %8s %15s %15s %11s\n", m + 1,
                              a1.c_str(), a2.c_str(), a3.c_str(), "|", z1.c_str(), z2.c_str(),
                              z3.c_str());
                t << b;
            }
            t << "Why they differ: fem and analog are one model in pure translation; in pitch and "
                 "bending the analog's slosh masses act at z_n through springs (d_n counts the "
                 "moment of the slosh mass's weight) while the potential flow couples "
                 "inertially at the pendulum hinge, and the fixed mass's I_0 replaces the "
                 "distributed rigid-lid inertia along the span (docs/theory.md, \"Coupled "
                 "vehicle modes\"). Frozen liquid has no slosh modes; all of its mass moves with "
                 "the "
                 "wall (above the slosh frequencies the slosh masses hardly move) and it carries "
                 "the pitch inertia of a solid, so its bending modes are lower.\n";
        }
    } else if (o.format == "csv") {
        t << "liquid,mode,frequency_hz,omega_rad_per_s,generalized_mass_kg,structure_share";
        for (const auto& k : tanks)
            t << "," << k.name << "_slosh_share";
        t << "\n";
        for (const auto& r : runs)
            for (std::size_t m = 0; m < shown(r); ++m) {
                const auto& md = r.modes[m];
                std::snprintf(b, sizeof b, "%s,%zu,%.12g,%.12g,%.12g,%.10g",
                              liquid_name(r.kind).c_str(), m + 1, md.frequency,
                              std::sqrt(md.omega2), md.generalized_mass, md.structure_share);
                t << b;
                for (double sh : md.tank_shares)
                    t << "," << fixed(sh, "%.10g");
                t << "\n";
            }
    } else {
        nlohmann::ordered_json j;
        j["vehicle"] = v.name;
        j["file"] = v.path;
        j["conventions"] = conventions;
        j["axial_acceleration_m_per_s2"] = v.axial_acceleration;
        j["reference_z_m"] = v.reference_z;
        j["structure"] = {{"nodes", s.node_count()},
                          {"elements", s.elements().size()},
                          {"mass_kg", structure_mass}};
        for (std::size_t i = 0; i < tanks.size(); ++i) {
            const auto& k = tanks[i];
            nlohmann::ordered_json jt{{"name", k.name},
                                      {"case", v.tanks[i].case_path},
                                      {"fill", v.tanks[i].fill_text},
                                      {"fill_height_m", k.fill_height},
                                      {"liquid_mass_kg", k.liquid_mass},
                                      {"beam", v.beams[k.beam].name},
                                      {"z_bottom_m", k.z_bottom + k.offset},
                                      {"z_surface_m", k.fill_height + k.offset}};
            for (double kappa : k.kappa)
                jt["tank_fixed_slosh_hz"].push_back(std::sqrt(v.axial_acceleration * kappa) /
                                                    (2 * std::numbers::pi));
            j["tanks"].push_back(jt);
        }
        for (const auto& r : runs) {
            nlohmann::ordered_json jr;
            jr["liquid"] = liquid_name(r.kind);
            for (std::size_t i = 0; i < r.labels.size(); ++i)
                jr["coordinates"].push_back({{"name", r.labels[i]}, {"unit", r.units[i]}});
            for (std::size_t m = 0; m < shown(r); ++m) {
                const auto& md = r.modes[m];
                nlohmann::ordered_json jm{{"frequency_hz", md.frequency},
                                          {"omega_rad_per_s", std::sqrt(md.omega2)},
                                          {"generalized_mass_kg", md.generalized_mass},
                                          {"structure_share", md.structure_share},
                                          {"tank_slosh_shares", md.tank_shares}};
                jm["shape"] =
                    std::vector<double>(md.shape.data(), md.shape.data() + md.shape.size());
                jr["modes"].push_back(jm);
            }
            j["runs"].push_back(jr);
        }
        t << j.dump(2) << "\n";
    }
    if (!o.shapes.empty()) {
        // Mode shapes: one row per coordinate and liquid, a column per mode.
        std::ostringstream c;
        c << "liquid,coordinate,unit,z_m";
        for (int m = 0; m < o.modes; ++m)
            c << ",mode_" << m + 1;
        c << "\n";
        for (const auto& r : runs)
            for (std::size_t i = 0; i < r.labels.size(); ++i) {
                c << liquid_name(r.kind) << "," << r.labels[i] << "," << r.units[i] << ","
                  << (std::isnan(r.coordinate_z[i]) ? "" : fixed(r.coordinate_z[i], "%.10g"));
                for (int m = 0; m < o.modes; ++m)
                    c << ","
                      << (m < static_cast<int>(r.modes.size())
                              ? fixed(r.modes[m].shape(static_cast<Eigen::Index>(i)), "%.10g")
                              : "");
                c << "\n";
            }
        write_file_atomic(o.shapes, c.str());
    }
    if (o.output.empty())
        out << t.str();
    else
        write_file_atomic(o.output, t.str());
    return 0;
}

} // namespace slosh::verify
