#pragma once
// A tank case: contour, units, liquid, acceleration and fill levels, from a TOML case file
// (docs/case-format.md) or a plain contour file (a polyline of "r z" rows).
#include <string>
#include <vector>

#include "mesh/contour.hpp"
#include "verify/tables/table_contour.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify {

/// A ring baffle as the case file gives it: its plane and either its width or its inner radius.
struct BaffleSpec {
    double height = 0;       // m
    double width = 0;        // m, 0 when the inner radius is given
    double inner_radius = 0; // m, 0 when the width is given
    std::string label;
    int line = 0; // of the case file, for messages
};

struct TankCase {
    std::string path, name, description;
    std::string length_unit_name = "m";
    double length_unit = 1.0;              // metres per length unit
    mesh::Contour contour;                 // in metres
    std::string liquid = "water";
    double density = 1000.0;               // kg/m^3
    double kinematic_viscosity = 0;        // m^2/s; 0: not given (no damping computed)
    double axial_acceleration = standard_gravity; // m/s^2
    /// [liquid] surface_tension (N/m; 0: not given, the flat-surface model), contact_angle
    /// through the liquid (rad; 90 deg unless given) and contact_line ("free" or "pinned").
    double surface_tension = 0;
    double contact_angle = 1.5707963267948966;
    std::string contact_line = "free";
    std::vector<double> fills;             // metres
    /// Per fill: the level as the case file gives it when not a height ("50 %"), else empty.
    std::vector<std::string> fill_given;
    /// Vehicle stations ([station] in the case file): the station of z = 0, in metres, and
    /// +1 when stations increase with z ("up"), -1 when they increase towards the bottom ("down").
    bool has_station = false;
    double station_origin = 0, station_sign = 1;
    /// The vehicle station of height z (metres); meaningful when has_station.
    double station(double z) const { return station_origin + station_sign * z; }
    std::string table;                     // published table to compare with (path), if any
    std::string damping_table;             // published damping table (path), if any
    /// For a wall read from a tanking table: the rows used and those left out, with reasons.
    std::vector<TableContour> table_walls;
    std::vector<std::string> table_files;
    std::vector<BaffleSpec> baffles; // ring baffles, in file order
    /// The unit system outputs are printed in ("si" or "us", from a command's --units); empty:
    /// the case's own (US for cases in in or ft). Not a case-file key.
    std::string output_units;
};

/// Reads a TOML case file; throws InputError "path:line: problem".
TankCase load_case(const std::string& path);

/// Reads a plain contour file: '#' comments, a line "unit <u>", then one "r z" point per line.
TankCase load_contour_file(const std::string& path);

} // namespace slosh::verify
