#include "verify/cases/units.hpp"

#include <cctype>
#include <cmath>
#include <map>

namespace slosh::verify {

namespace {
constexpr double inch = 0.0254, foot = 0.3048, pound = 0.45359237;
constexpr double slug = pound * standard_gravity / foot; // lbf s^2 / ft

std::pair<double, std::string> split(const std::string& text, const std::string& field) {
    std::size_t pos = 0;
    double v = 0;
    try {
        v = std::stod(text, &pos);
    } catch (const std::exception&) {
        throw InputError(field + ": '" + text + "' does not start with a number");
    }
    if (!std::isfinite(v)) throw InputError(field + ": '" + text + "' is not a finite number");
    std::string unit = text.substr(pos);
    const auto b = unit.find_first_not_of(" \t");
    unit = b == std::string::npos ? "" : unit.substr(b, unit.find_last_not_of(" \t") - b + 1);
    if (unit.empty()) throw InputError(field + ": '" + text + "' has no unit");
    return {v, unit};
}

double lookup(const std::map<std::string, double>& table, const std::string& unit,
              const std::string& kind, const std::string& field) {
    auto it = table.find(unit);
    if (it == table.end()) {
        std::string known;
        for (const auto& [k, v] : table) known += (known.empty() ? "" : ", ") + k;
        throw InputError(field + ": unknown " + kind + " unit '" + unit + "' (known: " + known + ")");
    }
    return it->second;
}
} // namespace

double parse_number(const std::string& text, const std::string& field) {
    std::size_t pos = 0;
    double v = 0;
    try {
        v = std::stod(text, &pos);
    } catch (const std::exception&) {
        throw InputError(field + ": '" + text + "' is not a number");
    }
    if (text.find_first_not_of(" \t", pos) != std::string::npos)
        throw InputError(field + ": '" + text + "' is not a number");
    if (!std::isfinite(v)) throw InputError(field + ": '" + text + "' is not a finite number");
    return v;
}

double length_unit(const std::string& unit, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", inch}, {"ft", foot}};
    return lookup(t, unit, "length", field);
}

double volume_unit(const std::string& unit, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m^3", 1.0}, {"ft^3", foot * foot * foot}, {"in^3", inch * inch * inch}, {"l", 0.001}};
    return lookup(t, unit, "volume", field);
}

double parse_length(const std::string& text, const std::string& field) {
    const auto [v, u] = split(text, field);
    return v * length_unit(u, field);
}

double parse_acceleration(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m/s^2", 1.0}, {"ft/s^2", foot}, {"g0", standard_gravity}, {"g", standard_gravity}};
    const auto [v, u] = split(text, field);
    const double a = v * lookup(t, u, "acceleration", field);
    if (!(a > 0.0)) throw InputError(field + ": axial acceleration must be positive");
    return a;
}

double parse_density(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {{"kg/m^3", 1.0},
                                                    {"lb/ft^3", pound / (foot * foot * foot)},
                                                    {"slug/ft^3", slug / (foot * foot * foot)}};
    const auto [v, u] = split(text, field);
    const double rho = v * lookup(t, u, "density", field);
    if (!(rho > 0.0)) throw InputError(field + ": density must be positive");
    return rho;
}

double parse_kinematic_viscosity(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m^2/s", 1.0}, {"mm^2/s", 1e-6}, {"cSt", 1e-6}, {"ft^2/s", foot * foot}};
    const auto [v, u] = split(text, field);
    const double nu = v * lookup(t, u, "kinematic viscosity", field);
    if (!(nu > 0.0))
        throw InputError(field + ": kinematic viscosity must be positive");
    return nu;
}

} // namespace slosh::verify
