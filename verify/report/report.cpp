#include "verify/report/report.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <future>
#include <stdexcept>
#include <string>

#include "fem/slosh_problem.hpp"
#include "verify/cases/unit_system.hpp"
#include "verify/cases/units.hpp"
#include "verify/output/gnuplot_drawing.hpp"
#include "verify/output/report_folder.hpp"
#include "verify/report/html_page.hpp"
#include "verify/report/pdf_print.hpp"
#include "verify/report/report_document.hpp"

namespace slosh::verify {

namespace report_sections {

namespace {

// Standard gravity in ft/s^2 as NSTS 08209 rounds it: slug times it is lbf.
constexpr double nsts_g0_ft_per_s2 = 32.174;

Units units_of(const TankCase& t) {
    if (us_output(t))
        return {true,  inch_m,  slug_kg, cubic_foot_m3, slug_kg * foot_m * foot_m,
                "in",  "slug",  "ft^3",  "slug ft^2",   nsts_g0_ft_per_s2,
                "lbf", "lbf in"};
    return {false, 1, 1, 1, 1, "m", "kg", "m^3", "kg m^2", standard_gravity, "N", "N m"};
}

} // namespace

// Runs one stage of the report; with progress on, says on stderr how long it took (where a
// report's time goes, without a profiler).
template <class F> void Report::stage(const char* name, F&& run) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    if (m_o.progress)
        std::fprintf(stderr, "report: %s done in %.2f s\n", name,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

void Report::build() {
    m_tank = load_case(m_o.case_path);
    m_tank.output_units = unit_system(m_o.units, m_tank, "--units").name;
    m_loop = m_tank.contour.close();
    m_u = units_of(m_tank);
    ReportFolder folder(m_o.output_dir, m_o.force); // removes its staging folder on failure
    m_stage = folder.stage();
    fs::create_directories(m_stage / "figures");
    fs::create_directories(m_stage / "data");
    if (!gnuplot_installed())
        throw InputError(std::string("report: ") + gnuplot_missing +
                         "; scripts/setup.sh installs it)");
    if (m_o.pdf && !pdf_browser_available())
        throw InputError(std::string("report --pdf: headless Chromium is not installed ('") +
                         pdf_browser + "' is not on PATH; Debian package chromium)");
    stage("sweep", [&] { sweep(); });
    stage("bond sweep", [&] { bond_sweep(); });
    stage("static meniscus", [&] { static_menisci(); });
    stage("geometry band", [&] { geometry_band(); });
    write_row_data();
    stage("convergence study", [&] { convergence(); });
    stage("modes and mesh", [&] { modes_and_mesh(); });
    if (!m_tank.table_walls.empty() && !m_tank.table.empty())
        m_check_done = check();
    plan_sections();
    start_sections();
    stage("figures", [&] { plots(); });
    stage("documents", [&] { write_documents(); });
    if (m_o.pdf)
        stage("PDF", [&] { print_html_to_pdf(m_stage / "report.html", m_stage / "report.pdf"); });
    folder.commit();
}

// The sections the report has, in their order: the main body a reviewer reads, then the
// appendices behind it. Numbered before any text is written, so that every reference names the
// section as it is numbered.
void Report::plan_sections() {
    const bool table = has_table_values();
    m_sec.add("signoff", table ? "Sign-off" : "Summary");
    if (table)
        m_sec.add("findings", "Findings column by column");
    m_sec.add("assumptions", "Assumptions and limits");
    m_sec.add("inputs", "Inputs and settings");
    m_sec.add("sweeps", "Fill sweeps against the legacy methods");
    m_sec.add("higher_modes", "Higher modes and the full analog");
    if (has_low_gravity())
        m_sec.add("low_gravity", "Low gravity: the capillary-gravity mode against the Bond number");
    m_sec.add("values", "Values at every fill", true);
    m_sec.add("case",
              "Case file" + std::string(m_tank.table.empty() ? "" : ", table provenance") +
                  " and contour",
              true);
    m_sec.add("mesh", "Mesh and mode shapes", true);
    m_sec.add("convergence", "Convergence study", true);
    if (m_check_done)
        m_sec.add("validation", "Table validation", true);
    if (!m_tank.damping_table.empty())
        m_sec.add("damping", damping_section_title, true);
    m_sec.add("matrices", lagrange_section_title, true);
    m_sec.add("data", "Data", true);
}

// A section's heading in both documents. In print every section starts a page unless it runs on
// (short sections after a long one).
void Report::heading(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md, const std::string& id,
                     bool new_page) const {
    std::string html = m_sec.html_heading(id);
    if (!new_page)
        html.insert(3, " class='run-on'");
    h << html;
    md << m_sec.markdown_heading(id);
}

// The damping and propellant-matrix sections solve problems of their own and depend on the
// sweep's settings alone: with more than one job they run beside the figures (and each
// other), their results taken when the documents are written.
void Report::start_sections() {
    const auto policy = m_settings.jobs > 1 ? std::launch::async : std::launch::deferred;
    m_damping = std::async(policy, [this] { return damping_section(m_tank, m_settings.problem); });
    m_lagrange = std::async(
        policy, [this] { return lagrange_section(m_tank, m_loop, m_fills, m_settings.problem); });
}

// The figures in the order the documents show them, then drawn together.
void Report::plots() {
    plot_mode_figures();
    plot_sweep_figures();
    plot_higher_mode_figures();
    plot_bond_figure();
    plot_meniscus_figure();
    draw_figures();
}

// The sections in their order; each writes its HTML and its Markdown twin. The damping and
// propellant-matrix sections are taken first: the sign-off table reads the damping.
void Report::write_documents() {
    const DampingSection damping = m_damping.get();
    LagrangeSection lag;
    try {
        lag = m_lagrange.get();
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(std::string("propellant matrices: ") + e.what());
    }
    slosh::mesh::TextStream h, md;
    const auto now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    h << html_head("slosh report: " + m_tank.name);
    h << "<h1>Slosh verification report: " << escape(m_tank.name) << "</h1>\n<p class='byline'>"
      << escape(m_tank.description) << "</p>\n<p class='byline'>Generated " << date << " by slosh "
      << SLOSH_REPORT_VERSION << ".</p>\n";
    md << "# Slosh verification report: " << m_tank.name << "\n\n"
       << m_tank.description << "\n\nGenerated " << date << ".\n\n";
    write_signoff(h, md, damping);
    write_verdict(h, md);
    write_assumptions(h, md);
    write_inputs(h, md);
    write_sweeps(h, md);
    write_higher_modes(h, md);
    write_low_gravity(h, md);
    // The appendices: what the findings rest on, in full.
    h << "<h1 class='appendices'>Appendices</h1>\n";
    md << "# Appendices\n\n";
    row_table(h, md);
    write_case_file(h, md);
    write_mesh_and_modes(h, md);
    write_convergence(h, md);
    if (m_sec.has("validation"))
        write_table_validation(h, md);
    if (m_sec.has("damping")) {
        spit(m_stage / "data" / "damping.csv", damping.csv);
        heading(h, md, "damping");
        h << damping.html, md << damping.markdown;
    }
    spit(m_stage / "data" / "lagrange.csv", lag.csv);
    heading(h, md, "matrices");
    h << lag.html, md << lag.markdown;
    heading(h, md, "data", false);
    h << "<p>Beside this file: <code>data/sweep.csv</code>, "
         "<code>data/sweep.json</code>, <code>data/comparison.csv</code>, "
         "<code>data/table_rows.csv</code>, "
      << (m_band.empty() ? "" : "<code>data/geometry_band.csv</code>, ")
      << "<code>data/convergence.csv</code>, <code>data/surface_modes.csv</code>, "
         "<code>data/potential_m1_n1.dat</code>, "
         "<code>data/mesh_edges.dat</code>, <code>data/contour.dat</code>, "
         "<code>data/lagrange.csv</code>"
      << (m_check_done ? ", <code>data/table_findings.csv</code>" : "")
      << (m_sec.has("damping") ? ", <code>data/damping.csv</code>" : "")
      << (m_bond_results.empty() ? "" : ", <code>data/bond_sweep.csv</code>")
      << (m_zero_gravity.empty() ? "" : ", <code>data/zero_gravity.csv</code>")
      << (m_menisci.empty() ? "" : ", <code>data/meniscus.csv</code>")
      << "; the gnuplot scripts in <code>figures/</code>.</p>\n</body></html>\n";
    md << "See `data/` and `figures/` beside this file.\n";
    spit(m_stage / "report.html", h.str());
    spit(m_stage / "report.md", md.str());
}

} // namespace report_sections

void build_report(const ReportOptions& o) {
    if (o.case_path.empty() || o.output_dir.empty())
        throw InputError("report: --case FILE and -o DIR are required");
    if (o.modes < 1 || o.modes > 20)
        throw InputError("--modes must be 1..20");
    report_sections::Report(o).build();
}

} // namespace slosh::verify
