#include "verify/cases/nearest_name.hpp"

#include <algorithm>
#include <numeric>

namespace slosh::verify {

// Wagner and Fischer, "The string-to-string correction problem", J. ACM 21 (1974): dynamic
// programming over prefixes, one row of the table kept.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
    std::string best;
    std::size_t best_distance = 0;
    for (const auto& n : names) {
        const std::size_t d = edit_distance(word, n);
        if (best.empty() || d < best_distance)
            best = n, best_distance = d;
    }
    return best;
}

} // namespace slosh::verify
