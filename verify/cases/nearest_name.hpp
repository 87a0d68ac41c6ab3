#pragma once
// The known name closest to a misspelt one, for "did you mean" hints in messages.
#include <string>
#include <vector>

namespace slosh::verify {

/// Levenshtein distance: the fewest single-character insertions, deletions and substitutions
/// turning `a` into `b`.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The entry of `names` nearest to `word` by edit distance (the first on a tie); empty when
/// `names` is empty.
std::string nearest_name(const std::string& word, const std::vector<std::string>& names);

} // namespace slosh::verify
