// The commands' progress line as a user sees it: on a terminal (a pseudo-terminal from
// util-linux's `script`) the count goes up to the total with the time left; with -q, or with
// standard error in a file, nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "../cli_support.hpp"

namespace fs = std::filesystem;

namespace {

bool have_script() {
    return std::system("script --version >/dev/null 2>&1") == 0;
}

// What `slosh args` writes to its terminal (standard output and error), run from the source
// folder.
std::string on_a_terminal(const std::string& args) {
    const fs::path out =
        fs::temp_directory_path() / ("slosh_pty_" + std::to_string(::getpid()) + ".txt");
    const std::string cmd = "cd '" + std::string(SLOSH_SOURCE_DIR) + "' && script -qec \"" +
                            SLOSH_BINARY + " " + args + "\" /dev/null > " + out.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const std::string text = slosh::test::slurp(out.string());
    fs::remove(out);
    return text;
}

// The counts of "<what>: N/T <unit>" in order: 1, 2, ..., T, the last line without an
// estimate; returns how many there were.
int expect_counting_up(const std::string& text, const std::string& what, const std::string& unit,
                       int total) {
    const std::regex re("\r" + what + ": (\\d+)/(\\d+) " + unit + "(, about [^\r]* left)?");
    int last = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it) {
        const int n = std::stoi((*it)[1]);
        EXPECT_EQ(n, last + 1) << text;
        EXPECT_EQ(std::stoi((*it)[2]), total);
        EXPECT_EQ((*it)[3].matched, n < total) << (*it)[0];
        last = n;
    }
    EXPECT_EQ(last, total) << text;
    return last;
}

} // namespace

TEST(ProgressDisplay, CountsUpOnATerminalAndIsSilentOtherwise) {
    if (!have_script())
        GTEST_SKIP() << "util-linux script is not installed";
    const fs::path dir =
        fs::temp_directory_path() / ("slosh_progress_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string sweep = "sweep --case cases/cylinder-flat.toml --range '0.4 m:2 m:0.2 m' "
                              "--preset coarse --modes 2 -j 2 -o " +
                              (dir / "s.csv").string();
    expect_counting_up(on_a_terminal(sweep), "sweep", "fills", 9);
    EXPECT_EQ(on_a_terminal(sweep + " -q"), "");
    const auto piped = slosh::test::run_slosh(sweep);
    EXPECT_EQ(piped.status, 0);
    EXPECT_EQ(piped.err, "");

    const std::string profile = "profile --case cases/et-lwt-lo2.toml --profile "
                                "cases/profiles/et-lwt-lo2-illustrative.csv --preset coarse "
                                "--modes 1 -o " +
                                (dir / "p.csv").string();
    const std::string shown = on_a_terminal(profile);
    EXPECT_GE(expect_counting_up(shown, "profile", "times", 21), 21);
    EXPECT_EQ(slosh::test::run_slosh(profile).err.find("profile: 1/"), std::string::npos);
    fs::remove_all(dir);
}
