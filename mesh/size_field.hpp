#pragma once
// Target element size over the liquid section: a global size, refinement toward the free surface
// with linear growth into the depth, and power-law grading into each contact line.
#include <vector>

#include "mesh/liquid_region.hpp"

namespace slosh::mesh {

struct MeshOptions {
    /// Sizes relative to the free-surface radius a.
    double global_size = 0.1;
    double surface_size = 0.02;
    /// Relative growth of the size with depth d below the surface: surface_size (1 + grading d/a).
    double grading = 4.0;
    /// Polynomial order the mesh serves; the contact-line grading depends on it.
    int element_order = 2;
    /// Smallest element allowed by contact grading, relative to a.
    double min_size = 1e-4;
    /// Multiplies the whole field (after every cap): 1.5 gives the error estimate's coarser mesh.
    double scale = 1.0;
    /// CGAL's bound on squared sine of the smallest angle (0.125: about 20.7 degrees).
    double shape_bound = 0.125;
};

struct ContactPoint {
    Point p;
    double angle;    // interior angle between free surface and wall (rad)
    double exponent; // size ~ rho^exponent near the point (0: no grading)
};

class SizeField {
public:
    SizeField(const LiquidRegion& g, const MeshOptions& o);
    double operator()(Point p) const;
    const std::vector<ContactPoint>& contacts() const { return m_contacts; }

private:
    double m_h, m_global, m_surface, m_grading, m_min, m_reach, m_scale;
    int m_order;
    std::vector<ContactPoint> m_contacts;
};

} // namespace slosh::mesh
