// An output that names an input (directly, through a link, or twice) is refused before any work.
#include <gtest/gtest.h>

#include "../report/report_support.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/output_paths.hpp"

namespace fs = std::filesystem;
using slosh::verify::check_outputs;
using slosh::verify::OutputError;

namespace {
std::string refusal(const std::vector<slosh::verify::NamedPath>& out,
                    const std::vector<slosh::verify::NamedPath>& in) {
    try {
        check_outputs(out, in);
    } catch (const OutputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(OutputPaths, RefusesAnInputAlsoThroughLinks) {
    const slosh::test::ScratchDir dir("outputs");
    const std::string in = (dir.path / "in.toml").string();
    const slosh::test::Sentinel input(in, "name = \"x\"\n");
    fs::create_symlink("in.toml", dir.path / "soft.toml");
    fs::create_hard_link(in, dir.path / "hard.toml");
    for (const char* name : {"in.toml", "soft.toml", "hard.toml"}) {
        const std::string msg = refusal({{"-o", (dir.path / name).string()}}, {{"--case", in}});
        EXPECT_NE(msg.find("is the input"), std::string::npos) << name << ": " << msg;
        EXPECT_NE(msg.find("--case"), std::string::npos) << msg;
    }
    // A relative spelling of the same file.
    const fs::path cwd = fs::current_path();
    fs::current_path(dir.path);
    EXPECT_NE(refusal({{"-o", "./in.toml"}}, {{"--case", in}}).find("is the input"),
              std::string::npos);
    fs::current_path(cwd);
    EXPECT_EQ(refusal({{"-o", (dir.path / "out.txt").string()}}, {{"--case", in}}), "");
    EXPECT_TRUE(input.unchanged());
}

TEST(OutputPaths, RefusesTwoOutputsInOneFileAndMissingFolders) {
    const slosh::test::ScratchDir dir("outputs");
    const std::string a = (dir.path / "a.vtu").string();
    EXPECT_NE(refusal({{"--vtu", a}, {"--msh", a}}, {}).find("is also the output of --vtu"),
              std::string::npos);
    EXPECT_NE(refusal({{"--vtu", a}, {"--msh", (dir.path / "." / "a.vtu").string()}}, {})
                  .find("also the output"),
              std::string::npos);
    EXPECT_NE(
        refusal({{"-o", (dir.path / "missing" / "x.csv").string()}}, {}).find("does not exist"),
        std::string::npos);
    EXPECT_EQ(refusal({{"-o", ""}, {"--vtu", a}}, {{"--case", ""}}), "");
}
