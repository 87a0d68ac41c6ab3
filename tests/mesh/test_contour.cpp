#include <gtest/gtest.h>

#include <cmath>

#include "../support.hpp"
#include "mesh/contour.hpp"

using namespace slosh::mesh;

namespace {
std::string error_of(const Contour& c) {
    try {
        c.close();
    } catch (const ContourError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(Contour, ClosesAnOpenChainWithLidsAndAxis) {
    Contour c; // starts off the axis (an outlet) and ends off the axis
    c.add(std::make_shared<LineSegment>(Point{0.2, 0}, Point{1, 0.5}));
    c.add(std::make_shared<LineSegment>(Point{1, 0.5}, Point{1, 2}));
    c.add(std::make_shared<LineSegment>(Point{1, 2}, Point{0.3, 2.5}));
    const auto loop = c.close();
    ASSERT_EQ(loop.curves.size(), 6u); // lid, 3 walls, top lid, axis
    int axis = 0;
    for (const auto& lc : loop.curves) axis += lc.tag == BoundaryTag::axis;
    EXPECT_EQ(axis, 1);
    // Consecutive curves join.
    for (std::size_t i = 0; i < loop.curves.size(); ++i) {
        const auto& a = loop.curves[i].curve;
        const auto& b = loop.curves[(i + 1) % loop.curves.size()].curve;
        EXPECT_LT(distance(a->end(), b->start()), 1e-14);
    }
}

TEST(Contour, ReversesAClockwiseContour) {
    Contour c; // top to bottom: clockwise once closed along the axis
    c.add(std::make_shared<LineSegment>(Point{0, 1}, Point{1, 1}));
    c.add(std::make_shared<LineSegment>(Point{1, 1}, Point{1, 0}));
    c.add(std::make_shared<LineSegment>(Point{1, 0}, Point{0, 0}));
    const auto loop = c.close();
    double area2 = 0;
    for (const auto& lc : loop.curves) {
        const Point a = lc.curve->start(), b = lc.curve->end();
        area2 += a.r * b.z - a.z * b.r;
    }
    EXPECT_NEAR(area2, 2.0, 1e-14);
}

TEST(Contour, ReportsEmptyContour) { EXPECT_NE(error_of(Contour{}).find("no segments"), std::string::npos); }

TEST(Contour, ReportsGapsNamingTheSegments) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{1, 0}));
    c.add(std::make_shared<LineSegment>(Point{1, 0.1}, Point{1, 1}));
    const std::string e = error_of(c);
    EXPECT_NE(e.find("gap between segment 1"), std::string::npos) << e;
    EXPECT_NE(e.find("segment 2"), std::string::npos) << e;
}

TEST(Contour, ReportsNegativeRadius) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{-1, 0.5}));
    c.add(std::make_shared<LineSegment>(Point{-1, 0.5}, Point{0, 1}));
    EXPECT_NE(error_of(c).find("negative radius"), std::string::npos);
}

TEST(Contour, ReportsNonFiniteCoordinates) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{NAN, 1}));
    EXPECT_NE(error_of(c).find("non-finite"), std::string::npos);
}

TEST(Contour, ReportsSelfCrossing) {
    Contour c; // a bow tie: the wall crosses itself
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{1, 0}));
    c.add(std::make_shared<LineSegment>(Point{1, 0}, Point{0.2, 1}));
    c.add(std::make_shared<LineSegment>(Point{0.2, 1}, Point{1, 1.2}));
    c.add(std::make_shared<LineSegment>(Point{1, 1.2}, Point{0.5, -0.5}));
    c.add(std::make_shared<LineSegment>(Point{0.5, -0.5}, Point{0, 2}));
    EXPECT_NE(error_of(c).find("crosses"), std::string::npos) << error_of(c);
}

// Found by fuzz_contour_mesh (fuzz/regressions/contour_mesh-timeout-1): a wall running down the
// axis overlaps the closing axis segment; CGAL's refinement never ended on the sliver.
TEST(Contour, ReportsAWallLyingOnTheAxis) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0.7}, Point{0.5, 3.4}));
    c.add(std::make_shared<LineSegment>(Point{0.5, 3.4}, Point{0, 3.4}));
    c.add(std::make_shared<LineSegment>(Point{0, 3.4}, Point{0, -0.1}));
    c.add(std::make_shared<LineSegment>(Point{0, -0.1}, Point{1.3, 0.7}));
    c.add(std::make_shared<LineSegment>(Point{1.3, 0.7}, Point{0, -0.2}));
    EXPECT_NE(error_of(c).find("touches itself"), std::string::npos) << error_of(c);
}

TEST(Contour, ReportsZeroLengthSegment) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{1, 0}));
    c.add(std::make_shared<LineSegment>(Point{1, 0}, Point{1, 0}));
    c.add(std::make_shared<LineSegment>(Point{1, 0}, Point{0, 1}));
    EXPECT_NE(error_of(c).find("zero length"), std::string::npos);
}

TEST(Contour, AcceptsAClosedToroidalContour) {
    const auto loop = slosh::test::torus_loop(2.0, 0.5);
    for (const auto& lc : loop.curves) EXPECT_EQ(lc.tag, BoundaryTag::wall);
    EXPECT_NEAR(loop.r_max, 2.5, 1e-12);
}
