// Programs run with an argument vector: shell syntax in an argument stays literal text.
#include <gtest/gtest.h>

#include <csignal>
#include <pthread.h>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "verify/output/run_process.hpp"

namespace fs = std::filesystem;
using slosh::verify::run_process;

TEST(RunProcess, ShellSyntaxInArgumentsStaysLiteral) {
    const slosh::test::ScratchDir dir("run_process");
    const std::string quoted = "x';touch PWNED;'", substituted = "$(touch PWNED2)";
    const auto st = run_process({"touch", quoted, substituted}, dir.path);
    ASSERT_TRUE(st.succeeded());
    EXPECT_TRUE(fs::exists(dir.path / quoted));
    EXPECT_TRUE(fs::exists(dir.path / substituted));
    EXPECT_FALSE(fs::exists(dir.path / "PWNED"));
    EXPECT_FALSE(fs::exists(dir.path / "PWNED2"));
}

TEST(RunProcess, ReportsMissingProgramsExitStatusAndOutput) {
    const slosh::test::ScratchDir dir("run_process");
    EXPECT_FALSE(run_process({"slosh-no-such-program"}, dir.path).started);
    const auto failed = run_process({"false"}, dir.path);
    EXPECT_TRUE(failed.started);
    EXPECT_EQ(failed.exit_code, 1);
    EXPECT_FALSE(failed.succeeded());
    const auto log = dir.path / "log";
    ASSERT_TRUE(run_process({"pwd"}, dir.path, log).succeeded());
    EXPECT_EQ(fs::path(slosh::test::slurp(log.string())
                           .substr(0, slosh::test::slurp(log.string()).size() - 1)),
              fs::canonical(dir.path));
}

// slosh blocks the termination signals for its watcher thread; the child must not inherit that.
TEST(RunProcess, ChildHasNoBlockedSignals) {
    const slosh::test::ScratchDir dir("run_process");
    sigset_t set, old;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &old);
    const auto log = dir.path / "status";
    const auto st = run_process({"grep", "SigBlk", "/proc/self/status"}, dir.path, log);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    ASSERT_TRUE(st.succeeded());
    EXPECT_NE(slosh::test::slurp(log.string()).find("0000000000000000"), std::string::npos)
        << slosh::test::slurp(log.string());
}
