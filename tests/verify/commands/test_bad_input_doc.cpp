// docs/bad-input.md is generated from real runs; it must match what the tool says now.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "../cli_support.hpp"

TEST(BadInputDoc, IsCurrent) {
    // Per process: two suites (a sanitizer build beside the plain one) may run it at once.
    const std::string out = (std::filesystem::temp_directory_path() /
                             ("slosh_bad_input_" + std::to_string(::getpid()) + ".md"))
                                .string();
    const std::string cmd = std::string("cd ") + SLOSH_SOURCE_DIR + " && bash tools/bad_input_table.sh " + SLOSH_BINARY +
                            " " + out + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string fresh = slosh::test::slurp(out);
    std::filesystem::remove(out);
    EXPECT_EQ(fresh, slosh::test::slurp(std::string(SLOSH_SOURCE_DIR) + "/docs/bad-input.md"))
        << "regenerate with tools/bad_input_table.sh";
    // and every class failed cleanly
    EXPECT_EQ(fresh.find("| 0 |"), std::string::npos);
}
