#include "verify/output/report_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <set>
#include <unistd.h>
#include <vector>

#include "verify/cases/plain_text.hpp"
#include "verify/output/output_error.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

constexpr const char* marker_title = "slosh report";
// Unused names are found within a few tries; more means something else is wrong.
constexpr int max_stage_attempts = 100;
// How many foreign files a refusal lists.
constexpr std::size_t shown_foreign = 3;

std::string relative_name(const fs::path& p, const fs::path& root) {
    return p.lexically_relative(root).generic_string();
}

/// Files (not folders) under `root`, relative to it, sorted.
std::vector<std::string> files_under(const fs::path& root) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (!e.is_directory())
            out.push_back(relative_name(e.path(), root));
    std::sort(out.begin(), out.end());
    return out;
}

/// Whether a marker line names a file inside the folder as commit() writes them: relative, with
/// no "." or ".." step. A marker is a file anyone can edit; "/x" or "../x" naming the user's files
/// must not make them the report's (and "/x" never reaches an empty parent_path()).
bool names_inside(const std::string& line) {
    const fs::path p(line);
    if (line.empty() || p.has_root_path())
        return false;
    for (const auto& step : p)
        if (step.empty() || step == "." || step == "..")
            return false;
    return true;
}

/// Entries of `dir` a previous report did not write (per its marker); every entry when there
/// is no marker, or it lists a name outside the folder. A symbolic link is never the report's.
std::vector<std::string> foreign_entries(const fs::path& dir) {
    std::set<std::string> listed{report_marker};
    std::ifstream marker(dir / report_marker);
    std::string line;
    bool own = marker && std::getline(marker, line) && line == marker_title;
    while (own && std::getline(marker, line)) {
        if (!names_inside(line)) {
            own = false;
            break;
        }
        listed.insert(line);
        for (fs::path p = fs::path(line).parent_path(); !p.empty(); p = p.parent_path())
            listed.insert(p.generic_string());
    }
    std::vector<std::string> foreign;
    if (!own) {
        for (const auto& e : fs::directory_iterator(dir))
            foreign.push_back(relative_name(e.path(), dir));
    } else {
        for (const auto& e : fs::recursive_directory_iterator(dir)) {
            const std::string rel = relative_name(e.path(), dir);
            if (!listed.count(rel) || e.is_symlink())
                foreign.push_back(rel);
        }
    }
    std::sort(foreign.begin(), foreign.end());
    return foreign;
}

/// Whether `p` is a symbolic link a file could be written through: to a folder, or to nothing yet.
bool folder_link(const fs::path& p) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec)))
        return false;
    const fs::file_status target = fs::status(p, ec);
    return !fs::exists(target) || fs::is_directory(target);
}

std::string link_refusal(const std::string& shown, const fs::path& folder,
                         const std::string& name) {
    std::error_code ec;
    const fs::path to = fs::read_symlink(folder / name, ec);
    return shown + ": " + name + " is a symbolic link" + (ec ? "" : " to " + to.string()) +
           "; a report is never written through a link: remove it or choose another folder";
}

bool contains(const fs::path& folder, const fs::path& p) {
    std::error_code ec;
    for (fs::path q = p; !q.empty(); q = q.parent_path()) {
        if (fs::equivalent(folder, q, ec))
            return true;
        if (q == q.root_path())
            break;
    }
    return false;
}

std::unique_ptr<TemporaryPath> new_stage(const fs::path& parent, const std::string& name,
                                         const std::string& shown) {
    for (int k = 0; k < max_stage_attempts; ++k) {
        std::string leaf = ".tmp." + name + "." + std::to_string(::getpid());
        if (k)
            leaf.append(".").append(std::to_string(k));
        const fs::path p = parent / leaf;
        std::error_code ec;
        if (fs::create_directory(p, ec))
            return std::make_unique<TemporaryPath>(p);
        if (ec)
            throw OutputError(shown + ": cannot create a folder in " + parent.string() + " (" +
                              ec.message() + ")");
    }
    throw OutputError(shown + ": cannot find an unused temporary name in " + parent.string());
}

} // namespace

