#include "verify/cases/surface_tension.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {

// "<number> <unit>" with the unit looked up, with the message every quantity gives.
double quantity(const std::string& text, const std::string& field,
                const std::map<std::string, double>& units, const std::string& kind) {
    const auto [v, unit] = split_quantity(text, field);
    const auto it = units.find(unit);
    if (it == units.end()) {
        std::string known;
        for (const auto& [k, f] : units)
            known += (known.empty() ? "" : ", ") + k;
        throw InputError(field + ": unknown " + kind + " unit '" + unit + "' (known: " + known +
                         ")");
    }
    return v * it->second;
}

} // namespace

std::string parse_contact_line(const std::string& text, const std::string& field) {
    if (text != "free" && text != "pinned")
        throw InputError(field + " must be \"free\" or \"pinned\", not '" + text + "'");
    return text;
}

std::string needs_surface_tension(const std::string& key) {
    return "liquid." + key +
           " needs liquid.surface_tension (without it the surface is flat and has no contact "
           "angle)";
}

double parse_surface_tension(const std::string& text, const std::string& field) {
    // lbf/in: the pound-force (pound_kg g0 newtons) per inch; dyn/cm = 1e-5 N / 1e-2 m.
    static const std::map<std::string, double> units = {
        {"N/m", 1.0}, {"mN/m", 1e-3}, {"dyn/cm", 1e-3}, {"lbf/in", lbf_per_in}};
    const double sigma = quantity(text, field, units, "surface tension");
    if (!(sigma > 0.0))
        throw InputError(field + ": surface tension must be positive");
    return sigma;
}

double parse_contact_angle(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> units = {{"deg", 1.0}};
    const double deg = quantity(text, field, units, "angle");
    if (!(deg > 0.0 && deg < 180.0))
        throw InputError(field + ": contact angle must lie strictly between 0 and 180 deg");
    return deg * std::numbers::pi / 180.0;
}

double parse_acceleration_or_zero(const std::string& text, const std::string& field) {
    const auto [v, unit] = split_quantity(text, field);
    if (v != 0.0)
        return parse_acceleration(text, field);
    parse_acceleration("1 " + unit, field); // the unit checked, its message if unknown
    return 0.0;
}

double bond_number(double density, double axial_acceleration, double radius,
                   double surface_tension) {
    if (!(surface_tension > 0))
        return std::numeric_limits<double>::infinity();
    return density * axial_acceleration * radius * radius / surface_tension;
}

double low_gravity_limit() {
    return 1e-2 * standard_gravity;
}

std::string low_gravity_warning(double axial_acceleration, double surface_tension,
                                const std::string& source) {
    if (surface_tension > 0 || !(axial_acceleration < low_gravity_limit()))
        return "";
    char b[400];
    std::snprintf(
        b, sizeof b,
        "slosh: warning: %s: axial acceleration %.3g g0 is below 0.01 g0 and the case gives no "
        "surface tension: the flat-surface model assumes Bo >> 100 (give [liquid] "
        "surface_tension)\n",
        source.c_str(), axial_acceleration / standard_gravity);
    return b;
}

std::string flat_surface_warning(double axial_acceleration, double surface_tension,
                                 const std::string& source, const std::string& command) {
    if (!(surface_tension > 0))
        return low_gravity_warning(axial_acceleration, surface_tension, source);
    if (!(axial_acceleration < low_gravity_limit()))
        return "";
    char b[400];
    std::snprintf(b, sizeof b,
                  "slosh: warning: %s: axial acceleration %.3g g0 is below 0.01 g0: %s gives the "
                  "flat-surface model's values, without the surface tension's stiffness (the "
                  "capillary-gravity modes and their analog: slosh modes, slosh sweep)\n",
                  source.c_str(), axial_acceleration / standard_gravity, command.c_str());
    return b;
}

std::string bond_number_text(double bond) {
    if (std::isinf(bond))
        return "no surface tension: Bo infinite";
    char b[160];
    std::snprintf(b, sizeof b,
                  "Bond number Bo = %.6g [-] (rho a_x a^2 / sigma, a the free-surface radius)",
                  bond);
    return b;
}

} // namespace slosh::verify
