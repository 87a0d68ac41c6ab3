#include "verify/cases/data_dir.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "verify/cases/units.hpp"

// From the build: the data folder relative to the installed binary's folder ("../share/slosh").
#ifndef SLOSH_DATA_RELATIVE
#define SLOSH_DATA_RELATIVE "../share/slosh"
#endif

namespace slosh::verify {

std::string default_cases_dir() {
    namespace fs = std::filesystem;
    std::vector<fs::path> tried = {"cases"};
    std::error_code ec;
    // Linux names the running binary in /proc; elsewhere only the working directory counts.
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path bin = exe.parent_path();
        tried.push_back((bin / SLOSH_DATA_RELATIVE / "cases").lexically_normal());
        tried.push_back((bin.parent_path() / "cases").lexically_normal()); // build/ inside the tree
    }
    for (const auto& d : tried)
        if (fs::is_directory(d, ec))
            return d.string();
    std::string list;
    for (const auto& d : tried)
        list += (list.empty() ? "" : ", ") + d.string();
    throw InputError("no folder of cases found (tried " + list + "): give --dir FOLDER");
}

} // namespace slosh::verify
