#pragma once
// The equivalent-cylinder slosh model of NSTS 08209 section 3.3.1.2 (after NASA SP-106), in the
// table's own units (physics.md section 4).
namespace slosh::verify {

struct EquivalentCylinder {
    double height;     // He = V 12^3 / (pi R^2)          (in)
    double slosh_mass; // Ms = 0.4545 Mt (R/He) tanh(1.84 He/R)   (slug)
    double xcg;        // Hs = 1.086 R tanh(0.9205 He/R)  (in below the surface)
    double lambda;     // sqrt(1.841 tanh(1.841 He/R))
};

inline constexpr double nsts_g0_ft_per_s2 = 32.174;

/// From liquid volume (ft^3), surface radius (in) and density (lb/ft^3).
EquivalentCylinder equivalent_cylinder(double volume_ft3, double radius_in,
                                       double density_lb_per_ft3);

} // namespace slosh::verify
