// Damping-table validation: the rises that mark baffles and the decay between them, pinned to
// values read by hand from the transcribed tables (tables/*-damping.csv), and the rows flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "verify/tables/damping_table_check.hpp"

using namespace slosh::verify;

namespace {
const std::string tables = std::string(SLOSH_SOURCE_DIR) + "/tables/";

std::set<int> rows_of(const DampingTableCheck& c, const std::string& kind) {
    std::set<int> s;
    for (const auto& f : c.findings)
        if (f.kind == kind)
            s.insert(f.row);
    return s;
}
} // namespace

TEST(DampingTableCheck, LwtLh2BaffleRisesAndDecay) {
    const auto c = check_damping_table(tables + "lwt-lh2-damping.csv");
    // Read from the CSV: every rise by more than 0.01 % between readable rows (760 -> 761 in
    // rises by 0.37 %, 710 -> 760 in by only 0.01 %, which is rounding).
    const std::vector<std::pair<double, double>> rises = {
        {105, 151}, {251, 253}, {269, 270}, {322, 324}, {340, 342}, {422, 430},   {499, 515},
        {587, 589}, {760, 761}, {833, 835}, {912, 914}, {914, 930}, {1038, 1040}, {1050, 1052}};
    ASSERT_EQ(c.baffles.size(), rises.size());
    for (std::size_t k = 0; k < rises.size(); ++k) {
        EXPECT_EQ(c.baffles[k].below_in, rises[k].first);
        EXPECT_EQ(c.baffles[k].above_in, rises[k].second);
        EXPECT_EQ(c.baffles[k].height_in, 0.5 * (rises[k].first + rises[k].second));
    }
    // Two rows between the first rises: 6.22 % at 151 in, 0.49 % at 251 in.
    ASSERT_FALSE(c.fits.empty());
    EXPECT_EQ(c.fits[0].rows, 2);
    EXPECT_NEAR(c.fits[0].decay_per_in, std::log(6.22 / 0.49) / 100.0, 1e-12);
    EXPECT_NEAR(c.fits[0].miles_per_in, 4.6 / c.baffles[0].radius_in, 1e-15);
    EXPECT_EQ(rows_of(c, "garbled"), (std::set<int>{4, 5}));
    EXPECT_EQ(c.floor_percent, 0.0);
    // Linear interpolation in height (NSTS 08209 3.3.1.3): halfway between 151 and 251 in.
    EXPECT_NEAR(c.damping_ratio_at(201.0), 0.5 * (6.22 + 0.49) / 100, 1e-15);
}

TEST(DampingTableCheck, FourBaffleLo2FlagsTheGarbledAndOutOfOrderRows) {
    const auto c = check_damping_table(tables + "four-baffle-lo2-damping.csv");
    // Unreadable: rows 2, 24, 25, 28, 34, 39; suspect (out of order): 35, 36. Row 38 (400 in)
    // is readable but below row 37 (420 in).
    EXPECT_EQ(rows_of(c, "garbled"), (std::set<int>{2, 24, 25, 28, 34, 35, 36, 39}));
    EXPECT_EQ(rows_of(c, "non-monotone"), (std::set<int>{38}));
    // The first rise: 1.00 % at 70 in to 4.20 % at 77 in.
    ASSERT_FALSE(c.baffles.empty());
    EXPECT_EQ(c.baffles[0].below_in, 70.0);
    EXPECT_EQ(c.baffles[0].above_in, 77.0);
}

TEST(DampingTableCheck, AllFourTablesPrintTheirBafflesAndDecayConstants) {
    for (const char* name : {"four-baffle-lo2-damping.csv", "lwt-lh2-damping.csv",
                             "three-baffle-lo2-damping.csv", "slwt-lh2-damping.csv"}) {
        const auto c = check_damping_table(tables + name);
        std::printf("%s: %d rows, %d readable, %zu rises, floor %.2f %%\n", name, c.rows, c.kept,
                    c.baffles.size(), c.floor_percent);
        for (const auto& f : c.fits)
            std::printf("  baffle at %7.1f in (R %6.2f in): decay %.5f /in = %.3f x 4.6/R\n",
                        c.baffles[f.baffle].height_in, c.baffles[f.baffle].radius_in,
                        f.decay_per_in, f.decay_per_in / f.miles_per_in);
        EXPECT_GT(c.kept, 0);
        for (const auto& b : c.baffles) {
            EXPECT_LT(b.below_in, b.above_in);
            EXPECT_GT(b.radius_in, 0.0);
        }
    }
    EXPECT_TRUE(is_damping_table(tables + "lwt-lh2-damping.csv"));
    EXPECT_FALSE(is_damping_table(tables + "lwt-lh2-slosh.csv"));
}
