#include "verify/output/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <unistd.h>

#include "verify/output/output_error.hpp"
#include "verify/output/temporaries.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

// As the kernel's limit on nested symbolic links (MAXSYMLINKS).
constexpr int max_symlink_hops = 40;

/// The file a write to `path` reaches: symbolic links followed, also dangling ones (their
/// target is created).
fs::path final_target(const std::string& shown) {
    fs::path p(shown);
    std::error_code ec;
    for (int hop = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hop) {
        if (hop == max_symlink_hops)
            throw OutputError(shown + ": too many levels of symbolic links");
        const fs::path to = fs::read_symlink(p, ec);
        if (ec)
            throw OutputError(shown + ": cannot read the symbolic link");
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    return p;
}

void write_stream(std::ofstream& out, const std::string& content, const std::string& shown) {
    if (!out)
        throw OutputError(shown + ": cannot write (folder missing or not writable)");
    out << content;
    out.flush();
    if (!out)
        throw OutputError(shown + ": write failed (disk full?)");
}

struct Staged {
    std::string shown;
    fs::path target;
    const std::string* content;
    std::unique_ptr<TemporaryPath> tmp; // null: written directly (device or FIFO)
};

} // namespace

void OutputFiles::add(std::string path, std::string content) {
    m_files.emplace_back(std::move(path), std::move(content));
}

void OutputFiles::commit() {
    std::vector<Staged> staged;
    for (const auto& [shown, content] : m_files) {
        Staged s{shown, final_target(shown), &content, nullptr};
        std::error_code ec;
        const fs::file_status st = fs::status(s.target, ec);
        if (fs::is_directory(st))
            throw OutputError(shown + ": is a folder, not a file");
        if (fs::is_character_file(st) || fs::is_fifo(st)) {
            staged.push_back(std::move(s));
            continue;
        }
        if (fs::exists(st) && !fs::is_regular_file(st))
            throw OutputError(shown +
                              ": exists and is not a regular file, character device or FIFO");
        s.tmp = std::make_unique<TemporaryPath>(
            s.target.parent_path() /
            (".tmp." + s.target.filename().string() + "." + std::to_string(::getpid())));
        std::ofstream out(s.tmp->path(), std::ios::binary);
        write_stream(out, content, shown);
        out.close();
        if (fs::exists(st))
            fs::permissions(s.tmp->path(), st.permissions(),
                            ec); // keep the mode of the file replaced
        staged.push_back(std::move(s));
    }
    // Everything is staged: the renames cannot run out of space.
    for (auto& s : staged) {
        if (!s.tmp)
            continue;
        std::error_code ec;
        fs::rename(s.tmp->path(), s.target, ec);
        if (ec)
            throw OutputError(s.shown + ": cannot move the temporary file into place (" +
                              ec.message() + ")");
        s.tmp->release();
    }
    for (auto& s : staged) {
        if (s.tmp)
            continue;
        std::ofstream out(s.target, std::ios::binary);
        write_stream(out, *s.content, s.shown);
    }
}

void write_file_atomic(const std::string& path, const std::string& content) {
    OutputFiles f;
    f.add(path, content);
    f.commit();
}

} // namespace slosh::verify
