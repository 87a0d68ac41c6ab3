#pragma once
// A tank's meridian contour: a chain of wall segments, validated, and closed into the boundary
// loop of the tank interior by flat rigid lids and the symmetry axis where needed.
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/boundary_tag.hpp"
#include "mesh/curve.hpp"

namespace slosh::mesh {

/// Accepted coordinates, in metres: every point of a tank (and every height that refers to one)
/// lies within this distance of the origin. Meshing works in absolute coordinates: CGAL's exact
/// predicates overflow (SIGFPE) for coordinates near 1e140 and its refinement never ends for
/// tanks of 1e154 m or 1e-150 m, so the range is bounded far inside what double precision holds,
/// and wide enough for any propellant tank (a millimetre model to a kilometre).
inline constexpr double max_coordinate = 1e6;

/// Invalid geometry; the message names the segment and the problem.
class ContourError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoopCurve {
    CurvePtr curve;
    BoundaryTag tag;
};

/// Closed counter-clockwise boundary of the tank interior in the (r, z) half plane.
struct BoundaryLoop {
    std::vector<LoopCurve> curves;
    double z_min = 0, z_max = 0, r_max = 0;
    /// A length that sets the scale of the tank (largest extent), for relative tolerances.
    double length_scale = 1;
};

class Contour {
public:
    /// Appends a wall segment; segments must join end to start.
    void add(CurvePtr segment, std::string label = {});
    const std::vector<CurvePtr>& segments() const { return m_segments; }
    bool empty() const { return m_segments.empty(); }

    /// Checks the contour and returns the closed interior loop. Throws ContourError naming the
    /// segment for: no segments, non-finite points, r < 0, gaps, zero length, self-crossing.
    BoundaryLoop close() const;

private:
    std::string name(std::size_t i) const;
    std::vector<CurvePtr> m_segments;
    std::vector<std::string> m_labels;
};

/// Polyline through the curve at `pieces` equal parameter steps (pieces + 1 points).
std::vector<Point> sample(const Curve& c, int pieces);

} // namespace slosh::mesh
