#pragma once
// Text built in memory for an output file or a message. A std::ostringstream that runs out of
// memory sets badbit and silently drops the rest: the output would be written cut short with a
// success status. This one rethrows the std::bad_alloc, which every command reports as exit 6
// with nothing written.
#include <sstream>

namespace slosh::mesh {

class TextStream : public std::ostringstream {
public:
    TextStream() { exceptions(std::ios::badbit); }
};

} // namespace slosh::mesh
