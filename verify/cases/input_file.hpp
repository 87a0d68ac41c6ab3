#pragma once
// Whole-file reading of the tool's inputs (case, contour and table files) with the guards every
// input needs: a regular file only, a stated size limit, a UTF-8 byte-order mark skipped.
#include <cstddef>
#include <string>

namespace slosh::verify {

/// Largest case, contour or table file accepted, in bytes (the largest shipped table is about
/// 30 kB; a contour of 1e5 points is about 2 MB).
inline constexpr std::size_t max_input_file_bytes = std::size_t{16} << 20;

/// The file's text without a leading UTF-8 byte-order mark. Throws InputError naming the path
/// for a missing, unreadable or non-regular file (a directory, a device, a FIFO) and for one
/// larger than `max_bytes`.
std::string read_input_file(const std::string& path, std::size_t max_bytes = max_input_file_bytes);

} // namespace slosh::verify
