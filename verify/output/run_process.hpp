#pragma once
// Runs a program with an argument vector: no shell ever sees a user string.
#include <filesystem>
#include <string>
#include <vector>

namespace slosh::verify {

struct ProcessStatus {
    bool started = false; // false: the program was not found or could not be run
    int exit_code = -1;   // when it exited normally
    int signal = 0;       // when a signal ended it
    bool succeeded() const { return started && signal == 0 && exit_code == 0; }
};

/// Runs `argv[0]` (searched on PATH) with the arguments `argv` in the folder `cwd`, its standard
/// output and error going to the file `log`, and waits for it. Signals blocked or caught in this
/// process are reset to their defaults in the child.
ProcessStatus run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::filesystem::path& log = "/dev/null");

} // namespace slosh::verify
