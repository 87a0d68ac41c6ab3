// slosh report: complete and self-contained; for every fill the FEM lambda with its error and
// the table's value; every image loads in a real browser (when Chromium is installed).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <unistd.h>

#include "../cli_support.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;

namespace {
// Each test runs in its own process under ctest: one folder per process.
const fs::path report_dir =
    fs::temp_directory_path() / ("slosh_test_report_" + std::to_string(::getpid()));

// Built once for the suite (coarse, to keep the test short).
const std::string& report_html() {
    static const std::string html = [] {
        fs::remove_all(report_dir);
        const auto r = slosh::test::run_slosh(
            "report --case cases/et-lwt-lo2.toml --preset coarse -o " + report_dir.string());
        EXPECT_EQ(r.status, 0) << r.err;
        return slosh::test::slurp((report_dir / "report.html").string());
    }();
    return html;
}
} // namespace

TEST(Report, IsCompleteAndSelfContained) {
    const std::string& html = report_html();
    ASSERT_FALSE(html.empty());
    for (const char* f : {"report.md", "data/sweep.csv", "data/sweep.json", "data/comparison.csv",
                          "data/convergence.csv", "data/table_findings.csv",
                          "data/surface_modes.csv", "figures/lambda.png", "figures/mesh.png",
                          "figures/potential.png", "figures/contour.png", "figures/lambda.gp"})
        EXPECT_TRUE(fs::exists(report_dir / f) && fs::file_size(report_dir / f) > 0) << f;
    // Offline: every image is inline, nothing is fetched. (Plain search: the inline images are
    // megabytes long, too long for std::regex's recursion.)
    int images = 0;
    for (std::size_t at = html.find("<img "); at != std::string::npos;
         at = html.find("<img ", at + 1), ++images) {
        const std::size_t src = html.find("src='", at);
        ASSERT_NE(src, std::string::npos);
        EXPECT_EQ(html.compare(src + 5, 22, "data:image/png;base64,"), 0);
    }
    EXPECT_EQ(images, 13);
    EXPECT_EQ(html.find("http"), std::string::npos);
    for (const char* section :
         {"Conclusions", "Inputs", "Mesh and mode shapes", "Fill sweeps", "Values at every fill",
          "Higher modes", "Convergence study", "Table validation", "CGAL", "Eigen", "Spectra",
          "CHOLMOD", "Table 3.3.1.2.1", "observed order"})
        EXPECT_NE(html.find(section), std::string::npos) << section;
    // The table's systematic finding and the legacy summary are in the conclusions.
    EXPECT_NE(html.find("beyond 10 %"), std::string::npos);
}

// For any fill: the FEM lambda with its error estimate and the table's value, in one row.
TEST(Report, EveryFillShowsFemLambdaWithErrorAndTheTableValue) {
    const std::string& html = report_html();
    const auto data = slosh::verify::read_csv((report_dir / "data/comparison.csv").string());
    ASSERT_GE(data.rows.size(), 100u);
    const std::size_t h = data.column("h_in"), lam = data.column("fem_lambda"),
                      err = data.column("fem_lambda_error"), tab = data.column("table_lambda_fcs");
    // Rows of the per-fill table: the first four cells (h, FEM lambda, error, table FCS).
    std::map<std::string, std::vector<std::string>> shown;
    for (std::size_t at = html.find("<tr><td>"); at != std::string::npos;
         at = html.find("<tr><td>", at + 1)) {
        std::vector<std::string> cells;
        std::size_t p = at;
        for (int k = 0; k < 4; ++k) {
            const std::size_t b = html.find("<td>", p) + 4, e = html.find("</td>", b);
            cells.push_back(html.substr(b, e - b));
            p = e;
        }
        shown[cells[0]] = {cells[1], cells[2], cells[3]};
    }
    for (const auto& r : data.rows) {
        const double hv = std::stod(r[h]);
        char key[32];
        std::snprintf(key, sizeof key, "%.6g", hv);
        ASSERT_TRUE(shown.count(key)) << "fill " << key << " missing from the report table";
        const auto& cells = shown[key];
        EXPECT_NEAR(std::stod(cells[0]), std::stod(r[lam]), 1e-7) << key;
        EXPECT_GT(std::stod(cells[1]), 0.0) << "no error estimate at " << key;
        EXPECT_NEAR(std::stod(cells[1]), std::stod(r[err]), 0.05 * std::stod(r[err]) + 1e-15)
            << key;
        if (r[tab] != "NaN")
            EXPECT_NEAR(std::stod(cells[2]), std::stod(r[tab]), 1e-4) << key;
    }
}

TEST(Report, EveryImageLoadsInChromium) {
    if (!fs::exists("/usr/bin/chromium"))
        GTEST_SKIP() << "chromium is not installed";
    report_html();
    const std::string flags =
        "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync";
    const fs::path profile = report_dir / "chromium-profile";
    const fs::path dom = report_dir / "dom.html", shot = report_dir / "screenshot.png";
    const std::string url = "file://" + (report_dir / "report.html").string();
    std::string cmd = "timeout 120 chromium " + flags + " --user-data-dir=" + profile.string() +
                      " --virtual-time-budget=10000 --dump-dom '" + url + "' > " + dom.string() +
                      " 2>/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string after = slosh::test::slurp(dom.string());
    EXPECT_NE(after.find("<title>images-ok 13/13</title>"), std::string::npos)
        << after.substr(0, 300);
    cmd = "timeout 120 chromium " + flags + " --user-data-dir=" + profile.string() +
          " --window-size=1200,3000 --screenshot=" + shot.string() + " '" + url +
          "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_GT(fs::file_size(shot), 10000u);
    fs::remove_all(profile);
}

TEST(Report, BadInputLeavesNoFolder) {
    const fs::path out = fs::temp_directory_path() / "slosh_report_never";
    fs::remove_all(out);
    const auto r = slosh::test::run_slosh("report --case cases/nope.toml -o " + out.string());
    EXPECT_NE(r.status, 0);
    EXPECT_FALSE(fs::exists(out));
}

TEST(ExportVtk, RevolvesTheMeshAndTheModes) {
    const fs::path out = fs::temp_directory_path() / "slosh_modes.vtu";
    const auto r = slosh::test::run_slosh(
        "export-vtk --case cases/cone-45.toml --fill '1 m' --orders 1 --modes 1 --segments 8 "
        "--preset coarse -o " +
        out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string vtu = slosh::test::slurp(out.string());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        vtu, m, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"")));
    const long points = std::stol(m[1]), cells = std::stol(m[2]);
    EXPECT_EQ(points % 8, 0);
    EXPECT_EQ(cells % 8, 0);
    EXPECT_NE(vtu.find("Name=\"phi_m1_n1\""), std::string::npos);
    EXPECT_NE(vtu.find("Name=\"eta_m1_n1\""), std::string::npos);
    // Wedges: type 13, one per triangle and segment.
    EXPECT_EQ(static_cast<long>(std::count(vtu.begin(), vtu.end(), '\n')) > cells, true);
    fs::remove(out);
}
