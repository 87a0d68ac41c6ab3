#pragma once
// Where the tool's own data (cases/, tables/) is: beside an installed binary under
// <prefix>/share/slosh, or in the source tree a build directory sits in.
#include <string>

namespace slosh::verify {

/// The folder of the tool's tank cases: ./cases when the working directory has one (the
/// repository root), else the installed <prefix>/share/slosh/cases next to the running
/// binary, else the cases/ of the source tree the binary was built in. Throws InputError
/// listing the folders tried when none exists.
std::string default_cases_dir();

} // namespace slosh::verify
