#pragma once
#include <string>

namespace slosh::mesh {

/// Kinds of boundary of the liquid's meridian section (physics.md section 1).
enum class BoundaryTag { wall = 1, free_surface = 2, axis = 3 };

inline std::string to_string(BoundaryTag t) {
    switch (t) {
    case BoundaryTag::wall: return "W";
    case BoundaryTag::free_surface: return "F";
    case BoundaryTag::axis: return "A";
    }
    return "?";
}

} // namespace slosh::mesh
