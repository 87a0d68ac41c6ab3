#include <gtest/gtest.h>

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
