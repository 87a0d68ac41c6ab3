// Issue 12: running out of memory exits with 6 (resources) and one line naming memory, writes no
// output and leaves no temporary. The slosh binary runs under an address-space limit (ulimit -v,
// i.e. setrlimit(RLIMIT_AS)) that a coarse run of the same command fits in and the fine run
// (below the mesh guard's million unknowns) does not: where the first allocation fails, in the
// assembly (std::bad_alloc) or in CHOLMOD, depends on the allocator, the answer must not.
// tests/fem/test_cholmod_memory.cpp reaches each of CHOLMOD's out-of-memory exits in-process.
#include <gtest/gtest.h>

#include <string>

#include "../cli_support.hpp"
#include "../report/report_support.hpp"
#include "verify/commands/exit_codes.hpp"

namespace code = slosh::verify::exit_code;
using slosh::test::run_slosh_in;
using slosh::test::ScratchDir;
using slosh::test::Sentinel;

namespace {

const std::string source = SLOSH_SOURCE_DIR;
const std::string cylinder = source + "/cases/cylinder-flat.toml";

// Address space for the child, in KiB. Measured (Release build, glibc): the coarse run below
// needs about 40,000 and succeeds at 60,000; the fine modes run (85,553 unknowns at P4, 170 MB
// resident) needs about 230,000, fails inside CHOLMOD between 160,000 and 225,000 and in an
// allocation of slosh's own below; the fine sweep (the 2 mm layer, 163 MB resident) fails at
// 120,000. This limit is three times the need of the coarse run and half that of the fine one.
constexpr long limit_kib = 120000;
// Below the mesh guard's million unknowns, so that the guard does not refuse it first.
const std::string fine = " --element-order 4 --mesh-size 0.01";

void expect_out_of_memory(const slosh::test::Run& r, const std::string& what) {
    EXPECT_EQ(r.status, code::resources) << what << ": " << r.err;
    EXPECT_EQ(slosh::test::lines(r.err), 1) << what << ": " << r.err;
    EXPECT_NE(r.err.find("out of memory"), std::string::npos) << what << ": " << r.err;
    EXPECT_EQ(r.out, "") << what; // nothing on stdout either (CHOLMOD's own print is off)
}

} // namespace

TEST(OutOfMemory, CommandsExitWithSixAndWriteNothing) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
#else
    const ScratchDir dir("oom");
    const Sentinel sentinel(dir.path / "sentinel.txt", "keep\n");
    const std::string limit = "ulimit -v " + std::to_string(limit_kib) + "; ";
    const std::string modes = "modes --case " + cylinder + " --fill '1 m' --orders 1 --modes 3";
    // The limit leaves room for the program and a coarse problem: a failure below is the size.
    const auto coarse = run_slosh_in(dir.str(), modes + " --preset coarse -o coarse.txt", limit);
    ASSERT_EQ(coarse.status, code::success) << coarse.err;
    std::filesystem::remove(dir.path / "coarse.txt");

    expect_out_of_memory(
        run_slosh_in(dir.str(),
                     modes + fine + " --format json -o modes.json --vtu modes.vtu --msh modes.msh",
                     limit),
        "modes");
    // To stdout: the JSON document is not begun (CHOLMOD printed "out of memory" there).
    expect_out_of_memory(run_slosh_in(dir.str(), modes + fine + " --format json", limit),
                         "modes to stdout");
    // The sweep turned every failure of a fill into a numerical one (exit 4).
    expect_out_of_memory(run_slosh_in(dir.str(),
                                      "sweep --case " + cylinder +
                                          " --fills '0.002 m' --preset fine -j 1 -q -o sweep.csv",
                                      limit),
                         "sweep");
    EXPECT_TRUE(sentinel.unchanged());
    EXPECT_EQ(dir.listing(), "sentinel.txt\n");
#endif
}
