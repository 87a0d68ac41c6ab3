// The sign-off table as a reviewer meets it: the LWT LO2 report rendered by headless Chromium in
// a 1400 x 900 window. The first table of the page is the sign-off table, it ends above the fold,
// and every count, largest deviation and finding in it is the one a reader recomputes from
// data/table_rows.csv (data/damping.csv) by the rule the report states.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "lwt_report.hpp"
#include "report_support.hpp"
#include "signoff_counts.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;

namespace {

// The text of an HTML fragment without its tags.
std::string text_of(const std::string& html) {
    return std::regex_replace(html, std::regex("<[^>]*>"), "");
}

struct SignoffCells {
    std::string key;
    std::vector<std::string> cells;
};

// The rows of the table that starts at `at` in the serialised DOM.
std::vector<SignoffCells> table_rows(const std::string& dom, std::size_t at) {
    std::vector<SignoffCells> rows;
    const std::size_t end = dom.find("</table>", at);
    static const std::regex row("<tr data-column=\"([a-z_]+)\">(.*?)</tr>");
    static const std::regex cell("<td>(.*?)</td>");
    const std::string table = dom.substr(at, end - at);
    for (std::sregex_iterator r(table.begin(), table.end(), row), stop; r != stop; ++r) {
        SignoffCells s{(*r)[1], {}};
        const std::string body = (*r)[2];
        for (std::sregex_iterator c(body.begin(), body.end(), cell); c != stop; ++c)
            s.cells.push_back(text_of((*c)[1]));
        rows.push_back(std::move(s));
    }
    return rows;
}

} // namespace

TEST(ReportSignoff, FirstTableAboveTheFoldWithTheCountsOfTheData) {
    if (!slosh::test::chromium_installed())
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
    const fs::path& dir = slosh::test::lwt_lo2_report();
    slosh::test::ScratchDir scratch("signoff_dom");
    // The page as written, and a script of the test's own that records, once the page is laid
    // out, where the sign-off table ends.
    std::string html = slosh::test::slurp((dir / "report.html").string());
    const std::size_t body_end = html.rfind("</body>");
    ASSERT_NE(body_end, std::string::npos);
    html.insert(body_end, "<script>window.addEventListener('load',function(){var "
                          "t=document.getElementById('signoff');document.body.setAttribute("
                          "'data-signoff-bottom',t?Math.ceil(t.getBoundingClientRect().bottom):-1)"
                          ";});</script>");
    std::ofstream(scratch.path / "page.html") << html;
    const std::string cmd = "timeout 180 chromium --headless --no-sandbox --disable-gpu "
                            "--no-first-run --window-size=1400,900 --virtual-time-budget=10000 "
                            "--user-data-dir=" +
                            (scratch.path / "profile").string() + " --dump-dom 'file://" +
                            (scratch.path / "page.html").string() + "' > " +
                            (scratch.path / "dom.html").string() + " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string dom = slosh::test::slurp((scratch.path / "dom.html").string());

    // Before any other table, and above the fold.
    const std::size_t first = dom.find("<table");
    ASSERT_NE(first, std::string::npos) << dom.substr(0, 300);
    const std::string signoff = "<table id=\"signoff\"";
    EXPECT_EQ(dom.compare(first, signoff.size(), signoff), 0) << dom.substr(first, 80);
    // (A plain search: the inline images make the page megabytes long, too long for std::regex.)
    const std::string attribute = "data-signoff-bottom=\"";
    const std::size_t bottom_at = dom.find(attribute);
    ASSERT_NE(bottom_at, std::string::npos);
    const int bottom = std::stoi(dom.substr(bottom_at + attribute.size(), 8));
    EXPECT_GT(bottom, 0);
    EXPECT_LE(bottom, 900) << "the sign-off table ends below the fold";

    // Every compared column, its counts and finding recomputed from the data.
    const auto data = slosh::verify::read_csv((dir / "data/table_rows.csv").string());
    const auto rows = table_rows(dom, first);
    std::vector<std::string> keys;
    for (const auto& r : rows) {
        SCOPED_TRACE(r.key);
        keys.push_back(r.key);
        ASSERT_EQ(r.cells.size(), 7u);
        if (r.key == "damping") {
            const auto damping = slosh::verify::read_csv((dir / "data/damping.csv").string());
            EXPECT_NE(r.cells[1].find("(" + std::to_string(damping.rows.size()) + " rows)"),
                      std::string::npos)
                << r.cells[1];
            continue;
        }
        const auto c = slosh::test::recount(data, r.key);
        ASSERT_GT(c.compared, 100);
        const std::string of = " of " + std::to_string(c.compared) + " rows";
        EXPECT_EQ(r.cells[1], std::to_string(c.within) + of);
        EXPECT_EQ(r.cells[2], std::to_string(c.within_error) + of);
        EXPECT_EQ(r.cells[6], c.finding);
        // The largest deviation at the table's decimals it is printed with (at least 4 digits).
        std::smatch number;
        ASSERT_TRUE(std::regex_search(r.cells[3], number, std::regex("-?[0-9.]+(e[-+][0-9]+)?")));
        const double shown = std::stod(number[0]);
        EXPECT_NEAR(shown, c.worst, 5e-4 * std::abs(c.worst)) << r.cells[3];
        // Its consequence carries a unit.
        EXPECT_TRUE(std::regex_search(r.cells[5], std::regex(" (Hz|lbf|lbf in|N|N m) ")))
            << r.cells[5];
    }
    EXPECT_EQ(keys, (std::vector<std::string>{"lambda_fcs", "lambda_gnc", "slosh_mass",
                                              "slosh_xcg_from_surface", "damping"}));
    // The user guide quotes these counts ("slosh report", the sign-off table).
    std::string guide = slosh::test::slurp(std::string(SLOSH_SOURCE_DIR) + "/docs/user-guide.md");
    guide = std::regex_replace(guide, std::regex("\\s+"), " ");
    std::string quoted = "On the LWT LO2 case the rows within tolerance are:";
    for (const auto& [key, label] : std::vector<std::pair<std::string, std::string>>{
             {"lambda_fcs", "FCS lambda"},
             {"lambda_gnc", "GN&C lambda"},
             {"slosh_mass", "slosh mass"},
             {"slosh_xcg_from_surface", "slosh XCG"}}) {
        const auto c = slosh::test::recount(data, key);
        quoted += std::string(key == "lambda_fcs" ? " " : ", ") + label + " " +
                  std::to_string(c.within) + " of " + std::to_string(c.compared);
    }
    EXPECT_NE(guide.find(quoted), std::string::npos) << quoted;
    // The overall finding and the reviewer's list follow the table.
    EXPECT_NE(dom.find("Overall finding:", first), std::string::npos);
    EXPECT_NE(dom.find("For the reviewer to look at:", first), std::string::npos);
}
