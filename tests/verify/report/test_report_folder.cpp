// A report replaces only a folder it recognises as its own; anything else is refused, or with
// --force receives the report's files while everything else in it stays as it was.
#include <gtest/gtest.h>

#include "../cli_support.hpp"
#include "report_support.hpp"
#include "verify/report/output_error.hpp"
#include "verify/report/report_folder.hpp"

namespace fs = std::filesystem;
using slosh::test::ScratchDir;
using slosh::test::Sentinel;
using slosh::verify::OutputError;
using slosh::verify::ReportFolder;

namespace {
void write_report(const std::string& dir, const std::string& content, bool force = false) {
    ReportFolder f(dir, force);
    fs::create_directories(f.stage() / "data");
    std::ofstream(f.stage() / "report.html") << content;
    std::ofstream(f.stage() / "data" / "sweep.csv") << content;
    f.commit();
}

std::string refusal(const std::string& dir, bool force = false) {
    try {
        ReportFolder f(dir, force);
    } catch (const OutputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(ReportFolder, CreatesThenReplacesItsOwnReport) {
    const ScratchDir dir("report_folder");
    const std::string r = (dir.path / "r").string();
    write_report(r, "first");
    EXPECT_EQ(slosh::test::slurp(r + "/report.html"), "first");
    EXPECT_TRUE(fs::exists(fs::path(r) / slosh::verify::report_marker));
    std::ofstream(fs::path(r) / "data" / "old-only.csv") << "x"; // not in the marker: foreign now
    EXPECT_NE(refusal(r).find("old-only.csv"), std::string::npos);
    fs::remove(fs::path(r) / "data" / "old-only.csv");
    write_report(r + "/", "second"); // "DIR/": the folder itself
    EXPECT_EQ(slosh::test::slurp(r + "/report.html"), "second");
    EXPECT_EQ(dir.listing(), "r\n"); // no staging or old folders left
}

TEST(ReportFolder, RefusesFilesAndForeignFolders) {
    const ScratchDir dir("report_folder");
    const Sentinel file(dir.path / "existing_file", "keep\n");
    EXPECT_NE(refusal(file.path.string()).find("exists and is not a folder"), std::string::npos);
    const fs::path foreign = dir.path / "mine";
    fs::create_directory(foreign);
    const Sentinel note(foreign / "notes.txt", "mine\n");
    for (const std::string spelling : {foreign.string(), foreign.string() + "/"}) {
        const std::string msg = refusal(spelling);
        EXPECT_NE(msg.find("holds files slosh did not write (notes.txt)"), std::string::npos)
            << msg;
        EXPECT_NE(msg.find("--force"), std::string::npos) << msg;
    }
    EXPECT_TRUE(file.unchanged());
    EXPECT_TRUE(note.unchanged());
    EXPECT_EQ(dir.listing(), "existing_file\nmine\n");
}

TEST(ReportFolder, ForceWritesTheReportFilesAndTouchesNothingElse) {
    const ScratchDir dir("report_folder");
    const fs::path mine = dir.path / "mine";
    fs::create_directories(mine / "data");
    const Sentinel note(mine / "notes.txt", "mine\n"), data(mine / "data" / "mine.csv", "1,2\n");
    write_report(mine.string(), "forced", true);
    EXPECT_EQ(slosh::test::slurp((mine / "report.html").string()), "forced");
    EXPECT_EQ(slosh::test::slurp((mine / "data" / "sweep.csv").string()), "forced");
    EXPECT_TRUE(note.unchanged());
    EXPECT_TRUE(data.unchanged());
    EXPECT_EQ(dir.listing(), "mine\n");
}

// "-o ." used to empty the current folder and then fail.
TEST(ReportFolder, CurrentFolderIsFilledInPlaceOrRefused) {
    const ScratchDir dir("report_folder");
    const fs::path cwd = fs::current_path();
    fs::current_path(dir.path);
    write_report(".", "here");
    EXPECT_EQ(slosh::test::slurp("report.html"), "here");
    EXPECT_TRUE(fs::equivalent(fs::current_path(), dir.path)); // still a live folder
    const Sentinel note(dir.path / "notes.txt", "mine\n");
    EXPECT_NE(refusal(".").find("notes.txt"), std::string::npos);
    fs::current_path(cwd);
    EXPECT_TRUE(note.unchanged());
    EXPECT_EQ(dir.listing(), ".slosh-report\ndata\nnotes.txt\nreport.html\n");
}

TEST(ReportFolder, AbandonedStageLeavesNothing) {
    const ScratchDir dir("report_folder");
    {
        ReportFolder f((dir.path / "r").string(), false);
        std::ofstream(f.stage() / "report.html") << "half";
    } // a failure before commit
    EXPECT_EQ(dir.listing(), "");
}
