// The digits of the LWT LO2 report (issue 32, item 7): the FEM values of the per-row tables with
// the digits their error bar gives, recomputed from data/table_rows.csv; the table's values with
// the digits of the table file itself; value and error rounded together wherever the report
// writes "±"; running text without exponents, with thousands separators, with singulars after 1.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

#include "digit_checks.hpp"
#include "lwt_report.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;

namespace {

// The cells of each row of the HTML table with this id.
std::vector<std::vector<std::string>> table_rows(const std::string& html, const std::string& id) {
    std::vector<std::vector<std::string>> rows;
    const std::size_t start = html.find("<table id='" + id + "'>");
    EXPECT_NE(start, std::string::npos) << id;
    if (start == std::string::npos)
        return rows;
    const std::string table = html.substr(start, html.find("</table>", start) - start);
    static const std::regex tr("<tr>(.*?)</tr>"), td("<td>(.*?)</td>");
    for (std::sregex_iterator r(table.begin(), table.end(), tr), stop; r != stop; ++r) {
        const std::string row = (*r)[1];
        std::vector<std::string> cells;
        for (std::sregex_iterator c(row.begin(), row.end(), td); c != stop; ++c)
            cells.push_back((*c)[1]);
        if (!cells.empty())
            rows.push_back(cells);
    }
    return rows;
}

double half_unit(const std::string& printed) {
    return 0.5 * std::pow(10.0, -slosh::test::printed_decimals(printed));
}

} // namespace

// Appendix A's lambda and slosh-mass columns against the data and the table file: the FEM value
// rounded at its error's second significant digit (to 8 significant digits at most), the table's
// value as the table file writes it.
TEST(ReportDigits, PerRowTablesFollowTheErrorBarAndTheTableFile) {
    const fs::path& dir = slosh::test::lwt_lo2_report();
    const std::string html = slosh::test::slurp((dir / "report.html").string());
    const auto data = slosh::verify::read_csv((dir / "data/table_rows.csv").string());
    const auto table =
        slosh::verify::read_csv(std::string(SLOSH_SOURCE_DIR) + "/tables/lwt-lo2-slosh.csv");
    std::map<std::string, std::size_t> table_row; // row number -> index in the table file
    for (std::size_t k = 0; k < table.rows.size(); ++k)
        table_row[table.rows[k][table.column("row")]] = k;
    const std::size_t row_col = data.column("table_row");
    struct Group {
        const char* html_table;
        std::size_t first_cell; // the table value's cell; FEM ± error the next
        const char *table_file, *fem, *error;
    };
    // Cells: row, source line, h, region, flag, V table, V FEM, V diff, then per column table,
    // FEM ± error, diff, pass (first table); row, h, region, flag, then the same (second).
    for (const Group& gr : {Group{"fills", 8, "lambda_fcs", "fem_lambda", "fem_lambda_error"},
                            Group{"fills-masses", 4, "slosh_mass_slug", "fem_slosh_mass_slug",
                                  "fem_slosh_mass_error_slug"}}) {
        const auto rows = table_rows(html, gr.html_table);
        ASSERT_EQ(rows.size(), data.rows.size()) << gr.html_table;
        int below = 0;
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const auto& cells = rows[k];
            ASSERT_GT(cells.size(), gr.first_cell + 1);
            const std::string at = std::string(gr.html_table) + " row " + cells[0];
            // The table's value: the table file's text.
            const auto it = table_row.find(data.rows[k][row_col]);
            ASSERT_NE(it, table_row.end()) << at;
            EXPECT_EQ(cells[gr.first_cell], table.rows[it->second][table.column(gr.table_file)])
                << at;
            // The FEM's: "value &plusmn; error", both within half a unit of their last digit of
            // the data's full-precision numbers.
            static const std::regex pm("(-?[0-9.]+) &plusmn; (<|&lt;)?([0-9.]+)");
            std::smatch m;
            const std::string& cell = cells[gr.first_cell + 1];
            ASSERT_TRUE(std::regex_match(cell, m, pm)) << at << ": " << cell;
            const double fem = data.number(k, data.column(gr.fem)),
                         error = data.number(k, data.column(gr.error));
            EXPECT_LE(std::abs(std::stod(m[1]) - fem), half_unit(m[1]) * (1 + 1e-9)) << at;
            EXPECT_EQ(slosh::test::printed_decimals(m[1]), slosh::test::printed_decimals(m[3]))
                << at << ": " << cell;
            if (!m[2].matched) {
                EXPECT_LE(std::abs(std::stod(m[3]) - error), half_unit(m[3]) * (1 + 1e-9)) << at;
                // Two digits, or one where the value's 8 digits end above the error's second.
                const int digits = slosh::test::printed_significant(m[3]);
                if (slosh::test::value_significant(m[1]) < 8)
                    EXPECT_EQ(digits, 2) << at << ": " << cell;
                else
                    EXPECT_TRUE(digits == 1 || digits == 2) << at << ": " << cell;
            } else {
                // Below the value's last digit: the value has its 8 significant digits.
                EXPECT_LT(error, std::stod(m[3])) << at;
                ++below;
            }
        }
        // The rule that caps the digits is taken somewhere, and not everywhere.
        EXPECT_LT(below, static_cast<int>(rows.size())) << gr.html_table;
    }
}

// Every "±" of the report, in tables and text, pairs digits that agree.
TEST(ReportDigits, EveryValueAndErrorAreRoundedTogether) {
    const fs::path& dir = slosh::test::lwt_lo2_report();
    const std::string html = slosh::test::slurp((dir / "report.html").string());
    const std::string md = slosh::test::slurp((dir / "report.md").string());
    // Appendix A (2 x 116 rows with a table value of each of its 4 columns), the findings.
    EXPECT_GT(slosh::test::expect_consistent_pairs(html, "(?:&plusmn;|\u00b1)", "report.html"),
              400);
    // The Markdown tables give value and error in cells of their own; its text writes "±".
    EXPECT_GT(slosh::test::expect_consistent_pairs(md, "\u00b1", "report.md"), 3);
}

// The running text of report.md: no "1.506e+04 lbf", no "15060 lbf", no "1 rows".
TEST(ReportDigits, RunningTextReadsAsText) {
    const fs::path& dir = slosh::test::lwt_lo2_report();
    const std::string md = slosh::test::slurp((dir / "report.md").string());
    const std::string prose = slosh::test::markdown_prose(md);
    ASSERT_GT(prose.size(), 10000u);
    slosh::test::expect_plain_prose(prose, "report.md");
    // The sign-off's consequences are in a table, but are sentences.
    static const std::regex consequence("slosh force (-?[0-9,.]+) lbf");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(md, m, consequence));
    EXPECT_TRUE(std::regex_match(m[1].str(), std::regex("-?[0-9]{1,3}(,[0-9]{3})*(\\.[0-9]+)?")))
        << m[0];
}
