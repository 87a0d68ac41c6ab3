#pragma once
// Names the part of an axisymmetric tank a fill height lies in (aft dome, barrel, ogive or
// forward dome, nose) from the shape of its wall, so that findings can be stated by region.
#include <string>

#include "mesh/contour.hpp"

namespace slosh::verify {

enum class TankRegion { aft_dome, barrel, ogive, forward_dome, nose };

std::string region_name(TankRegion r);

/// The barrel is where the free-surface radius is within this fraction of the tank's largest
/// radius: the LWT barrel (165.06 in) varies by 0.05 in over its length while the domes leave
/// it by more than 1.6 in within 10 in (NSTS 08209 Table 3.3.1.2.1, surface radius column).
inline constexpr double barrel_radius_fraction = 0.99;
/// Above the barrel, the wall is a nose where it runs steeper than 45 degrees to the axis
/// (|dr/dz| > 1): the closure of the forward dome, not its taper.
inline constexpr double nose_wall_slope = 1.0;

class TankRegions {
  public:
    explicit TankRegions(const mesh::BoundaryLoop& loop);
    TankRegion at(double h) const;
    /// The free-surface radius at h and the wall's slope dr/dz there (central difference).
    double radius(double h) const;
    double slope(double h) const;

  private:
    mesh::BoundaryLoop m_loop;
    double m_barrel_bottom = 0, m_barrel_top = 0, m_r_max = 0;
    bool m_forward_is_ogive = false;
};

} // namespace slosh::verify
