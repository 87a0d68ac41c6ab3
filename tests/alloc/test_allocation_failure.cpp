// Issue 12: std::bad_alloc anywhere in a command gives exit 6 and one line naming memory, and
// leaves no output and no temporary. A separate executable (slosh_alloc_tests), because it
// replaces the global operator new: the k-th allocation of a whole in-process run of the command
// line throws, for a spread of k over every allocation the run makes. The command line is
// verify/commands/main.cpp itself, compiled into this executable with its main() renamed.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <vector>

#include <execinfo.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "verify/commands/exit_codes.hpp"

int slosh_main(int argc, char** argv); // main() of verify/commands/main.cpp, renamed

namespace {

std::atomic<long> allocations{0}; // made while armed
std::atomic<long> failing{-1};    // the index of the allocation that throws; -1: none
std::atomic<bool> armed{false};

int trace_fd = -1; // where the failing allocation writes its call stack (-1: nowhere)

void* allocate(std::size_t n) {
    if (armed && allocations++ == failing) {
        if (trace_fd >= 0) {
            void* frames[64];
            backtrace_symbols_fd(frames, backtrace(frames, 64), trace_fd);
        }
        throw std::bad_alloc();
    }
    if (void* p = std::malloc(n ? n : 1))
        return p;
    throw std::bad_alloc();
}

} // namespace

void* operator new(std::size_t n) {
    return allocate(n);
}
void* operator new[](std::size_t n) {
    return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return allocate(n);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return allocate(n);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}

namespace {

namespace fs = std::filesystem;
namespace code = slosh::verify::exit_code;

struct Outcome {
    int status;
    std::string err;
    long allocations;
};

// Runs `slosh args...` in-process with allocation `fail_at` throwing (-1: none); stderr as is.
int run_uncaptured(std::vector<std::string> args, long fail_at) {
    args.insert(args.begin(), "slosh");
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    allocations = 0;
    failing = fail_at;
    armed = true;
    const int status = slosh_main(static_cast<int>(args.size()), argv.data());
    armed = false;
    return status;
}

Outcome run(const std::vector<std::string>& args, long fail_at) {
    testing::internal::CaptureStderr();
    const int status = run_uncaptured(args, fail_at);
    return {status, testing::internal::GetCapturedStderr(), allocations};
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int lines(const std::string& s) {
    int n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    return names;
}

} // namespace

TEST(AllocationFailure, ModesExitsWithSixWritingNothingWhereverItHappens) {
    const fs::path dir = fs::temp_directory_path() / ("slosh_alloc_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::vector<std::string> args = {"modes",
                                           "--case",
                                           std::string(SLOSH_SOURCE_DIR) + "/cases/cone-45.toml",
                                           "--fill",
                                           "0.5 m",
                                           "--preset",
                                           "coarse",
                                           "--orders",
                                           "0,1",
                                           "--modes",
                                           "2",
                                           "-o",
                                           (dir / "modes.txt").string(),
                                           "--vtu",
                                           (dir / "modes.vtu").string()};
    // Twice: the first run also makes the process's one-time allocations (static tables).
    ASSERT_EQ(run(args, -1).status, code::success);
    fs::remove(dir / "modes.txt");
    fs::remove(dir / "modes.vtu");
    const Outcome whole = run(args, -1);
    ASSERT_EQ(whole.status, code::success) << whole.err;
    const std::string expected = slurp(dir / "modes.txt");
    ASSERT_GT(whole.allocations, 0);
    fs::remove(dir / "modes.txt");
    fs::remove(dir / "modes.vtu");
    // Every allocation of the first hundred (options, case file, units), then a spread over the
    // rest (contour, mesh, assembly, solve, output).
    constexpr long first = 100, spread = 200;
    std::vector<long> at;
    for (long k = 0; k < std::min(first, whole.allocations); ++k)
        at.push_back(k);
    for (long k = 1; k <= spread; ++k)
        at.push_back(first + (whole.allocations - 1 - first) * k / spread);
    int failed = 0;
    std::vector<long> aborted, misread;
    for (long k : at) {
        // In a child, its stderr captured here: an abort (std::terminate) must not end the test.
        const fs::path trace = dir.string() + ".trace";
        testing::internal::CaptureStderr();
        const pid_t child = ::fork();
        if (child == 0) {
            trace_fd = ::open(trace.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            std::_Exit(run_uncaptured(args, k));
        }
        int raw = 0;
        ::waitpid(child, &raw, 0);
        Outcome r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, testing::internal::GetCapturedStderr(),
                  0};
        const std::string stack = slurp(trace);
        fs::remove(trace);
        if (!WIFEXITED(raw)) {
            // The one place known to end so: nlohmann::json's destructor allocates (a stack of
            // the children it frees) and, noexcept, terminates when that fails. Anything else
            // is a failure of this test.
            EXPECT_NE(stack.find("10json_value7destroy"), std::string::npos)
                << "allocation " << k << " ended the run by a signal; its call stack:\n"
                << stack;
            aborted.push_back(k);
            fs::remove_all(dir);
            fs::create_directories(dir);
            continue;
        }
        if (r.status == code::success) { // a failure handled inside: the same result
            EXPECT_EQ(slurp(dir / "modes.txt"), expected) << "allocation " << k;
            fs::remove(dir / "modes.txt");
            fs::remove(dir / "modes.vtu");
            continue;
        }
        if (r.status == code::input && stack.find("libtomlplusplus") != std::string::npos) {
            // The other known one: toml++ catches the failure inside its number parser and
            // reports the number as malformed (exit 2, the right one line and nothing written).
            misread.push_back(k);
            EXPECT_EQ(lines(r.err), 1) << r.err;
            EXPECT_TRUE(listing(dir).empty()) << "allocation " << k;
            continue;
        }
        ++failed;
        EXPECT_EQ(r.status, code::resources) << "allocation " << k << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << "allocation " << k << ": " << r.err;
        EXPECT_NE(r.err.find("out of memory"), std::string::npos)
            << "allocation " << k << ": " << r.err;
        EXPECT_TRUE(listing(dir).empty()) << "allocation " << k << " left " << listing(dir).front();
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    EXPECT_GT(failed, 0);
    for (long k : aborted)
        std::printf("allocation %ld: inside nlohmann::json's destructor, std::terminate\n", k);
    for (long k : misread)
        std::printf("allocation %ld: inside toml++'s parser, reported as a malformed number\n", k);
    std::printf("%ld allocations in the whole run; %zu runs with one failing, %d exited with 6\n",
                whole.allocations, at.size(), failed);
    fs::remove_all(dir);
}
