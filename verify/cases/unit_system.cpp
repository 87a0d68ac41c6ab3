#include "verify/cases/unit_system.hpp"

#include <stdexcept>

namespace slosh::verify {

namespace {
// The units module's exact definitions; pound-force = pound x standard gravity.
constexpr double inch = inch_m, foot = foot_m, pound = pound_kg;
constexpr double pound_force = pound * standard_gravity;
constexpr double slug = pound_force / foot; // lbf s^2 / ft
} // namespace

UnitSystem si_units() {
    return {"si",       {"m", 1.0},      {"m^3", 1.0},   {"kg", 1.0},
            {"N", 1.0}, {"kg m^2", 1.0}, {"m/s^2", 1.0}, {"kg/m^3", 1.0}};
}

UnitSystem us_units() {
    return {"us",
            {"in", inch},
            {"ft^3", foot * foot * foot},
            {"slug", slug},
            {"lbf", pound_force},
            {"slug ft^2", slug * foot * foot},
            {"ft/s^2", foot},
            {"lb/ft^3", pound / (foot * foot * foot)}};
}

UnitSystem unit_system(const std::string& name, const TankCase& tank, const std::string& field) {
    if (name == "si")
        return si_units();
    if (name == "us")
        return us_units();
    if (name.empty() && !tank.output_units.empty())
        return unit_system(tank.output_units, tank, field);
    if (name.empty())
        return tank.length_unit_name == "in" || tank.length_unit_name == "ft" ? us_units()
                                                                              : si_units();
    throw InputError(field + ": unknown unit system '" + name + "' (known: si, us)");
}

DisplayUnit propellant_entry_unit(bool stiffness, int angles, const UnitSystem& system) {
    const DisplayUnit &L = system.length, &M = system.mass, &F = system.force;
    const DisplayUnit mass[] = {M,
                                {M.symbol + " " + L.symbol, M.si * L.si},
                                {M.symbol + " " + L.symbol + "^2", M.si * L.si * L.si}};
    const DisplayUnit spring[] = {{F.symbol + "/" + L.symbol, F.si / L.si},
                                  F,
                                  {F.symbol + " " + L.symbol, F.si * L.si}};
    if (angles < 0 || angles > 2)
        throw std::invalid_argument("propellant_entry_unit: angles must be 0, 1 or 2");
    return stiffness ? spring[angles] : mass[angles];
}

bool us_output(const TankCase& tank) { return unit_system("", tank, "--units").name == "us"; }

std::string column_token(const std::string& symbol) {
    std::string t;
    for (const char c : symbol) {
        if (c == '^')
            continue;
        if (c == '/')
            t += "_per_";
        else if (c == ' ')
            t += "_";
        else
            t += c;
    }
    return t;
}

} // namespace slosh::verify
