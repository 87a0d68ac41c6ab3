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
    /// Interior points laid in rows before CGAL's refinement (mesher.cpp): automatic from
    /// 8,000 triangles, where refining from the boundary alone grows faster than the mesh.
    enum class Seeding { automatic, never, always } seeding = Seeding::automatic;
};

/// A singular point of the liquid section: a contact line (free surface meeting a wall) or a
/// wall corner (two wall pieces meeting at an interior angle other than 180 degrees, including
/// re-entrant corners above 180 degrees).
struct ContactPoint {
    Point p;
    double angle;    // interior angle of the liquid section at the point (rad, 0..2 pi)
    double exponent; // size ~ rho^exponent near the point (0: no grading)
    double base;     // the size the grading starts from at distance `reach` (m)
    double reach;    // radius of the graded neighbourhood (m)
    bool contact;    // a contact line (else a wall corner)
};

class SizeField {
public:
    SizeField(const LiquidRegion& g, const MeshOptions& o);
    double operator()(Point p) const;
    /// The same size by a scan of every singular point: the reference the indexed query is
    /// tested against (the two agree bit for bit: each candidate's value is the same expression
    /// and the minimum does not depend on the order).
    double by_scan(Point p) const;
    /// Contact lines and graded wall corners.
    const std::vector<ContactPoint>& contacts() const { return m_contacts; }
    /// The distance from c within which c's grading makes the size smaller than `size` (m): no
    /// point farther away owes a size below it to c.
    double graded_radius(const ContactPoint& c, double size) const;

  private:
    double smooth_size(Point p) const;
    double graded(double s, const ContactPoint& c, Point p) const;
    void build_index();
    double m_h, m_global, m_surface, m_grading, m_min, m_reach, m_scale;
    int m_order;
    std::vector<ContactPoint> m_contacts;
    // The graded singular points bucketed on a uniform grid over the box of their neighbourhoods
    // (each in every cell its neighbourhood's box touches), in compressed rows: a query visits the
    // few points of its cell, not all of them (a polyline wall makes one per vertex).
    Point m_grid_lo{}, m_grid_hi{};
    double m_cell = 1.0;
    long m_nr = 0, m_nz = 0;
    std::vector<std::size_t> m_cell_start, m_cell_items;
};

} // namespace slosh::mesh
