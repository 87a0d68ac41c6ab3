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

// Whole fields, strictly: a number followed by anything but blanks is not a number.
TEST(Units, NumbersAreReadAsWholeFields) {
    double v = 0;
    EXPECT_EQ(read_number("4.67", v), NumberStatus::ok);
    EXPECT_EQ(v, 4.67);
    EXPECT_EQ(read_number(" +4.67\t", v), NumberStatus::ok);
    EXPECT_EQ(v, 4.67);
    for (const char* bad : {"4.67abc", "4,67", "\"4.67\"", "", " ", "0x10", "+-1", "1 2"})
        EXPECT_EQ(read_number(bad, v), NumberStatus::not_a_number) << bad;
    for (const char* bad : {"inf", "-inf", "nan"})
        EXPECT_EQ(read_number(bad, v), NumberStatus::not_finite) << bad;
    for (const char* bad : {"1e400", "-1e400", "1e-400"})
        EXPECT_EQ(read_number(bad, v), NumberStatus::out_of_range) << bad;
}

// 1e-320 is a denormal double: it is a number (it was "does not start with a number").
TEST(Units, DenormalsAreNumbersAndOverflowSaysOutOfRange) {
    EXPECT_GT(parse_length("1e-320 m", "--fill"), 0.0);
    EXPECT_LT(parse_length("1e-320 m", "--fill"), 1e-319);
    try {
        parse_length("1e400 m", "--fill");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'1e400 m' is out of range"), std::string::npos)
            << e.what();
    }
}
