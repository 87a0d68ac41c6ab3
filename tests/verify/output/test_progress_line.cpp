// The progress line: under threads the count only goes up (it went "10/116" then "9/116"), the
// time left follows the time per item so far, and nothing is printed when it is not shown.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "verify/output/progress_line.hpp"

using slosh::verify::duration_text;
using slosh::verify::ProgressLine;

namespace {

// Everything written to a temporary file.
std::string contents(std::FILE* f) {
    std::rewind(f);
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;)
        s += static_cast<char>(c);
    return s;
}

} // namespace

TEST(ProgressLine, CountsUpUnderThreads) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    constexpr int threads = 8, each = 50, total = threads * each;
    {
        ProgressLine p("sweep", "fills", total, true, f);
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back([&p] {
                for (int k = 0; k < each; ++k)
                    p.step();
            });
        for (auto& t : pool)
            t.join();
        p.step(); // one beyond the total: the line has ended, nothing more
    }
    const std::string out = contents(f);
    std::fclose(f);
    const std::regex count_re(R"(\rsweep: (\d+)/(\d+) fills)");
    int last = 0, lines = 0;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), count_re);
         it != std::sregex_iterator(); ++it, ++lines) {
        const int n = std::stoi((*it)[1]);
        EXPECT_EQ(n, last + 1) << "after " << last;
        EXPECT_EQ(std::stoi((*it)[2]), total);
        last = n;
    }
    EXPECT_EQ(lines, total);
    EXPECT_EQ(out.back(), '\n'); // the last item ends the line
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
}

TEST(ProgressLine, EstimatesTheTimeLeftFromTheTimePerItem) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    double now = 100; // seconds of the test's clock
    ProgressLine p("report", "fills", 5, true, f, [&now] { return now; });
    now = 110; // one of five in 10 s: four more take 40 s
    p.step();
    EXPECT_NE(contents(f).find("\rreport: 1/5 fills, about 40 s left"), std::string::npos)
        << contents(f);
    now = 400; // four in 300 s: the last takes 75 s
    p.step(), p.step(), p.step();
    EXPECT_NE(contents(f).find("4/5 fills, about 1 min 15 s left"), std::string::npos)
        << contents(f);
    now = 500;
    p.step();
    const std::string out = contents(f);
    std::fclose(f);
    // The last line says how long it took, and blanks what the longer line before left.
    const std::string last = out.substr(out.rfind('\r'));
    EXPECT_EQ(last.substr(0, last.find_last_not_of(" \n") + 1),
              "\rreport: 5/5 fills in 6 min 40 s");
    EXPECT_GE(last.size(), std::string("\rreport: 4/5 fills, about 1 min 15 s left").size());
}

TEST(ProgressLine, SilentWhenNotShown) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    ProgressLine p("sweep", "fills", 3, false, f);
    p.step(), p.step(), p.step();
    EXPECT_EQ(contents(f), "");
    std::fclose(f);
}

TEST(ProgressLine, DurationText) {
    EXPECT_EQ(duration_text(0), "0 s");
    EXPECT_EQ(duration_text(0.2), "1 s"); // rounded up: never "0 s left" while work remains
    EXPECT_EQ(duration_text(59.5), "1 min");
    EXPECT_EQ(duration_text(61), "1 min 1 s");
    EXPECT_EQ(duration_text(120), "2 min");
    EXPECT_EQ(duration_text(3600 + 5 * 60 + 7), "1 h 5 min");
}
