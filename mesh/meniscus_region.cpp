#include "mesh/meniscus_region.hpp"

#include <algorithm>

namespace slosh::mesh {

namespace {
// A contact this close (in parameter) to an end of its wall piece is at that end: the part of
// the piece below it would be too short to mesh.
constexpr double same_end = 1e-12;
} // namespace

LiquidRegion meniscus_region(const BoundaryLoop& loop, const Meniscus& m) {
    if (!m.converged() || !m.curve)
        throw ContourError("no liquid region under a meniscus that did not converge: " + m.message);
    const std::size_t n = loop.curves.size();
    std::size_t axis = n;
    for (std::size_t i = 0; i < n; ++i)
        if (loop.curves[i].tag == BoundaryTag::axis)
            axis = i;
    if (axis == n || m.contact.loop_curve >= n || m.contact.loop_curve == axis)
        throw ContourError("the meniscus was not solved in this tank (no axis, or its contact "
                           "point is not on a wall of it)");
    LiquidRegion g;
    std::vector<BoundaryPiece> pieces;
    // Down the axis from the apex.
    const CurvePtr& a = loop.curves[axis].curve;
    const double top = a->start().z, bottom = a->end().z;
    const double ta = std::clamp((top - m.apex_height) / (top - bottom), 0.0, 1.0);
    pieces.push_back({std::make_shared<SubCurve>(a, ta, 1.0), BoundaryTag::axis});
    // Along the wall to the contact point.
    for (std::size_t k = 1; k < n; ++k) {
        const std::size_t i = (axis + k) % n;
        const LoopCurve& c = loop.curves[i];
        if (i != m.contact.loop_curve) {
            pieces.push_back({c.curve, c.tag});
            continue;
        }
        if (m.contact.curve_t >= 1.0 - same_end)
            pieces.push_back({c.curve, c.tag});
        else if (m.contact.curve_t > same_end)
            pieces.push_back({std::make_shared<SubCurve>(c.curve, 0.0, m.contact.curve_t), c.tag});
        break;
    }
    // Back along the meniscus.
    g.meniscus = m.curve;
    pieces.push_back({std::make_shared<ReversedCurve>(m.curve), BoundaryTag::free_surface});
    g.loops.push_back(std::move(pieces));
    g.fill_height = m.flat_height;
    g.free_surface = {{0.0, m.contact.p.r}};
    g.length_scale = loop.length_scale;
    return g;
}

} // namespace slosh::mesh
