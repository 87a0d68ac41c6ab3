// Every number of the text output of modes, cases --show and layers carries its unit, in the
// unit system asked for, on an inch case and on a metre case: a number is followed by a unit of
// that system, or is a count or an index (the word says which), or sits in a table column whose
// header names its unit in brackets.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <utility>

#include "../cli_support.hpp"

using namespace slosh;

namespace {

const std::regex number(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");

std::string strip(std::string t) {
    while (!t.empty() && std::string("(,;:").find(t.front()) != std::string::npos)
        t.erase(0, 1);
    while (!t.empty() && std::string("),;:").find(t.back()) != std::string::npos)
        t.pop_back();
    return t;
}

std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> t;
    for (std::string w; in >> w;)
        t.push_back(strip(w));
    return t;
}

bool is_number(const std::string& t) {
    return std::regex_match(t, number);
}

// Units of each system (and those of every system: Hz, rad/s, %, dimensionless [-]).
std::set<std::string> units_of(const std::string& system) {
    std::set<std::string> u = {"Hz", "rad/s", "%"};
    if (system == "us")
        u.insert({"in", "ft^3", "slug", "ft/s^2", "lb/ft^3", "lbf", "slug ft^2"});
    else
        u.insert({"m", "m^3", "kg", "m/s^2", "kg/m^3", "N", "kg m^2"});
    return u;
}

// Words that make the number next to them a count or an index, not a physical quantity.
const std::set<std::string> counts_after = {"triangles", "unknowns", "segments", "rows",
                                            "left",      "layers",   "volume",   "modes"};
const std::set<std::string> index_before = {"mode", "row", "line",  "segment", "layer",
                                            "m",    "n",   "order", "eq.",     "eqs."};
// Dimensionless quantities, named before their value.
const std::set<std::string> dimensionless_before = {"lambda"};

// Fails on a number with no unit (or a unit of the other system); returns the numbers checked.
int check(const std::string& text, const std::string& system, const std::string& what) {
    const auto units = units_of(system);
    std::istringstream in(text);
    std::vector<std::string> header; // the last table header: column names with [unit]
    int checked = 0;
    bool title = true;
    for (std::string line; std::getline(in, line);) {
        // The first line is the case's name and description, free text from the case file.
        if (std::exchange(title, false))
            continue;
        // Table findings of cases --show quote the published table in its own units (its column
        // names say which); they are the table's words, not the tool's output units.
        if (std::regex_search(line, std::regex(R"(^  (left out|corrected|gap|volume):)")))
            continue;
        const auto t = tokens(line);
        if (t.empty())
            continue;
        const bool row = std::all_of(t.begin(), t.end(), is_number);
        if (row) {
            // Columns: bracketed units, or the index columns m and n.
            int columns = 0;
            for (const auto& h : header) {
                if (h == "m" || h == "n")
                    ++columns;
                if (h.front() == '[' && h.back() == ']') {
                    ++columns;
                    const std::string u = h.substr(1, h.size() - 2);
                    if (u != "-" && u.rfind("1/", 0) != 0)
                        EXPECT_TRUE(units.count(u))
                            << what << ": column unit [" << u << "] in " << system;
                    else if (u.rfind("1/", 0) == 0)
                        EXPECT_TRUE(units.count(u.substr(2)))
                            << what << ": column unit [" << u << "] in " << system;
                }
            }
            EXPECT_EQ(static_cast<int>(t.size()), columns)
                << what << ": row '" << line << "' under a header with " << columns
                << " unit columns";
            checked += static_cast<int>(t.size());
            continue;
        }
        if (line.find('[') != std::string::npos)
            header = t;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (!is_number(t[i]))
                continue;
            ++checked;
            const std::string next = i + 1 < t.size() ? t[i + 1] : "";
            const std::string two = i + 2 < t.size() ? next + " " + t[i + 2] : "";
            const std::string prev = i > 0 ? t[i - 1] : "";
            const bool ok = units.count(next) || units.count(two) || counts_after.count(next) ||
                            index_before.count(prev) || dimensionless_before.count(prev) ||
                            (prev == "=" && i > 1 && index_before.count(t[i - 2]));
            EXPECT_TRUE(ok) << what << " (" << system << "): '" << t[i]
                            << "' has no unit of the system in: " << line;
        }
    }
    return checked;
}

void check_run(const std::string& args, const std::string& system) {
    const auto r = test::run_slosh(args + " --units " + system);
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_GT(check(r.out, system, args), 5) << r.out;
}

} // namespace

TEST(TextUnits, EveryNumberOfModesCasesAndLayersHasItsUnit) {
    for (const char* system : {"si", "us"}) {
        check_run("modes --case cases/et-lwt-lo2.toml --fill '300 in' --fill '50 %' --preset "
                  "coarse --modes 2 --orders 0,1",
                  system);
        check_run("modes --case cases/cylinder-flat.toml --fill '1 m' --preset coarse --modes 2",
                  system);
        check_run("cases --show cases/et-lwt-lo2.toml", system);
        check_run("cases --show cases/cylinder-flat.toml", system);
        check_run("layers --case cases/et-lwt-lo2.toml --fill '300 in' --layers 4 --modes 2 "
                  "--preset coarse",
                  system);
        check_run("layers --case cases/cylinder-flat.toml --fill '1 m' --layers 4 --modes 2 "
                  "--preset coarse",
                  system);
    }
}

// The checker itself: a bare number, or a number in the other system's unit, fails it.
TEST(TextUnits, TheCheckerCatchesAMissingUnit) {
    ::testing::TestPartResultArray failures;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ALL_THREADS, &failures);
        check("title\nfill h = 12.5, radius 3 in\n", "us", "bare");
        check("title\nradius 3 m\n", "us", "other system");
    }
    EXPECT_EQ(failures.size(), 2);
}
