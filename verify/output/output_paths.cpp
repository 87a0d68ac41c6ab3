#include "verify/output/output_paths.hpp"

#include <filesystem>
#include <fstream>

#include "verify/cases/plain_text.hpp"
#include "verify/output/output_error.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

// Two outputs not yet written are the same file when their folders are and the names match.
bool same_destination(const std::string& a, const std::string& b) {
    if (same_file(a, b))
        return true;
    const fs::path pa(a), pb(b);
    if (pa.filename() != pb.filename())
        return false;
    const fs::path fa = pa.parent_path().empty() ? "." : pa.parent_path();
    const fs::path fb = pb.parent_path().empty() ? "." : pb.parent_path();
    return same_file(fa.string(), fb.string());
}

} // namespace

void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        const auto& out = outputs[k];
        if (out.path.empty())
            continue;
        // A file name is written into gnuplot scripts and messages: one printable line.
        if (find_control_character(out.path) != std::string::npos)
            throw OutputError(out.option +
                              ": the file name holds a control character (a line break, a tab or "
                              "another): give a name of printable characters");
        for (const auto& in : inputs)
            if (!in.path.empty() && same_file(out.path, in.path))
                throw OutputError(
                    out.option + " " + out.path + ": is the input " + in.path + " (" + in.option +
                    "); writing it would destroy the input: choose another output file");
        for (std::size_t j = 0; j < k; ++j)
            if (!outputs[j].path.empty() && same_destination(out.path, outputs[j].path))
                throw OutputError(out.option + " " + out.path + ": is also the output of " +
                                  outputs[j].option + ": give each output its own file");
        const fs::path folder = fs::path(out.path).parent_path();
        std::error_code ec;
        if (!folder.empty() && !fs::is_directory(folder, ec))
            throw OutputError(out.option + " " + out.path + ": folder " + folder.string() +
                              " does not exist");
    }
}

void check_side_file(const NamedPath& side, const std::string& marker) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(side.path, ec)))
        return;
    std::ifstream in(side.path, std::ios::binary);
    std::string line;
    if (!fs::is_regular_file(fs::status(side.path, ec)) || !std::getline(in, line) ||
        line.compare(0, marker.size(), marker) != 0)
        throw OutputError(side.option + " " + side.path +
                          ": exists and was not written by slosh: move it, or choose another name");
}

std::vector<NamedPath> case_inputs(const TankCase& tank) {
    std::vector<NamedPath> in{{"the case file", tank.path}};
    for (const auto& t : tank.table_files)
        in.push_back({"a table the case reads", t});
    return in;
}

} // namespace slosh::verify
