// Input files: regular files only, a stated size limit, a UTF-8 byte-order mark skipped; each
// refusal is one line through the command line with exit status 2, and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../cli_support.hpp"
#include "verify/cases/input_file.hpp"
#include "verify/cases/units.hpp"

using namespace slosh::verify;
using slosh::test::lines;
using slosh::test::run_slosh;
using slosh::test::slurp;
using slosh::test::TempFile;

namespace {
// An output file that exists before the run: a refused input must leave it as it was.
struct Sentinel : TempFile {
    Sentinel() : TempFile("sentinel\n", ".out") {}
    bool unchanged() const { return slurp(path) == "sentinel\n"; }
};
} // namespace

TEST(InputFile, SkipsAUtf8ByteOrderMark) {
    const TempFile f("\xEF\xBB\xBFunit m\n0 0\n", ".txt");
    EXPECT_EQ(read_input_file(f.path), "unit m\n0 0\n");
}

TEST(InputFile, RefusesDirectoriesDevicesAndMissingFiles) {
    const auto dir = std::filesystem::temp_directory_path();
    EXPECT_THROW(read_input_file(dir.string()), InputError);
    EXPECT_THROW(read_input_file("/dev/zero"), InputError);
    EXPECT_THROW(read_input_file((dir / "slosh_no_such_file.csv").string()), InputError);
}

TEST(InputFile, RefusesFilesAboveTheLimit) {
    const TempFile f("", ".csv");
    // A sparse file: the limit is checked before a byte is read.
    std::filesystem::resize_file(f.path, max_input_file_bytes + 1);
    try {
        read_input_file(f.path);
        FAIL() << "accepted a file above the limit";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("larger than the limit of 16 MiB"), std::string::npos)
            << e.what();
    }
    const TempFile small("0123456789", ".csv");
    EXPECT_THROW(read_input_file(small.path, 9), InputError);
    EXPECT_EQ(read_input_file(small.path, 10), "0123456789");
}

TEST(InputFile, CommandLineRefusesDevicesAndDirectoriesInOneLine) {
    const Sentinel out;
    for (const std::string& args : {"modes --contour /dev/zero --fill '1 m' -o " + out.path,
                                    "check-table --table tables -o " + out.path,
                                    "modes --case tables --fill '1 m' -o " + out.path}) {
        const auto r = run_slosh(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_TRUE(r.err.find("not a regular file") != std::string::npos ||
                    r.err.find("is a directory") != std::string::npos)
            << r.err;
        EXPECT_TRUE(out.unchanged()) << args;
    }
}

TEST(InputFile, ContourAndTableFilesWithAByteOrderMarkAreRead) {
    const TempFile contour("\xEF\xBB\xBFunit m\n0 0\n1 0\n1 2\n0 2\n", ".txt");
    const auto r =
        run_slosh("modes --contour " + contour.path + " --fill '1 m' --preset coarse --modes 1");
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string csv = slurp(std::string(SLOSH_SOURCE_DIR) + "/tables/lwt-lo2-slosh.csv");
    const TempFile with_bom("\xEF\xBB\xBF" + csv, ".csv");
    const TempFile without_bom(csv, ".csv");
    EXPECT_EQ(read_input_file(with_bom.path), read_input_file(without_bom.path));
}
