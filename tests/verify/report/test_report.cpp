// slosh report: complete and self-contained; for every fill the FEM lambda with its error and
// the table's value; every image loads in a real browser (when Chromium is installed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <unistd.h>

#include "../cli_support.hpp"
#include "csv_checks.hpp"
#include "lwt_report.hpp"
#include "report_support.hpp"
#include "verify/tables/csv_table.hpp"

namespace fs = std::filesystem;

namespace {
// The main job's report, built once for every test that reads it (lwt_report.hpp).
const fs::path& report_dir() {
    return slosh::test::lwt_lo2_report();
}

const std::string& report_html() {
    static const std::string html = slosh::test::slurp((report_dir() / "report.html").string());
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
        EXPECT_TRUE(fs::exists(report_dir() / f) && fs::file_size(report_dir() / f) > 0) << f;
    // No empty file anywhere (gnuplot's logs of drawings that said nothing were left, 0 bytes).
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(report_dir()))
        if (e.is_regular_file()) {
            ++files;
            EXPECT_GT(e.file_size(), 0u) << e.path();
        }
    EXPECT_GE(files, 30);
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
         {"1. Sign-off", "Findings column by column", "Assumptions and limits",
          "Inputs and settings", "Mesh and mode shapes", "Fill sweeps", "Values at every fill",
          "Higher modes", "Convergence study", "Table validation", "Damping", "Propellant matrices",
          "CGAL", "Eigen", "Spectra", "CHOLMOD", "Table 3.3.1.2.1", "observed order"})
        EXPECT_NE(html.find(section), std::string::npos) << section;
    // The table's systematic finding and the legacy summary are in the conclusions.
    EXPECT_NE(html.find("beyond 10 %"), std::string::npos);
}

namespace {
// The checks of the generated LWT LO2 report, one report for all (each test builds its own).
// The per-row table: for every fill its row number, source line, both volumes, and per table
// column the table value, the FEM value with its error, the difference and pass/fail, as in the
// data; the source lines are those of the table file.
void per_row_table_traces_every_fill_to_its_source_row() {
    const std::string& html = report_html();
    const auto data = slosh::verify::read_csv((report_dir() / "data/table_rows.csv").string());
    const auto table = slosh::verify::read_csv(std::string(SLOSH_SOURCE_DIR) + "/tables/lwt-lo2-slosh.csv");
    ASSERT_GE(data.rows.size(), 100u);
    std::map<std::string, std::string> line_of_row;
    for (const auto& r : table.rows) line_of_row[r[table.column("row")]] = r[table.column("source_line")];
    // Cells of the report's rows, keyed by fill height (third cell).
    std::map<std::string, std::vector<std::string>> shown;
    const std::size_t start = html.find("<table id='fills'>");
    ASSERT_NE(start, std::string::npos);
    const std::size_t end = html.find("</table>", start);
    for (std::size_t at = html.find("<tr><td>", start); at != std::string::npos && at < end; at = html.find("<tr><td>", at + 1)) {
        std::vector<std::string> cells;
        const std::size_t stop = html.find("</tr>", at);
        for (std::size_t p = html.find("<td>", at); p != std::string::npos && p < stop; p = html.find("<td>", p + 1)) {
            const std::size_t e = html.find("</td>", p);
            cells.push_back(html.substr(p + 4, e - p - 4));
        }
        ASSERT_GE(cells.size(), 8u + 4 * 2); // identification, volumes, FCS and GN&C lambda
        shown[cells[2]] = cells;
    }
    const std::size_t h = data.column("surface_height_in"), row = data.column("table_row"),
                      line = data.column("table_source_line"), vt = data.column("table_fluid_volume_ft3"),
                      vf = data.column("fluid_volume_ft3"), lam = data.column("fem_lambda"),
                      pass = data.column("lambda_fcs_pass");
    for (const auto& r : data.rows) {
        char key[32];
        std::snprintf(key, sizeof key, "%.6g", std::stod(r[h]));
        ASSERT_TRUE(shown.count(key)) << "fill " << key << " missing from the report table";
        const auto& cells = shown[key];
        ASSERT_FALSE(r[row].empty()) << "fill " << key << " is a table row";
        EXPECT_EQ(cells[0], r[row]);
        EXPECT_EQ(cells[1], r[line]);
        EXPECT_EQ(line_of_row[r[row]], r[line]) << "row " << r[row] << " is not from that source line";
        EXPECT_NEAR(std::stod(cells[5]), std::stod(r[vt]), 1e-6 * std::stod(r[vt]) + 0.01) << key;
        EXPECT_NEAR(std::stod(cells[6]), std::stod(r[vf]), 1e-6 * std::stod(r[vf]) + 0.01) << key;
        // The FEM lambda to the digits its error bar gives (verify/output/number_text): within
        // half a unit of its last printed digit.
        const std::string fem = cells[9].substr(0, cells[9].find(' '));
        const auto dot = fem.find('.');
        const int decimals = dot == std::string::npos ? 0 : static_cast<int>(fem.size() - dot - 1);
        EXPECT_NEAR(std::stod(fem), std::stod(r[lam]), 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9))
            << key;
        EXPECT_GE(decimals, 4) << key << ": " << cells[9]; // the table's own 4 decimals, at least
        EXPECT_TRUE(r[pass] == "pass" || r[pass] == "fail");
        EXPECT_EQ(cells[11], r[pass]) << key;
    }
}

