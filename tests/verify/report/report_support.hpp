#pragma once
// Scratch folders and sentinel files for the output-safety tests.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace slosh::test {

/// An empty folder of its own under the system temporary folder; removed with the object.
struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& tag) {
        static int counter = 0;
        path =
            std::filesystem::temp_directory_path() /
            ("slosh_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::string str() const { return path.string(); }
    /// Names of the entries in the folder (dot files included), sorted.
    std::string listing() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(path))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        std::string s;
        for (const auto& n : names)
            s += n + "\n";
        return s;
    }
};

/// A file whose content and modification time are recorded, to prove nothing touched it.
struct Sentinel {
    std::filesystem::path path;
    std::string content;
    std::filesystem::file_time_type mtime;
    Sentinel(std::filesystem::path p, std::string text)
        : path(std::move(p)), content(std::move(text)) {
        std::ofstream(path, std::ios::binary) << content;
        mtime = std::filesystem::last_write_time(path);
    }
    bool unchanged() const {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec)))
            return false;
        std::ifstream in(path, std::ios::binary);
        const std::string now{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        return now == content && std::filesystem::last_write_time(path) == mtime;
    }
};

} // namespace slosh::test
