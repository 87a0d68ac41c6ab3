// The vehicle report as a reviewer reads it (issue 32, item 10): in headless Chromium the summary
// table comes before any other, its frequencies and error bars those of the same run's CSV
// rounded together; the sections are numbered without gaps; printed with --pdf and read with
// pdftotext, page 1 holds the summary; its running text reads as text; no file is empty.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "../cli_support.hpp"
#include "digit_checks.hpp"
#include "lwt_report.hpp"
#include "report_support.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;
using slosh::test::run_slosh;
using slosh::test::ScratchDir;
using slosh::test::slurp;

namespace {

// The example vehicle on the coarse tank meshes, every representation, three modes each (the
// frozen liquid's bending modes against fem's: slosh's effect on them).
const std::string example =
    "vehicle --model cases/vehicles/example.toml --preset coarse --liquid all --modes 3 ";

std::string dump_dom(const fs::path& html, const fs::path& scratch) {
    const fs::path dom = scratch / "dom.html";
    const std::string cmd =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync "
        "--user-data-dir=" +
        (scratch / "profile").string() + " --virtual-time-budget=10000 --dump-dom 'file://" +
        html.string() + "' > " + dom.string() + " 2>/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return slurp(dom.string());
}

std::string text_of(std::string html) {
    html = std::regex_replace(html, std::regex("<[^>]*>"), "");
    for (auto [from, to] :
         {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
        for (std::size_t at; (at = html.find(from)) != std::string::npos;)
            html.replace(at, from.size(), to);
    return html;
}

struct Printed {
    fs::path dir;
    slosh::verify::CsvTable csv;
};

// One run writing the report (with --pdf where Chromium is installed) and the CSV.
const Printed& printed() {
    static const ScratchDir scratch("vehicle_report_print");
    static const Printed p = [] {
        Printed r{scratch.path / "report", {}};
        const fs::path csv = scratch.path / "modes.csv";
        const auto run =
            run_slosh(example + "--format csv -o " + csv.string() + " --report " + r.dir.string() +
                      (slosh::test::chromium_installed() ? " --pdf" : ""));
        EXPECT_EQ(run.status, 0) << run.err;
        r.csv = slosh::verify::read_csv(csv.string());
        return r;
    }();
    return p;
}

} // namespace

TEST(VehicleReportPrint, SummaryComesFirstWithTheFrequenciesOfTheRun) {
    if (!slosh::test::chromium_installed())
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
    const Printed& p = printed();
    const ScratchDir scratch("vehicle_report_dom");
    const std::string dom = dump_dom(p.dir / "vehicle.html", scratch.path);
    const std::size_t first_table = dom.find("<table");
    ASSERT_NE(first_table, std::string::npos);
    EXPECT_TRUE(dom.substr(first_table).starts_with("<table class=\"signoff\" id=\"summary\">"))
        << dom.substr(first_table, 80);
    // Only the summary's heading comes before it.
    const std::string before = dom.substr(0, first_table);
    EXPECT_TRUE(std::regex_search(before, std::regex("<h2[^>]*>1\\. Summary</h2>")))
        << before.substr(before.size() > 400 ? before.size() - 400 : 0);
    static const std::regex h2_open("<h2");
    EXPECT_EQ(std::distance(std::sregex_iterator(before.begin(), before.end(), h2_open),
                            std::sregex_iterator()),
              1);

    // Its cells: "f ± e (bending|slosh)" or "f (…)" without an estimate, per mode and liquid,
    // against the CSV's frequency_hz and frequency_error_hz.
    const std::string table =
        dom.substr(first_table, dom.find("</table>", first_table) - first_table);
    std::vector<std::string> liquids;
    static const std::regex th("<th>([a-z]+) \\(");
    for (std::sregex_iterator m(table.begin(), table.end(), th), stop; m != stop; ++m)
        liquids.push_back((*m)[1]);
    ASSERT_EQ(liquids, (std::vector<std::string>{"fem", "lagrangian", "analog", "frozen"}));
    const auto& csv = p.csv;
    const std::size_t c_liquid = csv.column("liquid"), c_mode = csv.column("mode"),
                      c_f = csv.column("frequency_hz"), c_e = csv.column("frequency_error_hz");
    static const std::regex tr("<tr><td>([0-9]+)</td>(.*?)</tr>"), td("<td>(.*?)</td>");
    static const std::regex cell("(-?[0-9.]+)(?: \u00b1 (&lt;)?([0-9.]+))? \\((bending|slosh)\\)");
    int checked = 0, with_error = 0;
    for (std::sregex_iterator r(table.begin(), table.end(), tr), stop; r != stop; ++r) {
        const std::string mode = (*r)[1], cells = (*r)[2];
        std::size_t k = 0;
        for (std::sregex_iterator c(cells.begin(), cells.end(), td); c != stop; ++c, ++k) {
            ASSERT_LT(k, liquids.size());
            const std::string text = (*c)[1];
            std::smatch m;
            ASSERT_TRUE(std::regex_match(text, m, cell)) << text;
            std::size_t row = csv.rows.size();
            for (std::size_t i = 0; i < csv.rows.size(); ++i)
                if (csv.rows[i][c_liquid] == liquids[k] && csv.rows[i][c_mode] == mode)
                    row = i;
            ASSERT_LT(row, csv.rows.size()) << liquids[k] << " mode " << mode;
            const double f = csv.number(row, c_f);
            const int decimals = slosh::test::printed_decimals(m[1]);
            EXPECT_LE(std::abs(std::stod(m[1]) - f), 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9))
                << text;
            if (csv.rows[row][c_e].empty()) {
                EXPECT_FALSE(m[3].matched) << "an error bar the CSV does not have: " << text;
            } else {
                ASSERT_TRUE(m[3].matched) << "no error bar: " << text;
                ++with_error;
                EXPECT_EQ(slosh::test::printed_decimals(m[3]), decimals) << text;
                if (!m[2].matched)
                    EXPECT_LE(std::abs(std::stod(m[3]) - csv.number(row, c_e)),
                              0.5 * std::pow(10.0, -decimals) * (1 + 1e-9))
                        << text;
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 12); // 3 modes x 4 liquids
    EXPECT_GT(with_error, 0);
    // The summary names slosh's largest effect on the bending modes.
    EXPECT_NE(dom.find("Slosh on the bending modes: the largest effect is on bending mode"),
              std::string::npos);
}

TEST(VehicleReportPrint, SectionsAreNumberedWithoutGaps) {
    const std::string html = slurp((printed().dir / "vehicle.html").string());
    static const std::regex h2("<h2[^>]*>([^<]*)</h2>");
    std::vector<std::string> numbers;
    for (std::sregex_iterator m(html.begin(), html.end(), h2), stop; m != stop; ++m) {
        const std::string t = (*m)[1];
        numbers.push_back(t.starts_with("Appendix ") ? t.substr(9, 1) : t.substr(0, t.find('.')));
    }
    ASSERT_GE(numbers.size(), 6u);
    int main = 0;
    char appendix = 'A';
    for (const auto& n : numbers) {
        if (std::isdigit(static_cast<unsigned char>(n[0]))) {
            EXPECT_EQ(n, std::to_string(++main)) << html.substr(0, 200);
            EXPECT_EQ(appendix, 'A') << "a main section after an appendix";
        } else {
            EXPECT_EQ(n, std::string(1, appendix++));
        }
    }
}

TEST(VehicleReportPrint, PrintsWithTheSummaryOnPageOne) {
    if (!slosh::test::chromium_installed())
        GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it)";
    ASSERT_EQ(std::system("pdftotext -v >/dev/null 2>&1"), 0)
        << "pdftotext is not installed (Debian package poppler-utils; scripts/setup.sh)";
    const Printed& p = printed();
    const fs::path pdf = p.dir / "vehicle.pdf";
    ASSERT_TRUE(fs::exists(pdf));
    const ScratchDir scratch("vehicle_report_pdf");
    const fs::path text = scratch.path / "vehicle.txt";
    ASSERT_EQ(std::system(("pdftotext '" + pdf.string() + "' '" + text.string() + "'").c_str()), 0);
    const std::string all = slurp(text.string());
    const std::string page1 = all.substr(0, all.find('\f'));
    EXPECT_NE(page1.find("1. Summary"), std::string::npos) << page1.substr(0, 400);
    EXPECT_NE(page1.find("Coupled frequencies [Hz]"), std::string::npos);
    // The first fem frequency as the summary prints it.
    const std::string html = slurp((p.dir / "vehicle.html").string());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(html, m, std::regex("<tr><td>1</td><td>([0-9.]+)")));
    EXPECT_NE(page1.find(m[1].str()), std::string::npos) << m[1];
    // Every mode-shape figure printed: one page or more after the main body.
    EXPECT_GT(std::count(all.begin(), all.end(), '\f'), 2);
}

TEST(VehicleReportPrint, RunningTextReadsAsTextAndNoFileIsEmpty) {
    const Printed& p = printed();
    const std::string html = slurp((p.dir / "vehicle.html").string());
    std::string prose;
    static const std::regex para("<(p|li)>(.*?)</\\1>");
    for (std::sregex_iterator m(html.begin(), html.end(), para), stop; m != stop; ++m)
        prose += text_of((*m)[2]) + "\n";
    ASSERT_GT(prose.size(), 2000u);
    slosh::test::expect_plain_prose(prose, "vehicle.html");
    EXPECT_GT(slosh::test::expect_consistent_pairs(html, "\u00b1", "vehicle.html"), 3);
    for (const auto& e : fs::recursive_directory_iterator(p.dir))
        if (e.is_regular_file())
            EXPECT_GT(e.file_size(), 0u) << e.path();
}

TEST(VehicleReportPrint, PdfWithoutReportIsAOneLineError) {
    const auto r = run_slosh(example + "--pdf");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("--pdf needs --report"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}
