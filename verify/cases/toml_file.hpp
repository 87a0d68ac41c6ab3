#pragma once
// TOML input files (case files, table metadata) read through the input guards: size limit,
// regular file only, and a nesting limit checked before toml++ sees the text (its parser
// recurses once per level of a dotted key and overflows the stack on a 50,000-level header).
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace slosh::verify {

/// Deepest dotted key or table header accepted; case files use at most two levels.
inline constexpr int max_toml_key_depth = 32;

/// Parses the file; throws InputError "path:line: problem" for unreadable, oversized or too
/// deeply nested input and for TOML syntax errors.
toml::table parse_toml_file(const std::string& path);

/// Throws InputError "path:line: unknown key 'k' in <what> (did you mean '<nearest>'?)" for the
/// first key of `t` that is not in `known`: a misspelled key is never silently ignored.
void check_keys(const toml::table& t, const std::vector<std::string>& known,
                const std::string& path, const std::string& what);

} // namespace slosh::verify
