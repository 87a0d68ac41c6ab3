// A report replaces only a folder it recognises as its own; anything else is refused, or with
// --force receives the report's files while everything else in it stays as it was.
#include <gtest/gtest.h>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/report_folder.hpp"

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

// The report's subfolders are top-level entries: a link there is refused before any work, with
// or without --force. A link deeper down, on the way to a file the report writes, is refused by
// commit() before it moves anything.
TEST(ReportFolder, NeverWritesThroughALink) {
    const ScratchDir dir("report_folder");
    const fs::path outside = dir.path / "outside", mine = dir.path / "mine";
    fs::create_directories(outside);
    fs::create_directories(mine / "data");
    const Sentinel theirs(outside / "sweep.csv", "theirs\n");
    fs::create_directory_symlink("../outside", mine / "figures");
    for (const bool force : {false, true}) {
        const std::string msg = refusal(mine.string(), force);
        EXPECT_NE(msg.find("figures is a symbolic link to ../outside"), std::string::npos) << msg;
    }
    fs::remove(mine / "figures");
    fs::create_symlink("../nowhere", mine / "figures"); // a link to nothing could become one
    EXPECT_NE(refusal(mine.string(), true).find("figures is a symbolic link"), std::string::npos);
    fs::remove(mine / "figures");
    fs::create_directory_symlink("../../outside", mine / "data" / "deep");
    {
        ReportFolder f(mine.string(), true);
        fs::create_directories(f.stage() / "data" / "deep");
        std::ofstream(f.stage() / "report.html") << "page";
        std::ofstream(f.stage() / "data" / "deep" / "sweep.csv") << "written through";
        try {
            f.commit();
            ADD_FAILURE() << "commit wrote through data/deep";
        } catch (const OutputError& e) {
            EXPECT_NE(std::string(e.what()).find("data/deep is a symbolic link"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_TRUE(theirs.unchanged());
    EXPECT_FALSE(fs::exists(mine / "report.html")); // nothing moved
    EXPECT_EQ(dir.listing(), "mine\noutside\n");
    // A link to a file is no way out: the report's file replaces the link itself.
    fs::remove(mine / "data" / "deep");
    fs::create_symlink("../outside/sweep.csv", mine / "data" / "sweep.csv");
    write_report(mine.string(), "forced", true);
    EXPECT_FALSE(fs::is_symlink(mine / "data" / "sweep.csv"));
    EXPECT_TRUE(theirs.unchanged());
}

// A marker line naming something outside the folder makes it not a slosh report; an absolute
// one used to loop forever in the parent_path() walk (tests/verify/commands/
// test_hostile_report_folders.cpp runs that probe under a timeout).
TEST(ReportFolder, AMarkerNamingOutsideIsNotTrusted) {
    const ScratchDir dir("report_folder");
    const std::string r = (dir.path / "r").string();
    write_report(r, "first");
    for (const std::string entry : {"../outside.csv", "data/../../x", "./report.html", ""}) {
        std::ofstream(fs::path(r) / slosh::verify::report_marker, std::ios::app) << entry << "\n";
        EXPECT_NE(refusal(r).find("holds files slosh did not write"), std::string::npos) << entry;
        write_report(r, "again", true); // its own marker again
        EXPECT_EQ(refusal(r), "") << entry;
    }
}
