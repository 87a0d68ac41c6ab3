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
#include "verify/report/html_page.hpp"
#include "verify/report/report_document.hpp"
#include "verify/output/report_folder.hpp"
#include "verify/output/run_process.hpp"

namespace slosh::verify {

namespace report_sections {

namespace {

Units units_of(const TankCase& t) {
    if (us_output(t))
        return {true, inch_m, slug_kg, cubic_foot_m3, slug_kg * foot_m * foot_m,
                "in", "slug", "ft^3",  "slug ft^2"};
    return {false, 1, 1, 1, 1, "m", "kg", "m^3", "kg m^2"};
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
    if (!run_process({"gnuplot", "--version"}, m_stage).succeeded())
        throw InputError("report: gnuplot is not installed (Debian package gnuplot-nox; "
                         "scripts/setup.sh installs it)");
    stage("sweep", [&] { sweep(); });
    stage("geometry band", [&] { geometry_band(); });
    write_row_data();
    stage("convergence study", [&] { convergence(); });
    stage("modes and mesh", [&] { modes_and_mesh(); });
    if (!m_tank.table_walls.empty() && !m_tank.table.empty())
        m_check_done = check();
    start_sections();
    stage("figures", [&] { plots(); });
    stage("documents", [&] { write_documents(); });
    folder.commit();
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
    draw_figures();
}

// The sections in their order; each writes its HTML and its Markdown twin.
void Report::write_documents() {
    slosh::mesh::TextStream h, md;
    const auto now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    h << html_head("slosh report: " + m_tank.name);
    h << "<h1>Slosh verification report: " << escape(m_tank.name) << "</h1>\n<p>"
      << escape(m_tank.description) << "</p>\n<p>Generated " << date << " by slosh "
      << SLOSH_REPORT_VERSION << ".</p>\n";
    md << "# Slosh verification report: " << m_tank.name << "\n\n"
       << m_tank.description << "\n\nGenerated " << date << ".\n\n";
    write_verdict(h, md);
    write_assumptions(h, md);
    write_inputs(h, md);
    write_mesh_and_modes(h, md);
    write_sweeps(h, md);
    row_table(h, md);
    write_higher_modes(h, md);
    write_convergence(h, md);
    write_table_validation(h, md);
    if (const auto d = m_damping.get(); !d.html.empty())
        h << d.html, md << d.markdown;
    LagrangeSection lag;
    try {
        lag = m_lagrange.get();
    } catch (const std::runtime_error& e) {
        throw fem::NumericalError(std::string("propellant matrices: ") + e.what());
    }
    spit(m_stage / "data" / "lagrange.csv", lag.csv);
    h << lag.html, md << lag.markdown;
    h << "<h2>9. Data</h2>\n<p>Beside this file: <code>data/sweep.csv</code>, "
         "<code>data/sweep.json</code>, <code>data/comparison.csv</code>, "
         "<code>data/convergence.csv</code>, <code>data/surface_modes.csv</code>, "
         "<code>data/potential_m1_n1.dat</code>, "
         "<code>data/mesh_edges.dat</code>, <code>data/contour.dat</code>, "
         "<code>data/lagrange.csv</code>"
      << (m_check_done ? ", <code>data/table_findings.csv</code>" : "")
      << "; the gnuplot scripts in <code>figures/</code>.</p>\n</body></html>\n";
    md << "\n## 9. Data\n\nSee `data/` and `figures/` beside this file.\n";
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
