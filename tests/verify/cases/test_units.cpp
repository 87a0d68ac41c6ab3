#include <gtest/gtest.h>

#include "verify/cases/units.hpp"

using namespace slosh::verify;

TEST(Units, LengthsConvertToMetres) {
    EXPECT_DOUBLE_EQ(parse_length("1 in", "x"), 0.0254);
    EXPECT_DOUBLE_EQ(parse_length("2ft", "x"), 0.6096);
    EXPECT_DOUBLE_EQ(parse_length("12.5 mm", "x"), 0.0125);
    EXPECT_DOUBLE_EQ(parse_length("-3 m", "x"), -3.0);
}

TEST(Units, AccelerationAndDensity) {
    EXPECT_DOUBLE_EQ(parse_acceleration("1 g0", "x"), 9.80665);
    // NSTS 08209 g0 = 32.174 ft/s^2 is the same standard gravity to its printed digits.
    EXPECT_NEAR(parse_acceleration("32.174 ft/s^2", "x"), 9.80665, 1e-4);
    EXPECT_NEAR(parse_density("71.19 lb/ft^3", "x"), 1140.35, 0.01);
    EXPECT_THROW(parse_acceleration("-1 g0", "x"), InputError);
}

TEST(Units, ErrorsNameTheField) {
    try {
        parse_length("3 leagues", "--fill");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--fill"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("leagues"), std::string::npos);
    }
    EXPECT_THROW(parse_length("inf m", "x"), InputError);
    EXPECT_THROW(parse_number("1.5x", "x"), InputError);
}
