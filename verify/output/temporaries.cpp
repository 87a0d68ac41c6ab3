#include "verify/output/temporaries.hpp"

#include <csignal>
#include <mutex>
#include <pthread.h>
#include <system_error>
#include <thread>
#include <vector>

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

constexpr int fatal_signals[] = {SIGINT, SIGTERM, SIGHUP};
// Workers may still be writing into a staged folder while it is removed.
constexpr int removal_attempts = 3;

std::mutex& registry_mutex() {
    static std::mutex m;
    return m;
}

std::vector<fs::path>& registry() {
    static std::vector<fs::path> r;
    return r;
}

void remove_path(const fs::path& p) {
    std::error_code ec;
    for (int k = 0;
         k < removal_attempts && fs::symlink_status(p, ec).type() != fs::file_type::not_found; ++k)
        fs::remove_all(p, ec);
}

sigset_t fatal_set() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : fatal_signals)
        sigaddset(&set, s);
    return set;
}

} // namespace

void remove_temporaries_on_signals() {
    // A thread waiting in sigwait runs ordinary code, so the removal need not be async-signal-safe.
    const sigset_t set = fatal_set();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    try {
        std::thread([set] {
            int sig = 0;
            if (sigwait(&set, &sig) != 0)
                return;
            {
                std::lock_guard<std::mutex> lock(registry_mutex());
                for (const auto& p : registry())
                    remove_path(p);
                registry().clear();
            }
            std::signal(sig, SIG_DFL);
            pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
            std::raise(sig);
        }).detach();
    } catch (const std::system_error&) {
        // No watcher: the signals keep their default action (temporaries may then remain).
        pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    }
}

TemporaryPath::TemporaryPath(fs::path path) : m_path(std::move(path)) {
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry().push_back(m_path);
}

TemporaryPath::~TemporaryPath() {
    if (!m_released)
        remove_path(m_path);
    release();
}

void TemporaryPath::release() {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto& r = registry();
    for (auto it = r.begin(); it != r.end(); ++it)
        if (*it == m_path) {
            r.erase(it);
            break;
        }
    m_released = true;
}

} // namespace slosh::verify
