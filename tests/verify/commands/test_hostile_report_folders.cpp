// Hostile report folders: a symbolic link inside the folder, a marker naming files outside it.
// Every report writer (report -o, vehicle --report; Python's write_report in
// tests/python/test_module.py) goes through ReportFolder; each probe runs slosh as a child under
// timeout(1), so a loop in the folder checks fails the test instead of hanging it.
#include <gtest/gtest.h>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "verify/commands/exit_codes.hpp"
#include "verify/output/report_folder.hpp"

namespace fs = std::filesystem;
namespace code = slosh::verify::exit_code;
using slosh::test::ScratchDir;
using slosh::test::Sentinel;

namespace {

const std::string source = SLOSH_SOURCE_DIR;
const std::string fast_report =
    "report --case " + source + "/cases/cone-45.toml --preset coarse -q";
const std::string fast_vehicle = "vehicle --model " + source +
                                 "/cases/vehicles/example.toml --preset coarse --liquid frozen "
                                 "--modes 1";
// A refusal comes before any work: far below this. timeout(1) exits 124 when it kills slosh.
const std::string refusal_limit = "timeout 60 ";
// A whole coarse report (about 3 s), with room for a loaded machine.
const std::string report_limit = "timeout 120 ";

slosh::test::Run run_bounded(const fs::path& cwd, const std::string& args,
                             const std::string& limit = refusal_limit) {
    return slosh::test::run_slosh_in(cwd.string(), args, limit);
}

void expect_refusal(const slosh::test::Run& r, const std::string& needle, const std::string& what) {
    EXPECT_EQ(r.status, code::output) << what << ": " << r.err;
    EXPECT_EQ(slosh::test::lines(r.err), 1) << what << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << what << ": " << r.err;
}

std::string listing(const fs::path& p) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(p))
        names.push_back(e.path().lexically_relative(p).generic_string());
    std::sort(names.begin(), names.end());
    std::string s;
    for (const auto& n : names)
        s += n + "\n";
    return s;
}

} // namespace

// The probe: D/data -> ../outside, and `report --force -o D` overwrote outside/sweep.csv and wrote
// 11 files there.
TEST(HostileReportFolders, ALinkToAFolderIsNeverWrittenThrough) {
    const ScratchDir dir("hostile_folders");
    const fs::path outside = dir.path / "outside", d = dir.path / "D";
    fs::create_directories(outside);
    fs::create_directories(d);
    const Sentinel theirs(outside / "sweep.csv", "the user's sweep\n");
    const Sentinel notes(d / "notes.txt", "mine\n");
    fs::create_directory_symlink("../outside", d / "data");
    for (const std::string& args : {fast_report + " --force -o D", fast_report + " -o D"})
        expect_refusal(run_bounded(dir.path, args), "D: data is a symbolic link to ../outside",
                       args);
    expect_refusal(run_bounded(d, fast_report + " --force -o ."), "data is a symbolic link",
                   "-o . in D");
    // A previous report whose figures/ became a link: `vehicle --report .` run inside it fills
    // the folder in place, so it used to write its figures through the link.
    fs::remove(d / "data");
    fs::remove(notes.path);
    std::ofstream(d / slosh::verify::report_marker) << "slosh report\nvehicle.html\n"
                                                    << "figures/mode_frozen_1.gp\n";
    std::ofstream(d / "vehicle.html") << "previous\n";
    fs::create_directory_symlink("../outside", d / "figures");
    expect_refusal(run_bounded(d, fast_vehicle + " --report ."),
                   "--report .: figures is a symbolic link to ../outside", "vehicle --report .");
    expect_refusal(run_bounded(dir.path, fast_vehicle + " --report D"),
                   "figures is a symbolic link", "vehicle --report D");
    EXPECT_TRUE(theirs.unchanged());
    EXPECT_EQ(listing(outside), "sweep.csv\n");
    EXPECT_TRUE(fs::is_symlink(d / "figures"));
    EXPECT_EQ(dir.listing(), "D\noutside\n"); // no staging folder
    EXPECT_EQ(listing(d), ".slosh-report\nfigures\nvehicle.html\n");
}

// A marker naming an absolute path used to loop forever (its parent_path() never empties); one
// naming "../x" made the folder pass for a slosh report, to be replaced whole.
TEST(HostileReportFolders, AMarkerNamingFilesOutsideTheFolderIsNotTrusted) {
    const ScratchDir dir("hostile_folders");
    const fs::path outside = dir.path / "outside", d = dir.path / "D";
    fs::create_directories(outside);
    const Sentinel theirs(outside / "notes.txt", "the user's notes\n");
    for (const std::string& entry :
         {theirs.path.string(), std::string("/"), std::string("../outside/notes.txt"),
          std::string("data/../../outside/notes.txt"), std::string("./report.html")}) {
        fs::create_directories(d);
        std::ofstream(d / slosh::verify::report_marker) << "slosh report\nreport.html\n"
                                                        << entry << "\n";
        const Sentinel page(d / "report.html", "a page\n");
        for (const std::string& args : {fast_report + " -o D", fast_vehicle + " --report D"})
            expect_refusal(run_bounded(dir.path, args), "holds files slosh did not write",
                           args + " with " + entry);
        EXPECT_TRUE(page.unchanged()) << entry;
        EXPECT_EQ(listing(d), ".slosh-report\nreport.html\n") << entry;
        fs::remove_all(d);
    }
    // With --force the report's files go in beside it, and its own marker replaces the bad one.
    fs::create_directories(d);
    std::ofstream(d / slosh::verify::report_marker) << "slosh report\n"
                                                    << theirs.path.string() << "\n";
    const auto forced = run_bounded(dir.path, fast_report + " --force -o D", report_limit);
    ASSERT_EQ(forced.status, code::success) << forced.err;
    EXPECT_TRUE(fs::exists(d / "report.html"));
    EXPECT_EQ(
        slosh::test::slurp((d / slosh::verify::report_marker).string()).find(theirs.path.string()),
        std::string::npos);
    EXPECT_TRUE(theirs.unchanged());
    EXPECT_EQ(listing(outside), "notes.txt\n");
}