ReportFolder::ReportFolder(const std::string& dir, bool force, const std::string& option)
    : m_shown(option + " " + dir) {
    if (dir.empty())
        throw OutputError("report: " + option + " DIR is empty");
    // The folder's name is written into the report and into messages: one printable line.
    if (find_control_character(dir) != std::string::npos)
        throw OutputError(option + ": the folder name holds a control character (a line break, "
                                   "a tab or another): give a name of printable characters");
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
    if (ec)
        throw OutputError(m_shown + ": cannot resolve the path (" + ec.message() + ")");
    if (!p.has_filename())
        p = p.parent_path(); // "DIR/"
    if (p == p.root_path())
        throw OutputError(m_shown + ": the root folder cannot hold a report");
    m_target = p;
    const fs::file_status link = fs::symlink_status(p, ec);
    if (fs::is_symlink(link))
        throw OutputError(m_shown + ": is a symbolic link to nothing");
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st) && !fs::is_directory(st))
        throw OutputError(m_shown + ": exists and is not a folder; give a folder for the report");
    if (fs::is_directory(st)) {
        // The report's subfolders (data/, figures/) are top-level entries: a link there would
        // send its files out of the folder. Deeper links are refused by merge(), before it moves
        // anything.
        for (const auto& e : fs::directory_iterator(p))
            if (folder_link(e.path()))
                throw OutputError(link_refusal(m_shown, p, relative_name(e.path(), p)));
        const auto foreign = foreign_entries(p);
        if (!foreign.empty() && !force) {
            std::string list;
            for (std::size_t k = 0; k < std::min(foreign.size(), shown_foreign); ++k) {
                if (k)
                    list += ", ";
                list += foreign[k];
            }
            if (foreign.size() > shown_foreign)
                list += ", ...";
            throw OutputError(m_shown +
                              ": folder is not empty and holds files slosh did not write (" + list +
                              "); choose a new folder, or add --force to write the report's files "
                              "into it, leaving "
                              "everything else there untouched");
        }
        m_merge = !foreign.empty() || contains(p, fs::current_path(ec));
    } else {
        fs::create_directories(p.parent_path(), ec);
        if (ec)
            throw OutputError(m_shown + ": cannot create folder " + p.parent_path().string() +
                              " (" + ec.message() + ")");
    }
    // Merged reports are staged inside the folder: its parent may not be writable (-o .).
    m_stage = m_merge ? new_stage(p, "slosh-report", m_shown)
                      : new_stage(p.parent_path(), p.filename().string(), m_shown);
}

void ReportFolder::commit() {
    {
        std::ofstream marker(stage() / report_marker);
        marker << marker_title << "\n";
        for (const auto& f : files_under(stage()))
            if (f != report_marker)
                marker << f << "\n";
        if (!marker.flush())
            throw OutputError(m_shown + ": cannot write " + report_marker);
    }
    if (m_merge)
        return merge();
    // A new or empty folder is replaced by rename; a previous report is swapped atomically and
    // then removed from the staging name.
    if (::rename(stage().c_str(), m_target.c_str()) == 0)
        return m_stage->release();
    if (errno != ENOTEMPTY && errno != EEXIST)
        throw OutputError(m_shown + ": cannot move the report into place (" +
                          std::error_code(errno, std::generic_category()).message() + ")");
    if (::renameat2(AT_FDCWD, stage().c_str(), AT_FDCWD, m_target.c_str(), RENAME_EXCHANGE) == 0) {
        m_stage.reset(); // the previous report now has the staging name
        return;
    }
    // No atomic exchange on this file system: move the previous report aside first.
    const auto aside =
        new_stage(m_target.parent_path(), "old." + m_target.filename().string(), m_shown);
    const fs::path old = aside->path() / "report";
    std::error_code ec;
    fs::rename(m_target, old, ec);
    if (!ec)
        fs::rename(stage(), m_target, ec);
    if (ec) {
        std::error_code back;
        if (!fs::exists(m_target))
            fs::rename(old, m_target, back);
        throw OutputError(m_shown + ": cannot replace the previous report (" + ec.message() + ")");
    }
    m_stage->release();
}

void ReportFolder::merge() {
    // Check every destination before moving anything.
    const auto files = files_under(stage());
    for (const auto& f : files) {
        std::error_code ec;
        const fs::path to = m_target / f;
        for (fs::path d = fs::path(f).parent_path(); !d.empty(); d = d.parent_path()) {
            const fs::file_status s = fs::symlink_status(m_target / d, ec);
            if (fs::is_symlink(s))
                throw OutputError(link_refusal(m_shown, m_target, d.generic_string()));
            if (fs::exists(s) && !fs::is_directory(s))
                throw OutputError(m_shown + ": " + d.generic_string() +
                                  " exists there and is not a folder");
        }
        if (fs::is_directory(fs::symlink_status(to, ec)))
            throw OutputError(m_shown + ": " + f + " exists there and is a folder");
    }
    for (const auto& f : files) {
        std::error_code ec;
        fs::create_directories((m_target / f).parent_path(), ec);
        fs::rename(stage() / f, m_target / f, ec);
        if (ec)
            throw OutputError(m_shown + ": cannot move " + f + " into place (" + ec.message() +
                              ")");
    }
    m_stage.reset();
}

} // namespace slosh::verify
