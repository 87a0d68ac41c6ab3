#pragma once
// Runs a program with an argument vector (fork and exec, no shell), for gnuplot.
// Minimal stand-in for the report's process runner (verify/report/run_process.* on another
// branch): arguments are never parsed by a shell, so paths with quotes or spaces are safe.
#include <string>
#include <vector>

namespace slosh::verify {

/// Runs argv[0] (looked up on PATH) with the arguments argv[1..] in `working_dir`, its standard
/// output and error appended to `log_path`; returns its exit status. Throws std::runtime_error
/// naming the program when it cannot be started or ends by a signal.
int run_program(const std::vector<std::string>& argv, const std::string& working_dir,
                const std::string& log_path);

} // namespace slosh::verify
