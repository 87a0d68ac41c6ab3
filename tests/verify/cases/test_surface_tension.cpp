// The capillary inputs and the Bond number (verify/cases/surface_tension).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "verify/cases/surface_tension.hpp"

using namespace slosh::verify;

// Water at 20 C is about 72.8 mN/m; the same tension in each unit (1 dyn/cm = 1 mN/m; 1 lbf/in =
// 4.4482216152605 N / 0.0254 m = 175.126835... N/m by the definitions of the pound and the inch).
TEST(SurfaceTension, UnitsConvertToNewtonsPerMetre) {
    EXPECT_DOUBLE_EQ(parse_surface_tension("0.0728 N/m", "x"), 0.0728);
    EXPECT_DOUBLE_EQ(parse_surface_tension("72.8 dyn/cm", "x"), 0.0728);
    EXPECT_DOUBLE_EQ(parse_surface_tension("72.8 mN/m", "x"), 0.0728);
    EXPECT_NEAR(parse_surface_tension("1 lbf/in", "x"), 175.12683524647638, 1e-10);
    for (const char* bad : {"0 N/m", "-1 N/m", "1 N", "1", "x N/m", "inf N/m"})
        EXPECT_THROW(parse_surface_tension(bad, "liquid.surface_tension"), InputError) << bad;
    try {
        parse_surface_tension("3 N/cm", "case.toml:7: liquid.surface_tension");
        FAIL();
    } catch (const InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("case.toml:7: liquid.surface_tension"), std::string::npos) << w;
        EXPECT_NE(w.find("N/cm"), std::string::npos) << w;
        EXPECT_NE(w.find("lbf/in"), std::string::npos) << w; // the known units listed
    }
}

TEST(SurfaceTension, ContactAngleInDegreesStrictlyBetween0And180) {
    EXPECT_DOUBLE_EQ(parse_contact_angle("90 deg", "x"), std::numbers::pi / 2);
    EXPECT_DOUBLE_EQ(parse_contact_angle("45deg", "x"), std::numbers::pi / 4);
    for (const char* bad : {"0 deg", "180 deg", "-5 deg", "200 deg", "1.5 rad", "90"})
        EXPECT_THROW(parse_contact_angle(bad, "x"), InputError) << bad;
}

// Bo = rho a_x a^2 / sigma: water (1000 kg/m^3, 0.0728 N/m) in a 1 m tank at 1 g0 is 1.347e5;
// at 1e-6 g0 it is 0.1347. Without a surface tension it is infinite.
TEST(SurfaceTension, BondNumberOnTheSurfaceRadius) {
    EXPECT_NEAR(bond_number(1000, 9.80665, 1.0, 0.0728), 9806.65 / 0.0728, 1e-9);
    EXPECT_NEAR(bond_number(1000, 9.80665e-6, 1.0, 0.0728), 0.134707, 1e-6);
    EXPECT_NEAR(bond_number(1000, 1.0, 2.0, 1.0), 4000.0, 1e-12);
    EXPECT_TRUE(std::isinf(bond_number(1000, 9.80665, 1.0, 0.0)));
    EXPECT_NE(bond_number_text(0.5).find("0.5 [-]"), std::string::npos);
    EXPECT_EQ(bond_number_text(bond_number(1, 1, 1, 0)), "no surface tension: Bo infinite");
}

// Below 1e-2 g0 without a surface tension: one line naming the source and Bo >> 100; at or
// above it, or with a surface tension, nothing.
TEST(SurfaceTension, LowGravityWarning) {
    const std::string w = low_gravity_warning(1e-4 * 9.80665, 0.0, "tank.toml");
    EXPECT_NE(w.find("tank.toml"), std::string::npos);
    EXPECT_NE(w.find("0.0001 g0"), std::string::npos) << w;
    EXPECT_NE(w.find("Bo >> 100"), std::string::npos);
    EXPECT_EQ(w.find('\n'), w.size() - 1);
    EXPECT_EQ(low_gravity_warning(1e-2 * 9.80665, 0.0, "t"), "");
    EXPECT_EQ(low_gravity_warning(1e-4 * 9.80665, 0.07, "t"), "");
}

// The commands whose values are the flat surface's: with a surface tension below 1e-2 g0 they say
// the surface tension's stiffness is left out, naming themselves; without one the low-gravity
// warning; nothing at or above the limit.
TEST(SurfaceTension, FlatSurfaceWarning) {
    const double g0 = 9.80665;
    const std::string w = flat_surface_warning(1e-4 * g0, 0.07, "tank.toml", "slosh lagrange");
    EXPECT_EQ(w.rfind("slosh: warning: tank.toml: axial acceleration 0.0001 g0", 0), 0u) << w;
    EXPECT_NE(w.find("slosh lagrange gives the flat-surface model's values"), std::string::npos);
    EXPECT_EQ(w.find('\n'), w.size() - 1);
    EXPECT_EQ(flat_surface_warning(1e-2 * g0, 0.07, "t", "slosh lagrange"), "");
    EXPECT_EQ(flat_surface_warning(1e-4 * g0, 0.0, "t", "slosh lagrange"),
              low_gravity_warning(1e-4 * g0, 0.0, "t"));
    EXPECT_FALSE(flat_surface_warning(0.0, 0.07, "t", "x").empty());
}
