#pragma once
// Runs the slosh binary as a user would, capturing exit status, stdout and stderr.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace slosh::test {

struct Run {
    int status;
    std::string out, err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs slosh in the folder `cwd`, after the shell commands `setup` (e.g. "ulimit -v 1000000;").
inline Run run_slosh_in(const std::string& cwd, const std::string& args,
                        const std::string& setup = "") {
    static int counter = 0;
    const auto dir = std::filesystem::temp_directory_path();
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
    const std::string out = (dir / ("slosh_out_" + tag)).string(), err = (dir / ("slosh_err_" + tag)).string();
    const std::string cmd =
        "cd '" + cwd + "' && " + setup + SLOSH_BINARY + " " + args + " >" + out + " 2>" + err;
    const int raw = std::system(cmd.c_str());
    Run r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

inline Run run_slosh(const std::string& args) {
    return run_slosh_in(SLOSH_SOURCE_DIR, args);
}

/// A scratch file with the given content; removed with the object.
struct TempFile {
    std::string path;
    explicit TempFile(const std::string& content, const std::string& suffix = ".toml") {
        static int counter = 0;
        path = (std::filesystem::temp_directory_path() /
                ("slosh_case_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + suffix))
                   .string();
        std::ofstream(path) << content;
    }
    ~TempFile() { std::filesystem::remove(path); }
};

inline int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

} // namespace slosh::test
