#pragma once
// Tank contours and the log-log fit shared by the tests.
#include <cmath>
#include <memory>
#include <vector>

#include "mesh/contour.hpp"
#include "mesh/liquid_region.hpp"

namespace slosh::test {

inline mesh::BoundaryLoop cylinder_loop(double radius, double height) {
    mesh::Contour c;
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{0, 0}, mesh::Point{radius, 0}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{radius, 0}, mesh::Point{radius, height}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{radius, height}, mesh::Point{0, height}));
    return c.close();
}

/// Cone with its vertex down at the origin, half angle 45 degrees, height `height`.
inline mesh::BoundaryLoop cone45_loop(double height) {
    mesh::Contour c;
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{0, 0}, mesh::Point{height, height}));
    c.add(std::make_shared<mesh::LineSegment>(mesh::Point{height, height}, mesh::Point{0, height}));
    return c.close();
}

/// Sphere of radius R centred at the origin.
inline mesh::BoundaryLoop sphere_loop(double radius) {
    mesh::Contour c;
    c.add(mesh::EllipticalArc::through({0, 0}, radius, radius, {0, -radius}, {0, radius}, true));
    return c.close();
}

/// Torus tube: circle of radius b about (c, 0), c > b.
inline mesh::BoundaryLoop torus_loop(double c, double b) {
    mesh::Contour k;
    k.add(mesh::EllipticalArc::through({c, 0}, b, b, {c, -b}, {c, b}, true));
    k.add(mesh::EllipticalArc::through({c, 0}, b, b, {c, b}, {c, -b}, true));
    return k.close();
}

/// Flat-bottom annular cylinder: a central column of radius b inside the wall of radius a, from
/// z = 0 to `height` (a closed contour that never touches the axis).
inline mesh::BoundaryLoop annulus_loop(double b, double a, double height) {
    mesh::Contour k;
    k.add(std::make_shared<mesh::LineSegment>(mesh::Point{b, 0}, mesh::Point{a, 0}));
    k.add(std::make_shared<mesh::LineSegment>(mesh::Point{a, 0}, mesh::Point{a, height}));
    k.add(std::make_shared<mesh::LineSegment>(mesh::Point{a, height}, mesh::Point{b, height}));
    k.add(std::make_shared<mesh::LineSegment>(mesh::Point{b, height}, mesh::Point{b, 0}));
    return k.close();
}

/// The liquid between concentric spheres (radii b < R, centre at the origin) below the equator,
/// its flat surface z = 0 meeting both: the section touches the axis on two pieces, which a tank
/// contour cannot describe (it closes along the axis only at its ends), so the region is built
/// here, counter-clockwise: the outer sphere up to the surface, the surface inward, the inner
/// sphere down to the axis, the axis down.
inline mesh::LiquidRegion concentric_shell_region(double b, double R) {
    mesh::LiquidRegion g;
    g.fill_height = 0;
    g.free_surface = {{b, R}};
    g.length_scale = 2 * R;
    g.loops = {{
        {mesh::EllipticalArc::through({0, 0}, R, R, {0, -R}, {R, 0}, true),
         mesh::BoundaryTag::wall},
        {std::make_shared<mesh::LineSegment>(mesh::Point{R, 0}, mesh::Point{b, 0}),
         mesh::BoundaryTag::free_surface},
        {mesh::EllipticalArc::through({0, 0}, b, b, {b, 0}, {0, -b}, false),
         mesh::BoundaryTag::wall},
        {std::make_shared<mesh::LineSegment>(mesh::Point{0, -b}, mesh::Point{0, -R}),
         mesh::BoundaryTag::axis},
    }};
    return g;
}

/// Least-squares slope of log(y) against log(x): the observed order of y in x.
inline double fitted_rate(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace slosh::test
