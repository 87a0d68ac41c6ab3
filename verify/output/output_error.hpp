#pragma once
#include <stdexcept>

namespace slosh::verify {

/// An output cannot be written, or writing it would destroy something slosh did not write; the
/// message names the path and the option.
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace slosh::verify
