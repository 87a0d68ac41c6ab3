#pragma once
// A tank wall from a tanking table: surface radius versus surface height, r(z) through the rows
// that survive the checks, with every row left out listed with its reason.
#include <string>
#include <vector>

#include "mesh/curve.hpp"
#include "verify/cases/units.hpp"
#include "verify/tables/csv_table.hpp"

namespace slosh::verify {

struct TableRowNote {
    int row;          // 1-based data row
    int line;         // line in the CSV file
    std::string reason;
};

struct TableContour {
    mesh::CurvePtr wall;           // in metres
    std::vector<double> z, r;      // kept rows, metres
    std::vector<double> volume;    // kept rows, m^3 (empty without a volume column)
    std::vector<TableRowNote> excluded;
    /// Rows whose volume increment disagrees with the integral of pi r^2 dz (kept, reported).
    std::vector<TableRowNote> volume_mismatch;
    /// Stretches where left-out rows make the wall an interpolation across them.
    std::vector<std::string> gaps;
    /// Rows whose proposed correction was applied.
    std::vector<TableRowNote> corrected;
};

struct TableColumns {
    std::string z = "surface_height_in", r = "surface_radius_in", volume = "fluid_volume_ft3";
    double length_unit = inch_m;            // metres per table length unit
    double volume_unit = 0.028316846592;    // m^3 per table volume unit (ft^3)
    std::string volume_unit_name = "ft^3";  // its name, printed beside table volumes
    /// Reviewed corrections to apply (tables/corrections.csv), or empty.
    std::string corrections;
};

/// Radius continuity: a row whose radius differs from the line through its kept neighbours, and
/// from the extrapolations of the two rows on either side, by more than this is a jump (m).
/// 3 in is 15 times the tables' radius tolerance of 0.2 in (NSTS 08209 3.3.1.2); the largest
/// genuine second difference in the External Tank tables is 1.5 in (aft dome, 1 in spacing).
inline constexpr double radius_jump_tolerance = 3 * inch_m;

/// Volume consistency: an increment is reported when it differs from int pi r^2 dz by more than
/// this fraction of the increment and by more than 1 ft^3 (the rows were thinned so that linear
/// interpolation stays within 0.2 in of the radius: 2 x 0.2/165 = 0.24 % of the area at the
/// cylinder radius, so 2 % is a real inconsistency, not interpolation).
inline constexpr double volume_relative_tolerance = 0.02;
inline constexpr double volume_absolute_tolerance = 0.028316846592; // 1 ft^3

TableContour contour_from_table(const CsvTable& t, const TableColumns& c);

} // namespace slosh::verify
