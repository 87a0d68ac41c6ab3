#pragma once
// A number as printf writes it with a given format, for tables and messages; "-0" never
// appears (x + 0.0 turns a negative zero positive).
#include <cstdio>
#include <string>

namespace slosh::verify {

inline std::string fixed(double x, const char* format) {
    char b[64];
    std::snprintf(b, sizeof b, format, x + 0.0);
    return b;
}

} // namespace slosh::verify
