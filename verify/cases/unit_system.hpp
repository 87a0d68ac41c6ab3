#pragma once
// Output units: SI (m, m^3, kg, N, kg m^2) or US customary as the NSTS 08209 tables use them
// (in, ft^3, slug, lbf, slug ft^2). Quantities are SI inside the tool; a UnitSystem converts
// them for printing and names the unit beside every number.
#include <string>

#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

/// A unit to print in: its symbol and how many SI units one of it is.
struct DisplayUnit {
    std::string symbol;
    double si = 1.0;

    /// The SI value `v` in this unit.
    double from_si(double v) const { return v / si; }
};

struct UnitSystem {
    std::string name; // "si" or "us"
    DisplayUnit length, volume, mass, force, inertia, acceleration, density;
};

UnitSystem si_units();
UnitSystem us_units();

/// "si" or "us"; an empty name gives the tank's output_units when set, else the case's own
/// system (US for cases in in or ft). Throws InputError naming `field` for any other name.
UnitSystem unit_system(const std::string& name, const TankCase& tank, const std::string& field);

/// The unit of an entry of a propellant mass matrix A (`stiffness` false: mass, mass length,
/// mass length^2) or stiffness matrix B (force/length, force, force length) between two
/// coordinates of which `angles` (0, 1 or 2) are rotations in rad and the others lengths, in
/// the system's own length unit (SI: kg m, N/m; US: slug in, lbf/in, as every US length is in
/// inches). `slosh lagrange` and the report's propellant-matrix section both print in it.
DisplayUnit propellant_entry_unit(bool stiffness, int angles, const UnitSystem& system);

/// A unit symbol as a column-name suffix: "m^3" -> "m3", "ft/s^2" -> "ft_per_s2", "kg m" ->
/// "kg_m".
std::string column_token(const std::string& symbol);

/// Whether the tank's outputs are printed in US customary units (its output_units, else the
/// case's own system).
bool us_output(const TankCase& tank);

} // namespace slosh::verify
