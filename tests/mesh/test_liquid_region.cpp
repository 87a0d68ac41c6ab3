#include <gtest/gtest.h>

#include <cmath>

#include "../support.hpp"
#include "mesh/liquid_region.hpp"

using namespace slosh::mesh;

TEST(LiquidRegion, CylinderVolumeAndSurface) {
    const auto g = clip(slosh::test::cylinder_loop(2.0, 5.0), 1.5);
    EXPECT_NEAR(g.volume(), pi * 4.0 * 1.5, 1e-12);
    EXPECT_NEAR(g.centroid_z(), 0.75, 1e-12);
    EXPECT_DOUBLE_EQ(g.surface_radius(), 2.0);
    ASSERT_EQ(g.loops.size(), 1u);
    int fs = 0;
    for (const auto& p : g.loops[0])
        fs += p.tag == BoundaryTag::free_surface;
    EXPECT_EQ(fs, 1);
}

// Spherical cap of height h in a sphere of radius R: V = pi h^2 (3R - h) / 3 (exact geometry).
TEST(LiquidRegion, SphericalCapVolumeIsExact) {
    const double R = 1.3;
    for (double h : {0.1, 0.7, 1.3, 2.2}) {
        const auto g = clip(slosh::test::sphere_loop(R), h - R);
        EXPECT_NEAR(g.volume(), pi * h * h * (3 * R - h) / 3, 1e-12) << h;
        EXPECT_NEAR(g.surface_radius(), std::sqrt(h * (2 * R - h)), 1e-12);
    }
}

TEST(LiquidRegion, ConeVolume) {
    const auto g = clip(slosh::test::cone45_loop(2.0), 1.2);
    EXPECT_NEAR(g.volume(), pi * std::pow(1.2, 3) / 3, 1e-12);
    EXPECT_NEAR(g.centroid_z(), 0.75 * 1.2, 1e-12);
}

// The one-pass integrals: exact for the spherical cap (V = pi h^2 (3R - h) / 3, centroid of the
// cap z_G = -3 (2R - h)^2 / (4 (3R - h)) from the sphere's centre), and the very numbers of
// volume() and centroid_z().
TEST(LiquidRegion, OnePassIntegralsAreTheVolumeAndCentroid) {
    const double R = 1.3;
    for (double h : {0.1, 0.7, 2.2}) {
        const auto g = clip(slosh::test::sphere_loop(R), h - R);
        const RegionIntegrals i = g.integrals();
        EXPECT_NEAR(i.volume, pi * h * h * (3 * R - h) / 3, 1e-12) << h;
        EXPECT_NEAR(i.centroid_z, -3 * (2 * R - h) * (2 * R - h) / (4 * (3 * R - h)), 1e-12) << h;
        EXPECT_EQ(i.volume, g.volume());
        EXPECT_EQ(i.centroid_z, g.centroid_z());
    }
}

TEST(LiquidRegion, TorusHasAnAnnularSurface) {
    const auto g = clip(slosh::test::torus_loop(2.0, 0.5), 0.25);
    ASSERT_EQ(g.free_surface.size(), 1u);
    const double half = std::sqrt(0.25 - 0.0625);
    EXPECT_NEAR(g.free_surface[0].first, 2.0 - half, 1e-12);
    EXPECT_NEAR(g.free_surface[0].second, 2.0 + half, 1e-12);
}

TEST(LiquidRegion, FillAtAJointOfSegments) {
    // Fill exactly at the equator where the hemispherical bottom meets the cylinder.
    Contour c;
    c.add(EllipticalArc::through({0, 1}, 1, 1, {0, 0}, {1, 1}, true));
    c.add(std::make_shared<LineSegment>(Point{1, 1}, Point{1, 3}));
    c.add(std::make_shared<LineSegment>(Point{1, 3}, Point{0, 3}));
    const auto g = clip(c.close(), 1.0);
    EXPECT_NEAR(g.volume(), 2 * pi / 3, 1e-12);
}

TEST(LiquidRegion, RejectsFillsOutsideTheTank) {
    const auto loop = slosh::test::cylinder_loop(1.0, 2.0);
    EXPECT_THROW(clip(loop, -0.1), ContourError);
    EXPECT_THROW(clip(loop, 0.0), ContourError);
    EXPECT_THROW(clip(loop, 2.0), ContourError);
    EXPECT_THROW(clip(loop, 3.0), ContourError);
    EXPECT_THROW(clip(loop, NAN), ContourError);
}

// Fills 1e-9 m either side of the tangent point of the hemisphere and the cylinder were "on a
// horizontal wall". The volume is the hemisphere's 2 pi/3 up to the geometric tolerance: a
// crossing within 1e-9 L (L = 4 m) of the joint is the joint, which moves the volume by at most
// 2 pi r 1e-9 L = 2.6e-8 m^3.
TEST(LiquidRegion, FillsBesideATangentJointAreNotOnAWall) {
    Contour c;
    c.add(EllipticalArc::through({0, 1}, 1, 1, {0, 0}, {1, 1}, true));
    c.add(std::make_shared<LineSegment>(Point{1, 1}, Point{1, 4}));
    c.add(std::make_shared<LineSegment>(Point{1, 4}, Point{0, 4}));
    const auto loop = c.close();
    for (double dh : {-1e-9, 1e-9}) {
        const auto g = clip(loop, 1.0 + dh);
        EXPECT_NEAR(g.volume(), 2 * pi / 3, 2 * pi * 4e-9) << dh;
        EXPECT_NEAR(g.surface_radius(), 1.0, 1e-9) << dh;
    }
}
