#include "verify/output/run_process.hpp"

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace slosh::verify {

namespace {

constexpr mode_t log_mode = 0644;

// posix_spawn attributes and file actions, released on every path out.
struct SpawnSetup {
    posix_spawnattr_t attr{};
    posix_spawn_file_actions_t actions{};
    SpawnSetup() {
        posix_spawnattr_init(&attr);
        posix_spawn_file_actions_init(&actions);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attr);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
};

} // namespace

ProcessStatus run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::filesystem::path& log) {
    if (argv.empty())
        throw std::invalid_argument("run_process: empty argument vector");
    SpawnSetup s;
    // The child must not inherit the blocked termination signals of the watcher thread
    // (verify/output/temporaries.hpp): Ctrl-C has to reach it.
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE})
        sigaddset(&defaults, sig);
    posix_spawnattr_setsigmask(&s.attr, &none);
    posix_spawnattr_setsigdefault(&s.attr, &defaults);
    posix_spawnattr_setflags(&s.attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    posix_spawn_file_actions_addchdir_np(&s.actions, cwd.c_str());
    posix_spawn_file_actions_addopen(&s.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&s.actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, log_mode);
    posix_spawn_file_actions_adddup2(&s.actions, STDOUT_FILENO, STDERR_FILENO);

    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    ProcessStatus st;
    if (posix_spawnp(&pid, args[0], &s.actions, &s.attr, args.data(), environ) != 0)
        return st;
    int raw = 0;
    while (waitpid(pid, &raw, 0) < 0)
        if (errno != EINTR)
            return st;
    // glibc's posix_spawnp reports a failed chdir, open or exec in the child as its own error,
    // so a child that ran was started.
    st.started = true;
    if (WIFEXITED(raw))
        st.exit_code = WEXITSTATUS(raw);
    else if (WIFSIGNALED(raw))
        st.signal = WTERMSIG(raw);
    return st;
}

} // namespace slosh::verify
