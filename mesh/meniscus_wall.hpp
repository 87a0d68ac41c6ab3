#pragma once
// The tank's wall as a meniscus from the axis meets it: every piece of the boundary loop but
// the axis, in the loop's order from the axis's lower end, in a length unit of the solver's
// choice. Finds where a Young-Laplace profile, shifted to an apex height, first meets the wall
// (chords of the profile's steps against a bucketed polyline of the wall, then Newton on the
// true curves), and integrates pi r^2 dz along the wall up to a point.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "mesh/contour.hpp"
#include "mesh/meniscus_profile.hpp"
#include "mesh/segment_grid.hpp"

namespace slosh::mesh {

class MeniscusWall {
  public:
    /// Throws ContourError when the loop has no piece on the axis (the meniscus starts there).
    MeniscusWall(const BoundaryLoop& loop, double unit);

    struct Crossing {
        std::size_t loop_curve; // index into BoundaryLoop::curves
        double t;               // parameter on it
        double s;               // arc length on the profile (unit)
        Point p;                // the point (unit)
    };
    /// The first point (least arc length) where the profile with its apex at z0 meets the wall.
    std::optional<Crossing> first_crossing(const YoungLaplaceProfile& profile, double z0) const;

    /// pi int r^2 dz along the wall from the axis's lower end to parameter t of the loop curve
    /// (unit^3): the liquid's volume is this minus pi times the profile's v at the contact.
    double volume_to(std::size_t loop_curve, double t) const;
    /// The volume the whole loop encloses (unit^3).
    double capacity() const { return m_capacity; }

    /// The point, derivative and second derivative of a loop curve, in the unit.
    Point point(std::size_t loop_curve, double t) const;
    Point derivative(std::size_t loop_curve, double t) const;
    Point second_derivative(std::size_t loop_curve, double t) const;

    /// Where (loop_curve, t) lies within `reach` (unit) of a vertex between two wall pieces whose
    /// directions differ there: the direction (upward along the loop) of the piece on the
    /// vertex's other side; else nothing.
    std::optional<Point> beyond_corner(std::size_t loop_curve, double t, double reach) const;

    double axis_bottom() const { return m_axis_bottom; }
    double axis_top() const { return m_axis_top; }
    double max_radius() const { return m_max_radius; }
    /// The loop's length (unit).
    double perimeter() const { return m_perimeter; }

  private:
    struct WallSegment {
        Point a, b;
        std::size_t loop_curve;
        double ta, tb;
    };
    // The signed distance of p from the wall (positive inside: the loop runs counter-clockwise),
    // from the foot (loop_curve, t) on, which it updates.
    double signed_distance(Point p, std::size_t& loop_curve, double& t) const;
    // The signed distance of the profile's point at arc length s, apex at z0.
    double distance_at(const YoungLaplaceProfile& profile, double z0, double s,
                       std::size_t& loop_curve, double& t) const;
    // The wall segment nearest p within `radius`, if any.
    std::optional<std::size_t> nearest_segment(Point p, double radius) const;
    // The true crossing near a step whose chord crosses the wall's polyline.
    std::optional<Crossing> settle(const YoungLaplaceProfile& profile, double z0, std::size_t step,
                                   std::size_t loop_curve, double t) const;
    // The crossing between arc lengths a (inside) and b (outside) on the profile.
    std::optional<Crossing> refine(const YoungLaplaceProfile& profile, double z0, double a,
                                   double b, std::size_t loop_curve, double t) const;
    // Where the profile, inside at both ends of [a, b], comes closest to the wall: the first
    // crossing when it passes beyond (a meniscus nearly tangent to the wall).
    std::optional<Crossing> graze(const YoungLaplaceProfile& profile, double z0, double a, double b,
                                  std::size_t loop_curve, double t) const;

    const BoundaryLoop* m_loop;
    double m_unit;
    std::vector<std::size_t> m_order;    // wall pieces from the axis's lower end
    std::vector<std::size_t> m_position; // loop curve -> position in m_order
    std::vector<double> m_volume_before; // pi int r^2 dz over the pieces before, by position
    double m_capacity = 0, m_axis_bottom = 0, m_axis_top = 0, m_max_radius = 0, m_perimeter = 0;
    std::vector<WallSegment> m_segments;
    std::unique_ptr<SegmentGrid> m_grid;
};

} // namespace slosh::mesh
