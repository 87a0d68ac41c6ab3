#pragma once
// Quantities with units on input ("1.5 m", "39.37 in", "9.80665 m/s^2"); SI internally.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace slosh::verify {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Metres per unit of length ("m", "cm", "mm", "in", "ft"); throws InputError naming `field`.
double length_unit(const std::string& unit, const std::string& field);

/// Parses "<number> <unit>" (space optional). `field` names the input in error messages.
double parse_length(const std::string& text, const std::string& field);
double parse_acceleration(const std::string& text, const std::string& field); // m/s^2
/// `metres` when it lies within mesh::max_coordinate of the origin, as every tank coordinate
/// does; throws InputError naming `field` otherwise (a height of 1e300 m overflows what is
/// computed from it).
double coordinate_in_range(double metres, const std::string& field);
/// Cubic metres per unit of volume ("m^3", "ft^3", "in^3", "l").
double volume_unit(const std::string& unit, const std::string& field);
double parse_density(const std::string& text, const std::string& field);      // kg/m^3
/// Kilograms per unit of mass ("kg", "lb", "lbm", "slug").
double mass_unit(const std::string& unit, const std::string& field);

/// What a fill level is given as.
enum class FillQuantity { height, volume, mass, percent };

/// A fill level as the user wrote it: "580 in", "10000 ft^3", "2e5 lb", "50 %".
struct FillLevel {
    FillQuantity quantity = FillQuantity::height;
    double value = 0; // m, m^3, kg, or percent of the tank capacity
    std::string text; // as given, for messages and output
};

/// Parses a fill level; the unit decides the quantity. An unknown unit names every accepted
/// quantity and its units.
FillLevel parse_fill(const std::string& text, const std::string& field);
/// Kinematic viscosity ("m^2/s", "mm^2/s", "cSt", "ft^2/s"), positive; m^2/s.
double parse_kinematic_viscosity(const std::string& text, const std::string& field);

/// "<number> <unit>" (space optional) as its number and unit; throws InputError naming `field`
/// when the number is missing or not finite, or the unit is empty.
std::pair<double, std::string> split_quantity(const std::string& text, const std::string& field);

/// Parses a finite number; throws InputError naming `field`.
double parse_number(const std::string& text, const std::string& field);

enum class NumberStatus { ok, not_a_number, out_of_range, not_finite };

/// Reads the whole of `text` (blanks around it allowed, a leading '+' too) as one number,
/// strictly: "4.67abc", "4,67" and "" are not numbers, "1e400" is out of range, "inf" and "nan"
/// are not finite. `value` is set only for ok.
NumberStatus read_number(const std::string& text, double& value);

/// The problem in words for a status other than ok, e.g. "is not a number".
std::string describe(NumberStatus s);

inline constexpr double standard_gravity = 9.80665; // m/s^2, = 32.174 ft/s^2 (NSTS 08209 g0)

/// The international inch, foot and pound (exact by definition) and the cubic foot, in SI.
inline constexpr double inch_m = 0.0254, foot_m = 0.3048, pound_kg = 0.45359237;
inline constexpr double cubic_foot_m3 = foot_m * foot_m * foot_m;
/// The slug (lbf s^2/ft) in kilograms, correctly rounded. pound_kg * standard_gravity / foot_m
/// in doubles, the value the unit tables read ("slug" on input), is one unit in the last place
/// lower; the outputs written with this one keep it.
inline constexpr double slug_kg = 14.593902937206364;

} // namespace slosh::verify
