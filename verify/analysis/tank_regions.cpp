#include "verify/analysis/tank_regions.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/liquid_region.hpp"

namespace slosh::verify {

namespace {
// Heights sampled to find the barrel, and the step of the slope's central difference, both as
// fractions of the tank's height: 1/1000 of the LWT LO2 tank is 0.6 in, finer than its rows.
constexpr int barrel_samples = 1000;
constexpr double slope_step = 1e-4;
} // namespace

std::string region_name(TankRegion r) {
    switch (r) {
    case TankRegion::aft_dome:
        return "aft dome";
    case TankRegion::barrel:
        return "barrel";
    case TankRegion::ogive:
        return "ogive";
    case TankRegion::forward_dome:
        return "forward dome";
    case TankRegion::nose:
        return "nose";
    }
    return "?";
}

TankRegions::TankRegions(const mesh::BoundaryLoop& loop) : m_loop(loop) {
    const double z0 = loop.z_min, z1 = loop.z_max;
    std::vector<std::pair<double, double>> samples;
    for (int k = 1; k < barrel_samples; ++k) {
        const double h = z0 + (z1 - z0) * k / barrel_samples;
        const double r = radius(h);
        if (std::isfinite(r))
            samples.push_back({h, r});
    }
    for (const auto& s : samples)
        m_r_max = std::max(m_r_max, s.second);
    m_barrel_bottom = z1, m_barrel_top = z0;
    for (const auto& [h, r] : samples)
        if (r >= barrel_radius_fraction * m_r_max)
            m_barrel_bottom = std::min(m_barrel_bottom, h),
            m_barrel_top = std::max(m_barrel_top, h);
    // A forward taper longer than the tank's radius is an ogive; a shorter one a dome.
    m_forward_is_ogive = z1 - m_barrel_top > m_r_max;
}

double TankRegions::radius(double h) const {
    try {
        return mesh::clip(m_loop, h).surface_radius();
    } catch (const mesh::ContourError&) {
        return NAN; // on a horizontal wall: no free surface there
    }
}

double TankRegions::slope(double h) const {
    const double d = slope_step * (m_loop.z_max - m_loop.z_min);
    const double a = std::max(h - d, m_loop.z_min + d), b = std::min(h + d, m_loop.z_max - d);
    return (radius(b) - radius(a)) / (b - a);
}

TankRegion TankRegions::at(double h) const {
    if (h < m_barrel_bottom)
        return TankRegion::aft_dome;
    if (h <= m_barrel_top)
        return TankRegion::barrel;
    if (!m_forward_is_ogive)
        return TankRegion::forward_dome;
    return std::abs(slope(h)) > nose_wall_slope ? TankRegion::nose : TankRegion::ogive;
}

} // namespace slosh::verify
