#pragma once
// Deflection shapes of the beam that carries a tank, from a small TOML file beside the case
// (docs/case-format.md, "Shapes files"): rigid translation, rigid rotation about a height, the
// report's beam-end shapes, Hermite beam elements, tabulated deflection functions.
#include <string>
#include <vector>

#include "fem/deflection_shape.hpp"

namespace slosh::verify {

struct ShapeSet {
    std::string path;
    std::string length_unit_name = "m";
    double length_unit = 1.0;                 // metres per unit
    std::vector<fem::DeflectionShape> shapes; // lengths in metres
    /// Height where the beam is held axially (weight terms); NaN: the liquid's centre of mass.
    double weight_reference_z;
    /// Rows of the tabulated shapes (z range, m), to check that they span the liquid.
    struct Range {
        std::string name;
        double z_min, z_max;
    };
    std::vector<Range> tabulated;
};

/// Reads a shapes file; throws InputError "path:line: problem".
ShapeSet load_shapes(const std::string& path);

} // namespace slosh::verify
