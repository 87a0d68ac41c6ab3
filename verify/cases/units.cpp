#include "verify/cases/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "mesh/contour.hpp"

namespace slosh::verify {

namespace {
constexpr double slug = pound_kg * standard_gravity / foot_m; // lbf s^2/ft; see slug_kg

constexpr const char* blanks = " \t";

// The number at the start of `text` (after blanks and an optional '+'); `used` is the number of
// characters read. from_chars reads no locale, no hexadecimal and no leading blanks.
NumberStatus read_prefix(const std::string& text, double& value, std::size_t& used) {
    std::size_t b = text.find_first_not_of(blanks);
    if (b == std::string::npos)
        return NumberStatus::not_a_number;
    if (text[b] == '+' && b + 1 < text.size() && text[b + 1] != '-')
        ++b;
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data() + b, text.data() + text.size(), v);
    if (ec == std::errc::result_out_of_range)
        return NumberStatus::out_of_range;
    if (ec != std::errc())
        return NumberStatus::not_a_number;
    used = static_cast<std::size_t>(end - text.data());
    if (!std::isfinite(v))
        return NumberStatus::not_finite;
    value = v;
    return NumberStatus::ok;
}

std::pair<double, std::string> split(const std::string& text, const std::string& field) {
    std::size_t pos = 0;
    double v = 0;
    const NumberStatus s = read_prefix(text, v, pos);
    if (s == NumberStatus::not_a_number)
        throw InputError(field + ": '" + text + "' does not start with a number");
    if (s != NumberStatus::ok)
        throw InputError(field + ": '" + text + "' " + describe(s));
    std::string unit = text.substr(pos);
    const auto b = unit.find_first_not_of(blanks);
    unit = b == std::string::npos ? "" : unit.substr(b, unit.find_last_not_of(blanks) - b + 1);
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

std::string names(const std::map<std::string, double>& table) {
    std::string known;
    for (const auto& [k, v] : table)
        known += (known.empty() ? "" : ", ") + k;
    return known;
}

const std::map<std::string, double>& length_units() {
    static const std::map<std::string, double> t = {
        {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", inch_m}, {"ft", foot_m}};
    return t;
}

const std::map<std::string, double>& volume_units() {
    static const std::map<std::string, double> t = {
        {"m^3", 1.0}, {"ft^3", cubic_foot_m3}, {"in^3", inch_m * inch_m * inch_m}, {"l", 0.001}};
    return t;
}

const std::map<std::string, double>& mass_units() {
    static const std::map<std::string, double> t = {
        {"kg", 1.0}, {"lb", pound_kg}, {"lbm", pound_kg}, {"slug", slug}};
    return t;
}
} // namespace

std::pair<double, std::string> split_quantity(const std::string& text, const std::string& field) {
    return split(text, field);
}

NumberStatus read_number(const std::string& text, double& value) {
    std::size_t pos = 0;
    double v = 0;
    const NumberStatus s = read_prefix(text, v, pos);
    if (s != NumberStatus::ok)
        return s;
    if (text.find_first_not_of(blanks, pos) != std::string::npos)
        return NumberStatus::not_a_number;
    value = v;
    return NumberStatus::ok;
}

std::string describe(NumberStatus s) {
    switch (s) {
    case NumberStatus::ok:
        return "is a number";
    case NumberStatus::not_a_number:
        return "is not a number";
    case NumberStatus::out_of_range:
        return "is out of range (double precision reaches magnitudes from about 5e-324 to 1.8e308)";
    case NumberStatus::not_finite:
        return "is not a finite number";
    }
    return "is not a number";
}

double parse_number(const std::string& text, const std::string& field) {
    double v = 0;
    const NumberStatus s = read_number(text, v);
    if (s != NumberStatus::ok)
        throw InputError(field + ": '" + text + "' " + describe(s));
    return v;
}

double length_unit(const std::string& unit, const std::string& field) {
    return lookup(length_units(), unit, "length", field);
}

double volume_unit(const std::string& unit, const std::string& field) {
    return lookup(volume_units(), unit, "volume", field);
}

double mass_unit(const std::string& unit, const std::string& field) {
    return lookup(mass_units(), unit, "mass", field);
}

double coordinate_in_range(double metres, const std::string& field) {
    if (std::abs(metres) <= mesh::max_coordinate)
        return metres;
    char b[160];
    std::snprintf(b, sizeof b,
                  ": %.6g m is outside the accepted range: every height must lie within %g m of "
                  "the origin",
                  metres, mesh::max_coordinate);
    throw InputError(field + b);
}

double parse_length(const std::string& text, const std::string& field) {
    const auto [v, u] = split(text, field);
    return v * length_unit(u, field);
}

double parse_acceleration(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m/s^2", 1.0}, {"ft/s^2", foot_m}, {"g0", standard_gravity}, {"g", standard_gravity}};
    const auto [v, u] = split(text, field);
    const double a = v * lookup(t, u, "acceleration", field);
    if (!(a > 0.0)) throw InputError(field + ": axial acceleration must be positive");
    return a;
}

double parse_density(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {{"kg/m^3", 1.0},
                                                    {"lb/ft^3", pound_kg / cubic_foot_m3},
                                                    {"slug/ft^3", slug / cubic_foot_m3}};
    const auto [v, u] = split(text, field);
    const double rho = v * lookup(t, u, "density", field);
    if (!(rho > 0.0)) throw InputError(field + ": density must be positive");
    return rho;
}

FillLevel parse_fill(const std::string& text, const std::string& field) {
    const auto [v, u] = split(text, field);
    FillLevel f;
    f.text = text;
    if (const auto it = length_units().find(u); it != length_units().end()) {
        f.quantity = FillQuantity::height;
        f.value = v * it->second;
    } else if (const auto iv = volume_units().find(u); iv != volume_units().end()) {
        f.quantity = FillQuantity::volume;
        f.value = v * iv->second;
    } else if (const auto im = mass_units().find(u); im != mass_units().end()) {
        f.quantity = FillQuantity::mass;
        f.value = v * im->second;
    } else if (u == "%") {
        f.quantity = FillQuantity::percent;
        f.value = v;
    } else {
        throw InputError(field + ": unknown fill unit '" + u + "': a fill is a height (" +
                         names(length_units()) + "), a liquid volume (" + names(volume_units()) +
                         "), a liquid mass (" + names(mass_units()) +
                         ") or a percent of capacity (%)");
    }
    if (f.quantity != FillQuantity::height && !(f.value > 0.0))
        throw InputError(field + ": '" + text +
                         "': a liquid volume, mass or percent must be positive");
    return f;
}

double parse_kinematic_viscosity(const std::string& text, const std::string& field) {
    static const std::map<std::string, double> t = {
        {"m^2/s", 1.0}, {"mm^2/s", 1e-6}, {"cSt", 1e-6}, {"ft^2/s", foot_m * foot_m}};
    const auto [v, u] = split(text, field);
    const double nu = v * lookup(t, u, "kinematic viscosity", field);
    if (!(nu > 0.0))
        throw InputError(field + ": kinematic viscosity must be positive");
    return nu;
}

} // namespace slosh::verify
