// Building a wall from a tanking table: each kind of bad row is left out with its reason, and
// volume increments that disagree with int pi r^2 dz are reported.
#include <gtest/gtest.h>

#include <cmath>

#include "../cli_support.hpp"
#include "verify/tables/table_contour.hpp"
#include "verify/cases/units.hpp"

using namespace slosh;
using namespace slosh::verify;

namespace {
const std::string header = "row,source_line,fluid_volume_ft3,surface_height_in,surface_radius_in,status,note,raw\n";

// A cylinder of radius 100 in: V(h) = pi 100^2 h / 1728 ft^3.
std::string row(int i, double h, double r, const std::string& status = "ok", double v = -1) {
    if (v < 0) v = M_PI * 100 * 100 * h / 1728;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%d,%d,%.4f,%.2f,%.2f,%s,,\n", i, i + 10, v, h, r, status.c_str());
    return buf;
}

TableContour load(const std::string& csv) {
    test::TempFile f(csv, ".csv");
    return contour_from_table(read_csv(f.path), TableColumns{});
}

bool excluded(const TableContour& t, int row, const std::string& needle) {
    for (const auto& e : t.excluded)
        if (e.row == row && e.reason.find(needle) != std::string::npos) return true;
    return false;
}
} // namespace

TEST(TableContour, CleanTableKeepsEveryRowAndPassesThroughThem) {
    std::string csv = header;
    for (int i = 1; i <= 6; ++i) csv += row(i, 10.0 * i, 100.0);
    const auto t = load(csv);
    EXPECT_EQ(t.z.size(), 6u);
    EXPECT_TRUE(t.excluded.empty());
    EXPECT_TRUE(t.volume_mismatch.empty());
    EXPECT_NEAR(t.wall->point(0.5).r, 100 * 0.0254, 1e-12);
}

TEST(TableContour, LeavesOutBadRowsWithReasons) {
    std::string csv = header;
    csv += row(1, 10, 100) + row(2, 20, 100) + row(3, 30, 100, "unreadable") + row(4, 15, 100) +
           row(5, 40, 100) + row(6, 50, 140) + row(7, 60, 100) + row(8, 70, -1) + row(9, 80, 100) +
           "10,20,nan,90.0,100.0,ok,,\n" + row(11, 100, 100);
    const auto t = load(csv);
    EXPECT_TRUE(excluded(t, 3, "unreadable"));
    EXPECT_TRUE(excluded(t, 4, "not above the previous kept row"));
    EXPECT_TRUE(excluded(t, 6, "jumps away from its neighbours"));
    EXPECT_TRUE(excluded(t, 8, "not positive"));
    EXPECT_TRUE(excluded(t, 10, "'nan' is not a finite number"));
    EXPECT_EQ(t.excluded.size(), 5u);
    EXPECT_EQ(t.z.size(), 6u);
    EXPECT_FALSE(t.gaps.empty());
}

TEST(TableContour, ReportsVolumeIncrementsInconsistentWithTheContour) {
    std::string csv = header;
    for (int i = 1; i <= 5; ++i) csv += row(i, 10.0 * i, 100.0, "ok", i == 4 ? 40 * M_PI * 1e4 / 1728 * 1.1 : -1);
    const auto t = load(csv);
    ASSERT_EQ(t.volume_mismatch.size(), 2u); // the increments into and out of row 4
    EXPECT_EQ(t.volume_mismatch[0].row, 4);
}

TEST(TableContour, ErrorsNameFileAndColumn) {
    test::TempFile f("a,b\n1,2\n", ".csv");
    try {
        contour_from_table(read_csv(f.path), TableColumns{});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no column 'surface_height_in'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find(f.path), std::string::npos);
    }
    test::TempFile g("a,b\n1,2,3\n", ".csv");
    EXPECT_THROW(read_csv(g.path), InputError);
}
