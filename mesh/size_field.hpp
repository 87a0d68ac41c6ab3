#pragma once
// Target element size over the liquid section: a global size, refinement toward the free surface
// with linear growth into the depth, and power-law grading into each contact line.
#include <cmath>
#include <cstddef>
#include <cstdint>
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
    /// At least graded_radius(c, size), without its pow: the seeds' rows skip by it the points
    /// whose disc cannot reach them.
    double graded_radius_bound(const ContactPoint& c, double size) const;

  private:
    // A node of the k-d tree over the graded singular points: the box of its points and the
    // extremes of their gradings, which bound from below the size any of them gives a query.
    struct Node {
        Point lo{}, hi{};
        double base_min = HUGE_VAL, reach_max = 0.0, exponent_max = 0.0;
        // The bound is compared in log2 space (one log2 a node instead of hypot and pow).
        double log2_base_min = 0.0, log2_reach_max = 0.0;
        std::uint32_t begin = 0, end = 0;  // its points: m_graded[begin, end)
        std::uint32_t left = 0, right = 0; // children (0: a leaf; the root is node 0)
    };
    // Median splits of at most 2^32 points are at most 32 deep: a query's stack of pending nodes
    // (one sibling a level, plus the node popped) holds fewer than this.
    static constexpr std::size_t max_depth = 64;

    double smooth_size(Point p) const;
    // The free surface's height at radius r: the fill height, or the meniscus's.
    double surface_height(double r) const;
    double graded(double s, const ContactPoint& c, Point p) const;
    double graded_fast(double s, const ContactPoint& c, Point p) const;
    void build_index();
    std::uint32_t build_node(std::size_t begin, std::size_t end);
    double log2_lower_bound(const Node& n, Point p) const;
    double m_h, m_global, m_surface, m_grading, m_min, m_reach, m_scale;
    double m_log2_min = 0.0;
    int m_order;
    std::vector<ContactPoint> m_contacts;
    // A meniscus's points sorted by radius (empty: flat).
    std::vector<double> m_surface_r, m_surface_z;
    // The graded singular points in a k-d tree (median splits, small leaves): a query descends
    // nearest first and skips every node whose bound cannot lower the size found so far, so it
    // visits the few points that decide its size, not every point whose neighbourhood reaches it
    // (a zigzag wall of 8e4 vertices puts thousands of corners within reach of each query).
    std::vector<ContactPoint> m_graded; // in the tree's order
    std::vector<Node> m_nodes;
};

} // namespace slosh::mesh
