// cmake --install puts slosh, its cases, tables and docs under a prefix; the installed binary
// finds its cases from any working directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "../cli_support.hpp"

namespace fs = std::filesystem;
using namespace slosh;

namespace {
test::Run run_in(const fs::path& dir, const std::string& command) {
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = "cd '" + dir.string() + "' && " + command + " >'" + out.string() +
                            "' 2>'" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, test::slurp(out.string()),
            test::slurp(err.string())};
}

struct ScratchDir {
    fs::path path;
    explicit ScratchDir(const std::string& tag)
        : path(fs::temp_directory_path() / ("slosh_" + tag + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() { fs::remove_all(path); }
};
} // namespace

TEST(DataDir, InstalledSloshListsItsCasesFromAnotherDirectory) {
    ScratchDir prefix("prefix"), elsewhere("elsewhere");
    const fs::path build = fs::path(SLOSH_BINARY).parent_path();
    const auto inst = run_in(elsewhere.path, "cmake --install '" + build.string() + "' --prefix '" +
                                                 prefix.path.string() + "'");
    ASSERT_EQ(inst.status, 0) << inst.err;
    for (const char* f :
         {"bin/slosh", "share/slosh/cases/et-lwt-lo2.toml", "share/slosh/tables/lwt-lo2-slosh.csv",
          "share/doc/slosh/user-guide.md", "share/doc/slosh/README.md"})
        EXPECT_TRUE(fs::exists(prefix.path / f)) << f;

    const std::string slosh = (prefix.path / "bin" / "slosh").string();
    const auto list = run_in(elsewhere.path, slosh + " cases");
    ASSERT_EQ(list.status, 0) << list.err;
    int listed = 0;
    for (const auto& e : fs::directory_iterator(fs::path(SLOSH_SOURCE_DIR) / "cases"))
        if (e.path().extension() == ".toml") {
            ++listed;
            EXPECT_NE(list.out.find(e.path().stem().string()), std::string::npos) << e.path();
        }
    EXPECT_EQ(test::lines(list.out), listed);
    // The installed cases read their installed tables through their relative paths.
    const auto show = run_in(
        elsewhere.path, slosh + " cases --show '" +
                            (prefix.path / "share/slosh/cases/et-lwt-lo2.toml").string() + "'");
    EXPECT_EQ(show.status, 0) << show.err;
    EXPECT_NE(show.out.find("rows used"), std::string::npos) << show.out;
}

TEST(DataDir, TheBuiltBinaryFindsTheSourceTreeCasesFromAnotherDirectory) {
    ScratchDir elsewhere("elsewhere_build");
    const auto list = run_in(elsewhere.path, std::string(SLOSH_BINARY) + " cases");
    ASSERT_EQ(list.status, 0) << list.err;
    EXPECT_NE(list.out.find("et-lwt-lo2"), std::string::npos);
    const auto bad = run_in(elsewhere.path, std::string(SLOSH_BINARY) + " cases --dir nowhere");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("nowhere"), std::string::npos);
}
