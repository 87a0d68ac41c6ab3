#include "verify/output/progress_line.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace slosh::verify {

namespace {

constexpr double minute = 60, hour = 3600;

double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

std::string duration_text(double seconds) {
    const long s = std::lround(std::ceil(std::max(seconds, 0.0)));
    if (s < minute)
        return std::to_string(s) + " s";
    if (s < hour) {
        const long m = s / 60, r = s % 60;
        return std::to_string(m) + " min" + (r ? " " + std::to_string(r) + " s" : "");
    }
    const long h = s / 3600, m = (s % 3600) / 60;
    return std::to_string(h) + " h" + (m ? " " + std::to_string(m) + " min" : "");
}

ProgressLine::ProgressLine(std::string what, std::string unit, std::size_t total, bool shown,
                           std::FILE* to, Clock clock)
    : m_what(std::move(what)), m_unit(std::move(unit)), m_total(total), m_shown(shown), m_to(to),
      m_clock(clock ? std::move(clock) : Clock(steady_seconds)), m_start(m_clock()) {}

void ProgressLine::step() {
    if (!m_shown)
        return;
    const std::lock_guard<std::mutex> lock(m_lock);
    if (m_done == m_total)
        return; // a step beyond the total prints nothing: the line has ended
    ++m_done;
    const double elapsed = m_clock() - m_start;
    std::string line =
        m_what + ": " + std::to_string(m_done) + "/" + std::to_string(m_total) + " " + m_unit;
    if (m_done < m_total)
        line += ", about " +
                duration_text(elapsed / static_cast<double>(m_done) *
                              static_cast<double>(m_total - m_done)) +
                " left";
    else
        line += " in " + duration_text(elapsed);
    // A shorter line than the last one blanks the rest of it.
    const std::size_t width = line.size();
    if (line.size() < m_width)
        line.append(m_width - line.size(), ' ');
    m_width = width;
    std::fputs(("\r" + line + (m_done == m_total ? "\n" : "")).c_str(), m_to);
    std::fflush(m_to);
}

} // namespace slosh::verify