// The verdict names, for each table column, the sign and the region of its largest deviation.
void verdict_states_sign_and_region_per_column() {
    const std::string& html = report_html();
    const std::size_t a = html.find("<h2 id='sec-findings'>"),
                      b = html.find("id='sec-assumptions'>");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    const std::string v = html.substr(a, b - a);
    for (const char* column : {"FCS lambda</b>: the table is low by up to", "GN&amp;C lambda</b>: the table is low by up to",
                               "slosh mass</b>: the table is low by up to",
                               "slosh XCG (depth below the surface)</b>: the table is too shallow by up to"}) {
        const std::size_t at = v.find(column);
        ASSERT_NE(at, std::string::npos) << column;
        EXPECT_NE(v.substr(at, 120).find("in the ogive"), std::string::npos) << v.substr(at, 160);
    }
    EXPECT_NE(v.find("equivalent cylinder"), std::string::npos);
    EXPECT_NE(v.find("Where the tank differs"), std::string::npos);
    EXPECT_NE(v.find("per g of lateral acceleration"), std::string::npos);
    EXPECT_NE(v.find("What the error bars cover"), std::string::npos);
    for (const char* item : {"inviscid", "irrotational", "incompressible", "small-amplitude", "surface tension", "axisymmetric",
                             "baffles", "Constant axial acceleration", "density"})
        EXPECT_NE(html.find(item, b), std::string::npos) << item;
}

// Near the top the tabulated wall turns sharply between rows: where the wall's radius decreases
// smoothly the FEM lambda rises with the fill; every row where it does not is flagged with the
// cause.
void lambda_is_monotone_where_the_wall_tapers_smoothly_or_the_row_is_flagged() {
    report_html();
    const auto data = slosh::verify::read_csv((report_dir() / "data/table_rows.csv").string());
    const std::size_t h = data.column("surface_height_in"), lam = data.column("fem_lambda"), err = data.column("fem_lambda_error"),
                      region = data.column("region"), flag = data.column("flag");
    double last = 0, last_err = 0;
    int compared = 0, flagged = 0;
    for (const auto& r : data.rows) {
        const bool tapering = r[region] == "ogive" || r[region] == "nose";
        if (!tapering) continue;
        if (r[flag].find("geometry") != std::string::npos) {
            ++flagged;
            continue;
        }
        const double l = std::stod(r[lam]), e = std::stod(r[err]);
        if (last > 0) {
            EXPECT_GT(l + e + last_err, last) << "FEM lambda goes backwards at h = " << r[h] << " in";
            ++compared;
        }
        last = l, last_err = e;
    }
    EXPECT_GT(compared, 40);
    EXPECT_GE(flagged, 1);
    // The headline numbers do not rest on a flagged row.
    const std::string& html = report_html();
    EXPECT_NE(html.find("turns by"), std::string::npos);
    for (const auto& r : data.rows)
        if (r[flag].find("geometry") != std::string::npos)
            EXPECT_EQ(html.find("at h = " + r[h] + " in, row"), std::string::npos) << r[h];
}

// Every CSV of the report is strict, every column named with its unit or declared dimensionless.
void every_data_file_is_strict_csv_with_units() {
    report_html();
    int files = 0;
    for (const auto& e : fs::directory_iterator(report_dir() / "data"))
        if (e.path().extension() == ".csv") slosh::test::expect_strict_csv(e.path().string()), ++files;
    EXPECT_GE(files, 6);
}

// No path outside the repository in the report or the theory manual: documents by title.
void no_path_outside_the_repository() {
    const std::string& html = report_html();
    const std::string md = slosh::test::slurp((report_dir() / "report.md").string());
    const std::string theory = slosh::test::slurp(std::string(SLOSH_SOURCE_DIR) + "/docs/theory.md");
    for (const std::string* text : {&html, &md, &theory})
        for (const char* outside : {"shared/", "/work/", "/tmp/", "/home/"}) EXPECT_EQ(text->find(outside), std::string::npos) << outside;
}

