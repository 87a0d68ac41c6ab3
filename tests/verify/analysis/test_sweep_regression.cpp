// Results before and after a change of the discretisation (issue 17): the sweeps of a fixed set
// of runs, made by an earlier build (tests/verify/analysis/data/sweep-2ec05d3/README.md), against
// the current `slosh sweep`. Each value's error estimate bounds its own true error, so two runs
// of the same quantity on different meshes may differ by at most the sum of their estimates;
// values the change did not touch agree to 1e-12 relative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../cli_support.hpp"
#include "verify/tables/csv_table.hpp"

using namespace slosh;

namespace {

// Round-off between two builds of the same arithmetic (a reordered sum, another compiler).
constexpr double unchanged = 1e-12;

struct FixedRun {
    const char* tank;
    const char* fills;
};

// The estimate's column of a value column: "<name>_error" with the unit suffix kept
// ("slosh_mass_kg" -> "slosh_mass_error_kg"), "lambda" -> "lambda_error".
std::string error_column(const std::string& name, const std::vector<std::string>& header) {
    for (std::size_t cut = name.size(); cut > 0; --cut) {
        if (cut != name.size() && name[cut] != '_')
            continue;
        const std::string candidate = name.substr(0, cut) + "_error" + name.substr(cut);
        if (std::find(header.begin(), header.end(), candidate) != header.end())
            return candidate;
    }
    return {};
}

} // namespace

TEST(SweepRegression, ValuesAgreeWithTheEarlierBuildWithinTheirErrorEstimates) {
    const std::string data =
        std::string(SLOSH_SOURCE_DIR) + "/tests/verify/analysis/data/sweep-2ec05d3/";
    const FixedRun runs[] = {{"cylinder-flat", "0.5 m,1 m,2 m"},
                             {"sphere", "-0.4 m,0.4 m"},
                             {"cone-45", "0.5 m,1.5 m"},
                             {"cylinder-hemispherical-bottom", "1 m"},
                             {"overhang", "1.3 m"},
                             {"et-lwt-lo2", "20 in,300 in,560 in"}};
    int compared = 0, identical = 0;
    double worst = 0; // largest difference as a fraction of the sum of the estimates
    std::string worst_at;
    for (const auto& run : runs) {
        const test::TempFile now("", ".csv");
        const auto r = test::run_slosh("sweep --case cases/" + std::string(run.tank) +
                                       ".toml --fills '" + run.fills + "' -q -o " + now.path);
        ASSERT_EQ(r.status, 0) << run.tank << ": " << r.err;
        const auto before = verify::read_csv(data + run.tank + ".csv");
        const auto after = verify::read_csv(now.path);
        // Every column of the earlier build is still there by its name (the mode-1 names of
        // that release are aliases now, docs/user-guide.md "Column names"); new ones are added.
        for (const auto& name : before.header)
            ASSERT_NE(std::find(after.header.begin(), after.header.end(), name), after.header.end())
                << run.tank << ": the sweep lost its column " << name;
        ASSERT_EQ(before.rows.size(), after.rows.size()) << run.tank;
        for (std::size_t k = 0; k < before.header.size(); ++k) {
            const std::string& name = before.header[k];
            const std::string err = error_column(name, before.header);
            if (err.empty())
                continue; // volumes, counts, derived values: their sources are compared
            const std::size_t ke = before.column(err), ka = after.column(name),
                              kae = after.column(err);
            for (std::size_t i = 0; i < before.rows.size(); ++i) {
                double a = 0, b = 0, ea = 0, eb = 0;
                std::string why;
                const bool in_before = before.number(i, k, a, why) && before.number(i, ke, ea, why);
                const bool in_after = after.number(i, ka, b, why) && after.number(i, kae, eb, why);
                ASSERT_EQ(in_before, in_after) << run.tank << " row " << i + 1 << " " << name;
                if (!in_before)
                    continue; // an empty field (a mode the fill does not have) in both
                const double bound = ea + eb;
                const double d = std::abs(a - b);
                ++compared;
                if (d <= unchanged * std::abs(a)) {
                    ++identical;
                    continue;
                }
                EXPECT_LE(d, bound)
                    << run.tank << " row " << i + 1 << " " << name << ": before " << a << ", after "
                    << b << ", estimates " << ea << " and " << eb;
                if (bound > 0 && d / bound > worst)
                    worst = d / bound,
                    worst_at = std::string(run.tank) + " row " + std::to_string(i + 1) + " " + name;
            }
        }
    }
    std::printf("%d values compared, %d unchanged (1e-12), the others within the sum of their "
                "estimates: largest difference %.3g of that sum (%s)\n",
                compared, identical, worst, worst_at.c_str());
    EXPECT_GT(compared, 100);
}
