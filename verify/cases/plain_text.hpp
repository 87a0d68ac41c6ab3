#pragma once
// Names and texts read from input files are one printable line: a control character (a line
// break above all) would end a line of a gnuplot script, a CSV record or a NASTRAN card where
// the name is written out.
#include <cstddef>
#include <string>
#include <string_view>

namespace slosh::verify {

/// The first control character of `s` (C0, DEL, or a UTF-8 encoded C1 character U+0080..U+009F),
/// or npos.
std::size_t find_control_character(std::string_view s);

/// `s` when it holds no control character; throws InputError "<where>: <what> holds a control
/// character (...)" otherwise.
std::string plain_text(std::string s, const std::string& where, const std::string& what);

} // namespace slosh::verify
