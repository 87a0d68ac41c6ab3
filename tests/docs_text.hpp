#pragma once
// The user guide's text as a test reads its claims: whitespace folded (a claim may wrap across
// lines), numbers formatted as the guide writes them. A test that measures a number the guide
// states formats it here and looks for the sentence, so a changed digit in either fails it.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>

namespace slosh::test {

// A file with every run of spaces and line breaks folded into one space.
inline std::string folded(const std::string& path) {
    std::ifstream in(path);
    std::string out, word;
    while (in >> word)
        out += (out.empty() ? "" : " ") + word;
    return out;
}

// printf's text, with the exponent written as the guide writes it: 7.5e6, 3e-5.
inline std::string guide_number(const char* f, double x) {
    char b[64];
    std::snprintf(b, sizeof b, f, x);
    std::string t = b;
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"e+0", "e"}, {"e+", "e"}, {"e-0", "e-"}})
        if (const auto at = t.find(from); at != std::string::npos)
            t.replace(at, from.size(), to);
    return t;
}

inline void expect_in_guide(const std::string& claim) {
    static const std::string guide = folded(std::string(SLOSH_SOURCE_DIR) + "/docs/user-guide.md");
    EXPECT_NE(guide.find(claim), std::string::npos)
        << "docs/user-guide.md does not state what the run gives: '" << claim << "'";
}

} // namespace slosh::test
