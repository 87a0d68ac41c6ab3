#pragma once
#include <string>

namespace slosh::verify {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees a half-written file; throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

} // namespace slosh::verify
