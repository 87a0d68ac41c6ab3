#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "fem/parallel.hpp"

using slosh::fem::parallel_for;

TEST(ParallelFor, RunsEveryIndexOnce) {
    std::vector<int> hits(1000, 0);
    parallel_for(hits.size(), 2, [&](std::size_t i) { ++hits[i]; });
    for (int h : hits)
        EXPECT_EQ(h, 1);
}

TEST(ParallelFor, RethrowsTheLowestFailingIndexAfterAllFinished) {
    std::vector<int> hits(100, 0);
    try {
        parallel_for(hits.size(), 2, [&](std::size_t i) {
            ++hits[i];
            if (i == 70 || i == 30)
                throw std::runtime_error("task " + std::to_string(i));
        });
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "task 30");
    }
    for (int h : hits)
        EXPECT_EQ(h, 1);
}

// Threads the system refuses (here: no address space left for their stacks) leave the work to
// the threads that did start and the caller: every index still runs once, nothing is thrown.
// In a child process, whose address-space limit is its own.
TEST(ParallelFor, RefusedThreadsLeaveTheWorkToTheCaller) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
#else
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::vector<int> hits(64, 0);
        long pages = 0;
        if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld", &pages) != 1)
                pages = 0;
            std::fclose(f);
        }
        // Room for a few MiB of heap, not for one 8 MiB default thread stack.
        constexpr long margin = 4L << 20;
        const rlimit limit{static_cast<rlim_t>(pages * sysconf(_SC_PAGESIZE) + margin),
                           RLIM_INFINITY};
        if (pages == 0 || setrlimit(RLIMIT_AS, &limit) != 0)
            _exit(3);
        try {
            parallel_for(hits.size(), 8, [&](std::size_t i) { ++hits[i]; });
        } catch (...) {
            _exit(2);
        }
        for (int h : hits)
            if (h != 1)
                _exit(1);
        _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "the child was killed (signal " << WTERMSIG(status) << ")";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: an index ran other than once, 2: parallel_for threw";
#endif
}
