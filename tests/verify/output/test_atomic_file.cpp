// Outputs appear whole and together, or not at all; links are followed and devices written
// through instead of being replaced.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <thread>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "verify/output/atomic_file.hpp"
#include "verify/output/output_error.hpp"

namespace fs = std::filesystem;
using slosh::test::ScratchDir;
using slosh::test::Sentinel;
using slosh::verify::OutputError;
using slosh::verify::OutputFiles;
using slosh::verify::write_file_atomic;

TEST(AtomicFile, FollowsSymbolicLinks) {
    const ScratchDir dir("atomic");
    const Sentinel target(dir.path / "target.txt", "old\n");
    fs::create_symlink("target.txt", dir.path / "link.txt");
    write_file_atomic((dir.path / "link.txt").string(), "new\n");
    EXPECT_TRUE(fs::is_symlink(dir.path / "link.txt"));
    EXPECT_EQ(slosh::test::slurp((dir.path / "target.txt").string()), "new\n");
    // A dangling link gets its target created.
    fs::create_symlink("later.txt", dir.path / "dangling.txt");
    write_file_atomic((dir.path / "dangling.txt").string(), "x");
    EXPECT_TRUE(fs::is_symlink(dir.path / "dangling.txt"));
    EXPECT_EQ(slosh::test::slurp((dir.path / "later.txt").string()), "x");
    EXPECT_EQ(dir.listing(), "dangling.txt\nlater.txt\nlink.txt\ntarget.txt\n");
}

TEST(AtomicFile, WritesThroughAFifo) {
    const ScratchDir dir("atomic");
    const fs::path fifo = dir.path / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = slosh::test::slurp(fifo.string()); });
    write_file_atomic(fifo.string(), "through the pipe\n");
    reader.join();
    EXPECT_EQ(got, "through the pipe\n");
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(dir.listing(), "pipe\n");
}

// As root, the rename of a temporary file turned a copy of /dev/null into a regular file.
TEST(AtomicFile, WritesThroughACharacterDevice) {
    const ScratchDir dir("atomic");
    const fs::path dev = dir.path / "null";
    constexpr unsigned null_major = 1, null_minor = 3; // /dev/null on Linux
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(null_major, null_minor)) != 0)
        GTEST_SKIP() << "creating a device node needs root";
    write_file_atomic(dev.string(), "discarded\n");
    EXPECT_TRUE(fs::is_character_file(dev));
    EXPECT_EQ(dir.listing(), "null\n");
}

TEST(AtomicFile, NothingIsWrittenWhenOneOutputFails) {
    const ScratchDir dir("atomic");
    const Sentinel first(dir.path / "first.txt", "before\n");
    fs::create_directory(dir.path / "a_folder");
    OutputFiles out;
    out.add((dir.path / "first.txt").string(), "after\n");
    out.add((dir.path / "second.txt").string(), "new\n");
    out.add((dir.path / "a_folder").string(), "cannot be a folder\n");
    try {
        out.commit();
        ADD_FAILURE() << "no error";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("a_folder: is a folder"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(first.unchanged());
    EXPECT_EQ(dir.listing(), "a_folder\nfirst.txt\n"); // no second.txt, no temporaries
}
