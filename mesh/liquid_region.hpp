#pragma once
// The liquid below a flat free surface z = h: the tank loop clipped by the half plane z <= h,
// with exact boundary geometry (pieces of the original curves) and the free surface lines.
#include <vector>

#include "mesh/contour.hpp"

namespace slosh::mesh {

struct BoundaryPiece {
    CurvePtr curve; // parametrised on [0, 1] along the counter-clockwise boundary
    BoundaryTag tag;
};

/// The region's volume and centroid height, from one pass along its boundary.
struct RegionIntegrals {
    double volume = 0, centroid_z = 0;
};

struct LiquidRegion {
    /// Closed counter-clockwise loops (one per separate pool).
    std::vector<std::vector<BoundaryPiece>> loops;
    double fill_height = 0;
    /// Free surface intervals [r_inner, r_outer] on z = h.
    std::vector<std::pair<double, double>> free_surface;
    /// A curved free surface, the static meniscus from the axis to the wall (mesh/meniscus.hpp,
    /// mesh/meniscus_region.hpp); null for the flat surface z = fill_height.
    CurvePtr meniscus;
    double length_scale = 1;

    /// Largest free-surface radius a (physics.md section 1).
    double surface_radius() const;
    /// Meridian-section integrals by the divergence theorem along the exact boundary.
    double volume() const;             // 2 pi int r dr dz
    double centroid_z() const;         // z_G
    RegionIntegrals integrals() const; // both, for the cost of one
};

/// Clips the tank at fill height h. Throws ContourError when h is outside the tank, or lies
/// on a horizontal wall (no free surface).
LiquidRegion clip(const BoundaryLoop& loop, double h);

} // namespace slosh::mesh
