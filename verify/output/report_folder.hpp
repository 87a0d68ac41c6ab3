#pragma once
// The folder a report goes to. slosh never deletes what it did not write: it fills a new or
// empty folder, replaces a folder only when it holds nothing but a previous slosh report (its
// marker file lists every file of it), and with --force writes the report's files into any
// other folder, touching nothing else there. It never writes through a symbolic link: a folder
// holding a link to a folder is refused (the link could lead out of it), and a marker naming
// anything outside the folder (an absolute path, "..") makes the folder not a slosh report.
#include <filesystem>
#include <memory>
#include <string>

#include "verify/output/temporaries.hpp"

namespace slosh::verify {

/// The marker a report folder carries: "slosh report" then every file of the report, one per line.
inline constexpr const char* report_marker = ".slosh-report";

class ReportFolder {
  public:
    /// Decides, before any work, how the report will reach `dir`; throws OutputError when `dir` is
    /// not a folder, holds a symbolic link to a folder (or to nothing), or (without `force`) is a
    /// non-empty folder that is not a previous slosh report; messages name the folder after the
    /// `option` that gave it.
    ReportFolder(const std::string& dir, bool force, const std::string& option = "-o");

    /// An empty staging folder for the report (removed on failure and on signals).
    const std::filesystem::path& stage() const { return m_stage->path(); }

    /// Moves the staged report into place, with its marker.
    void commit();

  private:
    void merge();

    std::string m_shown;
    std::filesystem::path m_target;
    bool m_merge = false; // write files into the folder instead of replacing it
    std::unique_ptr<TemporaryPath> m_stage;
};

} // namespace slosh::verify
