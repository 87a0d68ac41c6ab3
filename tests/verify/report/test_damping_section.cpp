// The report's damping section on the LWT LO2 case: the damping table beside the tool's baffle
// damping, with every baffle the table implies listed and labelled as inferred.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <sstream>

#include "verify/cases/tank_case.hpp"
#include "verify/report/damping_section.hpp"
#include "verify/tables/damping_table_check.hpp"

using namespace slosh;

namespace {
int count(const std::string& s, const std::string& needle) {
    int n = 0;
    for (auto p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1))
        ++n;
    return n;
}
// Lines of s that start with `prefix` followed by a digit.
int numbered_lines(const std::string& s, const std::string& prefix) {
    int n = 0;
    std::istringstream in(s);
    for (std::string line; std::getline(in, line);)
        n += line.rfind(prefix, 0) == 0 && line.size() > prefix.size() &&
             std::isdigit(static_cast<unsigned char>(line[prefix.size()]));
    return n;
}
} // namespace

TEST(DampingSection, LwtLo2ShowsTheTableBesideTheToolWithInferredBaffles) {
    const auto tank = verify::load_case(std::string(SLOSH_SOURCE_DIR) + "/cases/et-lwt-lo2.toml");
    ASSERT_FALSE(tank.damping_table.empty());
    const auto check = verify::check_damping_table(std::string(SLOSH_SOURCE_DIR) +
                                                   "/tables/four-baffle-lo2-damping.csv");
    const auto s = verify::damping_section(tank, fem::preset("coarse"));
    // One row per inferred baffle, labelled so, in both documents.
    EXPECT_EQ(count(s.html, "<tr><td>inferred "), static_cast<int>(check.baffles.size()));
    EXPECT_EQ(numbered_lines(s.markdown, "| inferred "), static_cast<int>(check.baffles.size()));
    // Every readable row is either compared or listed as not computed, with its reason.
    const int compared = numbered_lines(s.markdown, "| ");
    const int skipped = count(s.html, " in: ");
    EXPECT_EQ(compared + skipped, check.kept) << s.markdown;
    std::printf("%s", s.markdown.c_str());
    // A case without a damping table has no section.
    auto plain = tank;
    plain.damping_table.clear();
    EXPECT_TRUE(verify::damping_section(plain, fem::preset("coarse")).html.empty());
}
