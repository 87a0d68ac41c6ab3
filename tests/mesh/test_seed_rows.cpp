// The seeds' row queries (bucketed chords, graded points by z) against the scans they replace,
// on a random zigzag wall: every vertex a graded corner, thousands within reach of each row.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "mesh/seed_rows.hpp"
#include "zigzag_wall.hpp"

using namespace slosh::mesh;

namespace {
LiquidRegion random_zigzag(std::mt19937& rng, int points) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double dz = 2.0 / points;
    const Contour c =
        slosh::test::zigzag_wall(points, 2.0, [&](long) { return 2.0 * dz * unit(rng); });
    return clip(c.close(), 1.5);
}

std::vector<Segment> segments_of(const LiquidRegion& region) {
    std::vector<Segment> s;
    for (const auto& loop : region.loops)
        for (const auto& piece : loop)
            s.push_back({piece.curve->point(0.0), piece.curve->point(1.0)});
    return s;
}
} // namespace

// Rows at random heights, at the vertices themselves (the half-open crossing test) and outside
// the section: the same crossings, bit for bit.
TEST(MesherSeedRows, BucketedCrossingsEqualTheScan) {
    std::mt19937 rng(7);
    const auto region = random_zigzag(rng, 2000);
    const auto segments = segments_of(region);
    const RowCrossings rows(segments);
    std::uniform_real_distribution<double> z(-0.1, 1.6);
    std::vector<double> heights = {-1.0, 0.0, 1.5, 2.0, 1e300, -1e300};
    for (int k = 0; k < 2000; ++k)
        heights.push_back(z(rng));
    for (const auto& s : segments)
        heights.push_back(s.a.z);
    int crossed = 0;
    for (double h : heights) {
        const auto spans = rows.spans(h);
        ASSERT_EQ(spans, row_spans_by_scan(segments, h)) << h;
        crossed += !spans.empty();
    }
    EXPECT_GT(crossed, 2000);
}

// Random bounds from far below the corners' sizes to above them (discs of the whole reach): the
// same parts, bit for bit, and a bound on graded_radius that never falls below it.
TEST(MesherSeedRows, GradedDiscsByHeightEqualTheScan) {
    std::mt19937 rng(11);
    const auto region = random_zigzag(rng, 2000);
    MeshOptions o;
    o.element_order = 3;
    o.scale = 0.9;
    const SizeField size(region, o);
    std::vector<ContactPoint> graded;
    for (const auto& c : size.contacts())
        if (c.exponent > 0 && c.reach > 0)
            graded.push_back(c);
    ASSERT_GT(graded.size(), 1000u);
    const GradedDiscs discs(graded, size);
    const auto segments = segments_of(region);
    std::uniform_real_distribution<double> z(-0.1, 1.6), log_below(-12.0, -1.0);
    int nonempty = 0, partial = 0;
    for (int k = 0; k < 300; ++k) {
        const double h = z(rng), below = std::exp2(log_below(rng));
        for (const auto& c : graded)
            ASSERT_GE(size.graded_radius_bound(c, below), size.graded_radius(c, below));
        for (const auto& spans :
             {row_spans_by_scan(segments, h), std::vector<Span>{{0.99, 1.0 + 5e-4}}}) {
            const auto parts = discs.parts(spans, h, below);
            ASSERT_EQ(parts, graded_parts_by_scan(spans, graded, size, h, below))
                << h << " " << below;
            nonempty += !parts.empty();
            partial += !parts.empty() && parts != spans;
        }
    }
    EXPECT_GT(nonempty, 100);
    EXPECT_GT(partial, 20);
}
