#pragma once
// Checks on a command's output paths, made before any work so a refused output costs nothing.
#include <string>
#include <vector>

#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

/// A path and the option (or role) that gave it, for messages.
struct NamedPath {
    std::string option, path;
};

/// Throws OutputError when an output's name holds a control character, when an output would
/// overwrite an input (the same file, also through
/// symbolic or hard links), when two outputs name the same file, or when an output's folder does
/// not exist. Empty paths (option not given) are skipped.
void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

/// A file slosh writes beside an output (the data and script of a plot): throws OutputError when
/// it exists and its first line does not begin with the `marker` slosh writes there, so a user's
/// file of the same name is never replaced.
void check_side_file(const NamedPath& side, const std::string& marker);

/// The files a case reads: the case file and its tables.
std::vector<NamedPath> case_inputs(const TankCase& tank);

} // namespace slosh::verify
