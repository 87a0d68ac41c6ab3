#pragma once
// A progress line on standard error for work done item by item ("sweep: 10/116 fills, about
// 1 min 20 s left"), rewritten in place. Items may finish on any thread in any order: the count
// is taken and printed under one lock, so the line only ever counts up.
#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace slosh::verify {

/// "40 s", "3 min 20 s", "2 h 5 min" (seconds rounded up).
std::string duration_text(double seconds);

class ProgressLine {
  public:
    /// Seconds since some fixed start (a steady clock unless a test gives its own).
    using Clock = std::function<double()>;

    /// `what`: the line's prefix ("sweep"); `unit`: the items' name ("fills"). Nothing is
    /// printed when `shown` is false (standard error is no terminal, or -q was given).
    ProgressLine(std::string what, std::string unit, std::size_t total, bool shown,
                 std::FILE* to = stderr, Clock clock = {});

    /// One more item done (any thread): the count printed, with the time left estimated from
    /// the time per item so far; the last item ends the line with the time taken.
    void step();

  private:
    std::string m_what, m_unit;
    std::size_t m_total, m_done = 0, m_width = 0;
    bool m_shown;
    std::FILE* m_to;
    Clock m_clock;
    double m_start;
    std::mutex m_lock;
};

} // namespace slosh::verify
