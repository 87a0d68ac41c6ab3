// Found while testing issue 12's out-of-memory paths: under `ulimit -v` gnuplot cannot start its
// threads, and the report failed with exit 1 and gnuplot's several lines of log as the message.
// A figure gnuplot cannot draw is an output that cannot be written: exit 5, one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../cli_support.hpp"
#include "report_support.hpp"
#include "verify/commands/exit_codes.hpp"

namespace fs = std::filesystem;
namespace code = slosh::verify::exit_code;

TEST(ReportGnuplot, AFailingGnuplotIsOneLineAndLeavesNothing) {
    const slosh::test::ScratchDir dir("gnuplot");
    const slosh::test::Sentinel sentinel(dir.path / "sentinel.txt", "keep\n");
    // A gnuplot that starts (--version) but fails to draw as the real one did under the memory
    // limit: a blank line, then two.
    fs::create_directory(dir.path / "bin");
    const fs::path fake = dir.path / "bin" / "gnuplot";
    std::ofstream(fake) << "#!/bin/sh\n[ \"$1\" = --version ] && exit 0\necho >&2\necho 'creating "
                           "thread: Resource temporarily "
                           "unavailable' >&2\necho 'second line' >&2\nexit 1\n";
    fs::permissions(fake, fs::perms::owner_all);
    const auto r =
        slosh::test::run_slosh_in(dir.str(),
                                  "report --case " + std::string(SLOSH_SOURCE_DIR) +
                                      "/cases/cone-45.toml --preset coarse "
                                      "-q -o report",
                                  "PATH='" + (dir.path / "bin").string() + "':\"$PATH\"; ");
    EXPECT_EQ(r.status, code::output) << r.err;
    EXPECT_EQ(slosh::test::lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("gnuplot could not draw figures/"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Resource temporarily unavailable"), std::string::npos) << r.err;
    EXPECT_TRUE(sentinel.unchanged());
    EXPECT_EQ(dir.listing(), "bin\nsentinel.txt\n"); // no report, no temporary folder
}