// The propellant-matrices section: both methods at the fills it names, translation giving the
// liquid mass in both (chi = r exactly; the layers' uniform velocity: the same mesh integral of
// rho, so equal to round-off), symmetric B_xx positive, the report's method without weight
// terms, and the paragraph on the differences.
void propellant_matrices_section_compares_both_methods() {
    const std::string& html = report_html();
    const std::size_t at = html.find("id='sec-matrices'>Appendix ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NE(html.find("What the differences mean", at), std::string::npos);
    const auto t = slosh::verify::read_csv((report_dir() / "data/lagrange.csv").string());
    std::map<std::string, std::map<std::string, std::pair<std::string, std::string>>> by_fill;
    // The LWT LO2 case is in inches: the section follows the report's unit system.
    const std::string length = "in";
    for (const auto& r : t.rows)
        by_fill[r[t.column("fill_" + length)]][r[t.column("matrix")] + " " + r[t.column("row_coordinate")] + " " +
                                       r[t.column("column")]] = {r[t.column("fem")], r[t.column("report_method")]};
    EXPECT_EQ(by_fill.size(), 3u); // quartiles and median of the report's fills
    // Round-off of the two mesh integrals of the liquid's mass (ten-digit CSV values).
    constexpr double same_integral = 1e-9;
    for (const auto& [fill, e] : by_fill) {
        SCOPED_TRACE("fill " + fill + " " + length);
        char shown[32];
        std::snprintf(shown, sizeof shown, "Fill h = %.6g %s", std::stod(fill), length.c_str());
        EXPECT_NE(html.find(shown, at), std::string::npos) << shown;
        const double fem = std::stod(e.at("A y y").first), rep = std::stod(e.at("A y y").second);
        EXPECT_GT(fem, 0);
        EXPECT_NEAR(rep, fem, same_integral * fem);
        for (const char* k : {"B xi_1 xi_1", "B xi_2 xi_2", "A pitch pitch", "A xi_1 xi_1"}) {
            EXPECT_GT(std::stod(e.at(k).first), 0) << k;
            EXPECT_GT(std::stod(e.at(k).second), 0) << k;
        }
        EXPECT_TRUE(e.at("B_g pitch pitch").second.empty()); // the report's method has none
        EXPECT_EQ(e.size(), 16u); // 10 of A, 3 of B, 3 of B_g for y, pitch, xi_1, xi_2
    }
}

} // namespace

TEST(Report, ReachesAVerdictAReviewerCanSign) {
    {
        SCOPED_TRACE("propellant matrices");
        propellant_matrices_section_compares_both_methods();
    }
    {
        SCOPED_TRACE("per-row table");
        per_row_table_traces_every_fill_to_its_source_row();
    }
    {
        SCOPED_TRACE("verdict and assumptions");
        verdict_states_sign_and_region_per_column();
    }
    {
        SCOPED_TRACE("near-top rows");
        lambda_is_monotone_where_the_wall_tapers_smoothly_or_the_row_is_flagged();
    }
    {
        SCOPED_TRACE("data files");
        every_data_file_is_strict_csv_with_units();
    }
    {
        SCOPED_TRACE("paths");
        no_path_outside_the_repository();
    }
}

// A case without a published table: no figure names the table in its legend. Run without
// --preset: the settings name the report's default, the coarse preset (P2), as the user guide says.
TEST(Report, NoLegendEntryForAbsentData) {
    const fs::path dir = fs::temp_directory_path() / ("slosh_test_report_plain_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const auto r = slosh::test::run_slosh("report --case cases/cylinder-flat.toml -o " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(slosh::test::slurp((dir / "report.md").string()).find("Preset coarse, P2,"), std::string::npos);
    int scripts = 0;
    for (const auto& e : fs::directory_iterator(dir / "figures"))
        if (e.path().extension() == ".gp") {
            ++scripts;
            const std::string gp = slosh::test::slurp(e.path().string());
            EXPECT_EQ(gp.find("title 'table"), std::string::npos) << e.path().filename();
            EXPECT_EQ(gp.find("geometry band"), std::string::npos) << e.path().filename();
        }
    EXPECT_EQ(scripts, 13);
    EXPECT_NE(slosh::test::slurp((dir / "report.html").string()).find("names no published table"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Report, EveryImageLoadsInChromium) {
    if (!fs::exists("/usr/bin/chromium"))
        GTEST_SKIP() << "chromium is not installed";
    report_html();
    const std::string flags =
        "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync";
    // The report is shared with other tests: the browser's files go to a folder of this test's.
    slosh::test::ScratchDir scratch("report_images");
    const fs::path profile = scratch.path / "chromium-profile";
    const fs::path dom = scratch.path / "dom.html", shot = scratch.path / "screenshot.png";
    const std::string url = "file://" + (report_dir() / "report.html").string();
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
    const auto r = slosh::test::run_slosh("export-vtk --case cases/cone-45.toml --fill '1 m' --orders 1 --modes 1 --segments 8 "
                                          "--preset coarse --vtk-format ascii -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string vtu = slosh::test::slurp(out.string());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        vtu, m, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"")));
    const long points = std::stol(m[1]), cells = std::stol(m[2]);
    EXPECT_EQ(points % 8, 0);
    EXPECT_EQ(cells % 8, 0);
    EXPECT_NE(vtu.find("Name=\"phi_m1_n1_per_m\""), std::string::npos);
    EXPECT_NE(vtu.find("Name=\"eta_m1_n1_per_m2\""), std::string::npos);
    // Wedges: type 13, one per triangle and segment.
    EXPECT_EQ(static_cast<long>(std::count(vtu.begin(), vtu.end(), '\n')) > cells, true);
    fs::remove(out);
}
