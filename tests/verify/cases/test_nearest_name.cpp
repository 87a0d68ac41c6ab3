// Edit distance and the nearest known name, against distances counted by hand.
#include <gtest/gtest.h>

#include "verify/cases/nearest_name.hpp"

using namespace slosh::verify;

TEST(NearestName, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u); // k->s, e->i, +g
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("abc", ""), 3u);
    EXPECT_EQ(edit_distance("densty", "density"), 1u);
    EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(NearestName, PicksTheClosestKnownName) {
    const std::vector<std::string> keys = {"name", "description", "length_unit",
                                           "axial_acceleration", "table"};
    EXPECT_EQ(nearest_name("axial_acceleraton", keys), "axial_acceleration");
    EXPECT_EQ(nearest_name("lenght_unit", keys), "length_unit");
    EXPECT_EQ(nearest_name("tabel", keys), "table");
    EXPECT_EQ(nearest_name("x", {}), "");
}
