#include "verify/analysis/sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "mesh/fill_volume.hpp"
#include "mesh/text_stream.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/units.hpp"
#include "verify/output/bond_number_json.hpp"
#include "verify/output/json_append.hpp"
#include "verify/tables/column_names.hpp"

namespace slosh::verify {

namespace {

struct Units {
    std::string length, volume, mass, inertia;
    double L, V, M, I;
};

// The output unit system (--units; default imperial for cases in inches or feet, the NSTS 08209
// columns, SI otherwise).
Units units_for(const TankCase& c) {
    constexpr double in = inch_m, ft = foot_m, slug = slug_kg;
    if (us_output(c))
        return {"in", "ft3", "slug", "slug_ft2", in, cubic_foot_m3, slug, slug * ft * ft};
    return {"m", "m3", "kg", "kg_m2", 1, 1, 1, 1};
}

using Column = SweepColumn;

constexpr double percent = 100.0;

std::vector<Column> columns_for(const Units& u, const SweepSettings& s,
                                const std::vector<int>& orders, double capacity) {
    std::vector<Column> c;
    const double L = u.L, V = u.V, M = u.M, I = u.I;
    auto mode = [](const FillResult& r, int n) -> const fem::SloshMass& {
        return r.analog.modes.at(static_cast<std::size_t>(n - 1));
    };
    auto lambda = [](const FillResult& r, int m, int n, bool err) {
        const Estimate e = lambda_of(r, m, n);
        return err ? e.error : e.value;
    };
    const bool imperial = u.mass == "slug";
    // NSTS 08209 prints the analog's spring in lbf/ft.
    const double spring_unit = imperial ? pound_kg * standard_gravity / foot_m : 1.0;
    const std::string spring_suffix = imperial ? "lbf_per_ft" : "n_per_m";
    // NSTS 08209 order first. Its slosh mass, XCG and lambda (and their errors) are mode 1's
    // under the names of the release before the one scheme for every mode below: aliases of
    // slosh_mass_1_<mass>, slosh_depth_1_<length>, lambda_1 and their _error columns, kept for
    // one release (docs/user-guide.md, "Column names").
    c.push_back({"fluid_volume_" + u.volume, [V](const FillResult& r) { return r.volume / V; }});
    c.push_back(
        {"surface_height_" + u.length, [L](const FillResult& r) { return r.fill_height / L; }});
    c.push_back(
        {"surface_radius_" + u.length, [L](const FillResult& r) { return r.surface_radius / L; }});
    c.push_back({"slosh_mass_" + u.mass, [=](const FillResult& r) { return mode(r, 1).mass / M; }});
    c.push_back({"slosh_xcg_from_surface_" + u.length,
                 [=](const FillResult& r) { return mode(r, 1).depth / L; }});
    c.push_back({"lambda", [=](const FillResult& r) { return lambda(r, 1, 1, false); }});
    c.push_back({"lambda_error", [=](const FillResult& r) { return lambda(r, 1, 1, true); }});
    c.push_back({"slosh_mass_error_" + u.mass,
                 [M](const FillResult& r) { return r.slosh_mass.at(0).error / M; }});
    c.push_back({"slosh_xcg_error_" + u.length,
                 [L](const FillResult& r) { return r.slosh_depth.at(0).error / L; }});
    c.push_back({"liquid_mass_" + u.mass, [M](const FillResult& r) { return r.liquid_mass / M; }});
    // The liquid's share of the tank's capacity, as a fill "50 %" means it, and the ullage.
    c.push_back({"fill_percent",
                 [capacity](const FillResult& r) { return r.volume / capacity * percent; }});
    c.push_back({"ullage_volume_" + u.volume,
                 [=](const FillResult& r) { return (capacity - r.volume) / V; }});
    // Every m = 1 mode n alike: frequency, lambda, the analog's slosh mass and its depth below
    // the surface with their error estimates, spring, pendulum and hinge.
    for (int n = 1; n <= s.problem.modes; ++n) {
        std::string k = "_"; // appended: gcc 12's -Wrestrict false positive on "_" + string
        k += std::to_string(n);
        c.push_back({"frequency" + k + "_hz",
                     [=](const FillResult& r) { return mode(r, n).omega / (2 * M_PI); }});
        c.push_back({"lambda" + k, [=](const FillResult& r) { return lambda(r, 1, n, false); }});
        c.push_back(
            {"lambda" + k + "_error", [=](const FillResult& r) { return lambda(r, 1, n, true); }});
        c.push_back({"slosh_mass" + k + "_" + u.mass,
                     [=](const FillResult& r) { return mode(r, n).mass / M; }});
        c.push_back({"slosh_mass" + k + "_error_" + u.mass,
                     [=](const FillResult& r) { return r.slosh_mass.at(n - 1).error / M; }});
        c.push_back({"slosh_depth" + k + "_" + u.length,
                     [=](const FillResult& r) { return mode(r, n).depth / L; }});
        c.push_back({"slosh_depth" + k + "_error_" + u.length,
                     [=](const FillResult& r) { return r.slosh_depth.at(n - 1).error / L; }});
        c.push_back({"spring" + k + "_" + spring_suffix,
                     [=](const FillResult& r) { return mode(r, n).spring / spring_unit; }});
        // The pendulum (L = a_x / omega^2 = 1 / kappa) only where a weight restores: none at
        // zero gravity (zero_gravity_note).
        c.push_back({"pendulum_length" + k + "_" + u.length,
                     [=](const FillResult& r) {
                         return r.axial_acceleration > 0 ? mode(r, n).pendulum_length / L
                                                         : std::nan("");
                     },
                     true});
        c.push_back({"hinge_below_surface" + k + "_" + u.length,
                     [=](const FillResult& r) {
                         return r.axial_acceleration > 0 ? mode(r, n).hinge_depth / L
                                                         : std::nan("");
                     },
                     true});
    }
    c.push_back(
        {"fixed_mass_" + u.mass, [M](const FillResult& r) { return r.fixed_mass.value / M; }});
    c.push_back({"fixed_mass_error_" + u.mass,
                 [M](const FillResult& r) { return r.fixed_mass.error / M; }});
    c.push_back({"fixed_mass_height_" + u.length,
                 [L](const FillResult& r) { return r.fixed_height.value / L; }});
    c.push_back({"fixed_mass_height_error_" + u.length,
                 [L](const FillResult& r) { return r.fixed_height.error / L; }});
    c.push_back({"fixed_inertia_" + u.inertia,
                 [I](const FillResult& r) { return r.fixed_inertia.value / I; }});
    c.push_back({"fixed_inertia_error_" + u.inertia,
                 [I](const FillResult& r) { return r.fixed_inertia.error / I; }});
    c.push_back({"impulsive_mass_" + u.mass,
                 [M](const FillResult& r) { return r.impulsive_mass.value / M; }});
    c.push_back({"sum_rule_residual_" + u.mass,
                 [M](const FillResult& r) { return r.analog.sum_rule_residual / M; }});
    c.push_back({"modes_kept",
                 [](const FillResult& r) { return static_cast<double>(r.analog.modes.size()); }});
    for (int m : orders) {
        if (m == 1)
            continue;
        for (int n = 1; n <= s.problem.modes; ++n)
            c.push_back({"lambda_m" + std::to_string(m) + "_n" + std::to_string(n),
                         [=](const FillResult& r) { return lambda(r, m, n, false); }});
    }
    c.push_back({"unknowns", [](const FillResult& r) { return static_cast<double>(r.unknowns); }});
    return c;
}

// The Bond number and, per lateral mode n, the capillary-gravity frequency factor
// lambda = omega sqrt(a / a_x) beside the flat surface's (the column lambda / lambda_n), its
// estimate, frequency, slosh mass and its depth with their estimates, spring, pendulum and hinge.
// Without a surface tension Bo is infinite and none is listed.
void add_capillary_columns(std::vector<Column>& c, const TankCase& tank, const SweepSettings& s) {
    const Units u = units_for(tank);
    c.push_back(
        {bond_number_key, [rho = tank.density, sigma = tank.surface_tension](const FillResult& r) {
             return bond_number(rho, r.axial_acceleration, r.surface_radius, sigma);
         }});
    auto row = [](const FillResult& r, int n) -> std::size_t {
        for (std::size_t k = 0; k < r.capillary.size(); ++k)
            if (r.capillary[k].m == 1 && r.capillary[k].n == n)
                return k;
        throw fem::NumericalError("no m = 1 capillary-gravity mode " + std::to_string(n));
    };
    // lambda = omega sqrt(a / a_x): no frequency factor at zero gravity (NaN, undefined).
    auto factor = [](const FillResult& r) {
        return r.axial_acceleration > 0 ? std::sqrt(r.surface_radius / r.axial_acceleration)
                                        : std::nan("");
    };
    const bool imperial = u.mass == "slug";
    const double spring_unit = imperial ? pound_kg * standard_gravity / foot_m : 1.0;
    const std::string spring_suffix = imperial ? "lbf_per_ft" : "n_per_m";
    // The rest of the liquid's mass and its height (tank z), once per row.
    c.push_back({"capillary_fixed_mass_" + u.mass,
                 [=](const FillResult& r) { return r.capillary_fixed_mass.value / u.M; }});
    c.push_back({"capillary_fixed_mass_error_" + u.mass,
                 [=](const FillResult& r) { return r.capillary_fixed_mass.error / u.M; }});
    c.push_back({"capillary_fixed_mass_height_" + u.length,
                 [=](const FillResult& r) { return r.capillary_fixed_height.value / u.L; }});
    c.push_back({"capillary_fixed_mass_height_error_" + u.length,
                 [=](const FillResult& r) { return r.capillary_fixed_height.error / u.L; }});
    for (int n = 1; n <= s.problem.modes; ++n) {
        const std::string k = n == 1 ? "" : "_" + std::to_string(n);
        const std::string nk = n == 1 ? std::string("_1") : k;
        c.push_back(
            {"capillary_lambda" + k,
             [=](const FillResult& r) { return r.capillary_omega.at(row(r, n)).value * factor(r); },
             true});
        c.push_back(
            {"capillary_lambda" + k + "_error",
             [=](const FillResult& r) { return r.capillary_omega.at(row(r, n)).error * factor(r); },
             true});
        // omega itself, defined at every acceleration, beside the flat surface's sqrt(a_x kappa).
        c.push_back({"capillary_omega" + nk + "_rad_per_s",
                     [=](const FillResult& r) { return r.capillary_omega.at(row(r, n)).value; }});
        c.push_back({"capillary_omega" + nk + "_error_rad_per_s",
                     [=](const FillResult& r) { return r.capillary_omega.at(row(r, n)).error; }});
        c.push_back({"flat_omega" + nk + "_rad_per_s",
                     [=](const FillResult& r) { return r.capillary.at(row(r, n)).omega_flat; }});
        c.push_back({"capillary_frequency" + (n == 1 ? std::string("_1") : k) + "_hz",
                     [=](const FillResult& r) {
                         return r.capillary_omega.at(row(r, n)).value / (2 * M_PI);
                     }});
        c.push_back(
            {"capillary_slosh_mass" + (n == 1 ? std::string("_1") : k) + "_" + u.mass,
             [=](const FillResult& r) { return r.capillary_mass.at(row(r, n)).value / u.M; }});
        c.push_back({"capillary_slosh_mass" + nk + "_error_" + u.mass, [=](const FillResult& r) {
                         return r.capillary_mass.at(row(r, n)).error / u.M;
                     }});
        // Below the flat surface of the same volume, from the modal moment (docs/theory.md).
        c.push_back({"capillary_slosh_depth" + nk + "_" + u.length, [=](const FillResult& r) {
                         return r.capillary_depth.at(row(r, n)).value / u.L;
                     }});
        c.push_back({"capillary_slosh_depth" + nk + "_error_" + u.length, [=](const FillResult& r) {
                         return r.capillary_depth.at(row(r, n)).error / u.L;
                     }});
        c.push_back({"capillary_spring" + nk + "_" + spring_suffix, [=](const FillResult& r) {
                         return r.capillary.at(row(r, n)).spring / spring_unit;
                     }});
        // a_x / omega^2, only for a_x > 0 (zero_gravity_note says why).
        c.push_back({"capillary_pendulum_length" + nk + "_" + u.length,
                     [=](const FillResult& r) {
                         const CapillaryModeRow& m = r.capillary.at(row(r, n));
                         return m.has_pendulum ? m.pendulum_length / u.L : std::nan("");
                     },
                     true});
        c.push_back({"capillary_hinge_below_surface" + nk + "_" + u.length,
                     [=](const FillResult& r) {
                         const CapillaryModeRow& m = r.capillary.at(row(r, n));
                         return m.has_pendulum ? m.hinge_depth / u.L : std::nan("");
                     },
                     true});
    }
}

std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

// A column's value of a row, NaN only where the column may be undefined there.
double checked(const SweepColumn& c, const FillResult& r) {
    const double v = c.value(r);
    if (!std::isfinite(v) && !(c.may_be_undefined && std::isnan(v)))
        throw fem::NumericalError("column " + c.name + " is not finite");
    return v;
}

// The aligned text table: each column as wide as its name or its widest value (7 significant
// digits), "-" where undefined.
std::string text_table(const std::vector<FillResult>& results, const std::vector<Column>& cols) {
    std::vector<std::vector<std::string>> cells(results.size());
    std::vector<std::size_t> width;
    for (const auto& c : cols)
        width.push_back(c.name.size());
    for (std::size_t i = 0; i < results.size(); ++i)
        for (std::size_t k = 0; k < cols.size(); ++k) {
            const double v = checked(cols[k], results[i]);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.7g", v);
            cells[i].push_back(std::isnan(v) ? "-" : buf);
            width[k] = std::max(width[k], cells[i].back().size());
        }
    std::string t;
    auto line = [&](auto cell) {
        for (std::size_t k = 0; k < cols.size(); ++k) {
            const std::string v = cell(k);
            t += (k ? "  " : "") + std::string(width[k] - v.size(), ' ') + v;
        }
        t += "\n";
    };
    line([&](std::size_t k) { return cols[k].name; });
    for (const auto& row : cells)
        line([&](std::size_t k) { return row[k]; });
    return t;
}

} // namespace

std::string format_sweep(const TankCase& tank, const SweepSettings& s,
                         const std::vector<int>& orders, const std::vector<FillResult>& results,
                         const std::string& format, const std::vector<SweepColumn>& cols) {
    (void)orders;
    const Units u = units_for(tank);
    slosh::mesh::TextStream text;
    if (format == "csv") {
        std::vector<std::string> names;
        for (const auto& c : cols)
            names.push_back(c.name);
        text << csv_header(names);
        for (const auto& r : results) {
            for (std::size_t k = 0; k < cols.size(); ++k) {
                const double v = checked(cols[k], r);
                text << (k ? "," : "") << (std::isnan(v) ? std::string() : number(v));
            }
            text << "\n";
        }
    } else if (format == "table") {
        text << tank.name << ": " << hierarchy_estimate_sentence() << "\n"
             << text_table(results, cols);
        if (const std::string note = zero_gravity_note(results); !note.empty())
            text << note << "\n";
    } else {
        nlohmann::ordered_json j = nlohmann::ordered_json::object();
        j["case"] = tank.name;
        j["units"] = {
            {"length", u.length}, {"volume", u.volume}, {"mass", u.mass}, {"inertia", u.inertia}};
        j["element_order"] = s.problem.element_order;
        j["error_estimate"] = hierarchy_estimate_sentence();
        // A row's keys are the CSV's columns; without a surface tension Bo is infinite at every
        // row, null once here (with one, the column bond_number gives it per row).
        if (!(tank.surface_tension > 0))
            j[bond_number_key] = bond_number_json(std::numeric_limits<double>::infinity());
        for (const auto& r : results) {
            nlohmann::ordered_json row = nlohmann::ordered_json::object();
            for (const auto& c : cols) {
                const double v = checked(c, r);
                if (std::isnan(v))
                    row[c.name] = nullptr;
                else
                    row[c.name] = v;
            }
            json_append(j, "rows", row);
        }
        if (const std::string note = zero_gravity_note(results); !note.empty())
            j["zero_gravity"] = note;
        text << j.dump(1) << "\n";
    }
    return text.str();
}

std::string zero_gravity_note(const std::vector<FillResult>& results) {
    for (const auto& r : results)
        if (!(r.axial_acceleration > 0))
            return "zero gravity (a_x = 0): no frequency factor omega sqrt(a / a_x) and no "
                   "pendulum length a_x / omega^2 (a pendulum's only restoring force is its "
                   "weight, and there is none): the capillary modes' omega, slosh mass, its depth "
                   "and spring k = m omega^2 are given, the surface tension restoring";
    return "";
}

SweepColumn acceleration_column(const TankCase& tank) {
    const bool imperial = us_output(tank);
    const DisplayUnit unit = imperial ? us_units().acceleration : si_units().acceleration;
    return {imperial ? "axial_acceleration_ft_per_s2" : "axial_acceleration_m_per_s2",
            [unit](const FillResult& r) { return unit.from_si(r.axial_acceleration); }};
}

std::vector<SweepColumn> sweep_columns(const TankCase& tank, const SweepSettings& s,
                                       const std::vector<int>& orders) {
    std::vector<Column> c =
        columns_for(units_for(tank), s, orders, mesh::tank_capacity(tank.contour.close()));
    if (tank.surface_tension > 0)
        add_capillary_columns(c, tank, s);
    if (damping_method(tank) == "none")
        return c;
    // The first lateral mode's damping (dimensionless; docs/theory.md, "Damping").
    auto first = [](const FillResult& r) {
        for (std::size_t k = 0; k < r.modes.size(); ++k)
            if (r.modes[k].m == 1 && r.modes[k].n == 1)
                return k;
        throw fem::NumericalError("no m = 1 mode for the damping columns");
    };
    c.push_back(
        {"damping_ratio_wall", [=](const FillResult& r) { return r.damping.at(first(r)).wall; }});
    c.push_back({"damping_ratio_baffles",
                 [=](const FillResult& r) { return r.damping.at(first(r)).baffles; }});
    c.push_back(
        {"damping_ratio", [=](const FillResult& r) { return r.damping_ratio.at(first(r)).value; }});
    c.push_back({"damping_ratio_error",
                 [=](const FillResult& r) { return r.damping_ratio.at(first(r)).error; }});
    return c;
}

} // namespace slosh::verify
