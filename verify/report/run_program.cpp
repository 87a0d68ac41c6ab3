#include "verify/report/run_program.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace slosh::verify {

namespace {
// The child's exit status when exec itself fails (as a shell reports "command not found").
constexpr int exec_failed = 127;
} // namespace

int run_program(const std::vector<std::string>& argv, const std::string& working_dir,
                const std::string& log_path) {
    if (argv.empty())
        throw std::runtime_error("run_program: no program");
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log < 0)
        throw std::runtime_error(log_path + ": " + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(log);
        throw std::runtime_error(argv[0] + ": cannot fork: " + std::strerror(errno));
    }
    if (pid == 0) {
        // Child: only async-signal-safe calls until exec.
        if (::chdir(working_dir.c_str()) != 0 || ::dup2(log, STDOUT_FILENO) < 0 ||
            ::dup2(log, STDERR_FILENO) < 0)
            ::_exit(exec_failed);
        const int null = ::open("/dev/null", O_RDONLY);
        if (null >= 0)
            ::dup2(null, STDIN_FILENO);
        ::execvp(args[0], args.data());
        ::_exit(exec_failed);
    }
    ::close(log);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            throw std::runtime_error(argv[0] + ": waitpid: " + std::strerror(errno));
    if (WIFSIGNALED(status))
        throw std::runtime_error(argv[0] + ": ended by signal " + std::to_string(WTERMSIG(status)));
    const int code = WEXITSTATUS(status);
    if (code == exec_failed)
        throw std::runtime_error(argv[0] + ": could not be run (not installed?), see " + log_path);
    return code;
}

} // namespace slosh::verify
