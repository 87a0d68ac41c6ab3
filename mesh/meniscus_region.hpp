#pragma once
// The liquid under a curved static meniscus (mesh/meniscus.hpp): the tank's loop from the apex
// down the axis, along the wall to the contact point, and back along the meniscus to the apex.
// The meniscus pieces are the free surface (BoundaryTag::free_surface); the mesher places the
// boundary vertices and the quadratic nodes on the solved curve.
#include "mesh/liquid_region.hpp"
#include "mesh/meniscus.hpp"

namespace slosh::mesh {

/// The region under a converged meniscus in the tank it was solved in: one loop, the free
/// surface the meniscus from the contact point (t = 0) to the axis (t = 1; arc length from the
/// axis s = (1 - t) times Meniscus::contact.s), LiquidRegion::meniscus set, fill_height the flat
/// surface's height for the same volume, free_surface the interval [0, contact radius]. Throws
/// ContourError when the meniscus did not converge.
LiquidRegion meniscus_region(const BoundaryLoop& loop, const Meniscus& meniscus);

} // namespace slosh::mesh
