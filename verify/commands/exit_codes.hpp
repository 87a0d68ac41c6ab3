#pragma once
// The exit status of slosh, one per class of failure (docs/user-guide.md, "Exit status").
namespace slosh::verify::exit_code {

constexpr int success = 0;
/// An unexpected failure: a bug in slosh (the message says what failed).
constexpr int internal = 1;
/// Bad input: a file, field, option, unit or geometry.
constexpr int input = 2;
constexpr int mesh = 3;
/// No convergence, factorization failed, too few unknowns.
constexpr int numerical = 4;
/// An output cannot be written: its folder is missing, it would overwrite an input or a folder
/// slosh did not write, the disk is full, or standard output failed.
constexpr int output = 5;
/// The system refused a resource slosh needs: memory (std::bad_alloc, CHOLMOD out of memory) or a
/// worker thread.
constexpr int resources = 6;

} // namespace slosh::verify::exit_code
