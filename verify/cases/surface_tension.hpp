#pragma once
// The capillary inputs of a case's [liquid] (surface_tension, contact_angle, contact_line), the
// Bond number every output with an acceleration prints, and the warning for a low acceleration
// without a surface tension (docs/case-format.md, docs/theory.md "Low gravity").
#include <string>

#include "verify/cases/units.hpp"

namespace slosh::verify {

/// The pound-force per inch in N/m (the US unit outputs print surface tension in).
inline constexpr double lbf_per_in = pound_kg * standard_gravity / inch_m;

/// Surface tension "<number> <unit>" with N/m, mN/m, dyn/cm or lbf/in, positive; N/m.
double parse_surface_tension(const std::string& text, const std::string& field);
/// Contact angle "<number> deg", through the liquid, strictly between 0 and 180 deg; radians.
double parse_contact_angle(const std::string& text, const std::string& field);

/// Contact line "free" or "pinned" (the meniscus slides along the wall, or its edge is held);
/// anything else is an InputError naming `field`.
std::string parse_contact_line(const std::string& text, const std::string& field);

/// The message for liquid.<key> (contact_angle, contact_line) given without a surface tension.
std::string needs_surface_tension(const std::string& key);

/// An axial acceleration as parse_acceleration reads it, but zero allowed (zero gravity, for a
/// liquid with a surface tension); m/s^2.
double parse_acceleration_or_zero(const std::string& text, const std::string& field);

/// Bo = rho a_x a^2 / sigma on the free-surface radius a; +inf without a surface tension.
double bond_number(double density, double axial_acceleration, double radius,
                   double surface_tension);

/// Below this axial acceleration (1e-2 g0) a case without a surface tension is warned.
double low_gravity_limit();

/// The one-line warning (ending in a newline) for a case at `axial_acceleration` (m/s^2) with no
/// surface tension when it lies below low_gravity_limit(); empty otherwise. `source` names the
/// case file or option.
std::string low_gravity_warning(double axial_acceleration, double surface_tension,
                                const std::string& source);

/// For a command whose values are the flat-surface model's only (`command`, e.g. "slosh
/// lagrange"): the one-line warning (ending in a newline) that they leave the surface tension's
/// stiffness out, for a case with one below low_gravity_limit() (the capillary-gravity modes
/// and their analog are in `slosh modes` and `slosh sweep`); low_gravity_warning's without one;
/// empty otherwise.
std::string flat_surface_warning(double axial_acceleration, double surface_tension,
                                 const std::string& source, const std::string& command);

/// "Bond number Bo = 12.3 [-] (rho a_x a^2 / sigma, a the free-surface radius)", or, infinite,
/// "no surface tension: Bo infinite": the one sentence every text output prints.
std::string bond_number_text(double bond);

/// The CSV column and JSON key of the Bond number in every output (JSON: null when infinite;
/// CSV: the column only for a case with a surface tension, a CSV cell holding numbers only).
inline constexpr const char* bond_number_key = "bond_number";

} // namespace slosh::verify
