#pragma once
// Temporary files and folders (staged outputs) are not results: their owner removes them on any
// failure, and a watcher thread removes them when SIGINT, SIGTERM or SIGHUP ends the process.
#include <filesystem>

namespace slosh::verify {

/// Blocks SIGINT, SIGTERM and SIGHUP in every thread and starts a thread that, when one arrives,
/// removes the registered temporaries and then ends the process by that signal. Call once from
/// main before any other thread starts. Signals ignored at start (nohup, background jobs) stay
/// ignored.
void remove_temporaries_on_signals();

/// A registered temporary file or folder, removed (recursively) with the object unless released.
class TemporaryPath {
  public:
    explicit TemporaryPath(std::filesystem::path path);
    ~TemporaryPath();
    TemporaryPath(const TemporaryPath&) = delete;
    TemporaryPath& operator=(const TemporaryPath&) = delete;

    const std::filesystem::path& path() const { return m_path; }
    /// The path became a result (renamed into place): forget it without removing anything.
    void release();

  private:
    std::filesystem::path m_path;
    bool m_released = false;
};

} // namespace slosh::verify
