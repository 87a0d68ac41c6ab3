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

namespace {
Contour square(double side) {
    Contour c;
    c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{side, 0}));
    c.add(std::make_shared<LineSegment>(Point{side, 0}, Point{side, side}));
    c.add(std::make_shared<LineSegment>(Point{side, side}, Point{0, side}));
    return c;
}
} // namespace

// Sides of 1e140 m (and 1e145 to 1e153) crashed CGAL's exact arithmetic with SIGFPE, 1e154 m and
// 1e-150 m refined for ever: the accepted range is stated in the message.
TEST(Contour, RefusesTanksOutsideTheAcceptedSizeRange) {
    for (double side : {1e140, 1e145, 1e150, 1e153, 1e154, 1e308, 2e6}) {
        const std::string e = error_of(square(side));
        EXPECT_NE(e.find("outside the accepted range"), std::string::npos) << side << ": " << e;
        EXPECT_NE(e.find("1e+06 m"), std::string::npos) << e;
    }
    for (double side : {1e-150, 1e-7}) {
        const std::string e = error_of(square(side));
        EXPECT_NE(e.find("below the accepted range"), std::string::npos) << side << ": " << e;
        EXPECT_NE(e.find("1e-06 m"), std::string::npos) << e;
    }
    for (double side : {1e-5, 1.0, 1e5})
        EXPECT_EQ(error_of(square(side)), "") << side;
}

// A polyline wall of 1e5 points (the pairwise test took minutes): it closes, and a crossing at
// its far end is still found, as is a touching point.
TEST(Contour, LongPolylinesAreCheckedForCrossings) {
    constexpr int points = 100000;
    auto wall = [](bool crossing) {
        Contour c;
        c.add(std::make_shared<LineSegment>(Point{0, 0}, Point{1, 0}));
        Point prev{1, 0};
        for (int k = 1; k <= points; ++k) {
            const double z = static_cast<double>(k) / points;
            const Point p{1.0 + 0.01 * std::sin(40 * z), z};
            c.add(std::make_shared<LineSegment>(prev, p));
            prev = p;
        }
        if (crossing) { // back down through the wall and the bottom
            c.add(std::make_shared<LineSegment>(prev, Point{0.5, -0.5}));
            c.add(std::make_shared<LineSegment>(Point{0.5, -0.5}, Point{0, 1}));
        } else {
            c.add(std::make_shared<LineSegment>(prev, Point{0, 1}));
        }
        return c;
    };
    EXPECT_EQ(error_of(wall(false)), "");
    EXPECT_NE(error_of(wall(true)).find("crosses or touches itself"), std::string::npos);
}
