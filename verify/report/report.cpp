#include "verify/report/report.hpp"
#include "mesh/text_stream.hpp"
#include "verify/cases/unit_system.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "fem/analog.hpp"
#include "fem/parallel.hpp"
#include "fem/slosh_problem.hpp"
#include "fem/version.hpp"
#include "mesh/mesher.hpp"
#include "mesh/version.hpp"
#include "verify/analysis/comparison.hpp"
#include "verify/analysis/fill_selection.hpp"
#include "verify/analysis/row_assessment.hpp"
#include "verify/analysis/sweep.hpp"
#include "verify/analysis/tank_regions.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/report_folder.hpp"
#include "verify/output/run_process.hpp"
#include "verify/cases/units.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/report/damping_section.hpp"
#include "verify/report/html_page.hpp"
#include "verify/report/lagrange_section.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/tables/table_check.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

struct Units {
    bool imperial;
    double L, M, V, I;
    std::string l, m, v, i;
};

Units units_of(const TankCase& t) {
    if (us_output(t))
        return {true, inch_m, slug_kg, cubic_foot_m3, slug_kg * foot_m * foot_m,
                "in", "slug", "ft^3",  "slug ft^2"};
    return {false, 1, 1, 1, 1, "m", "kg", "m^3", "kg m^2"};
}

std::string g(double v, int digits = 6) {
    return short_number(v, digits);
}

// The report cites documents by title and section: a file outside the repository that a case or
// a table's provenance names (the reference texts the tables were transcribed from) is replaced
// by a note, so that the report never points where a reader cannot follow.
std::string inside_repository(const std::string& text) {
    static const std::regex outside("(\\.\\./)*shared/[A-Za-z0-9_./-]+");
    return std::regex_replace(text, outside, "[reference text outside the repository]");
}

// One figure: a gnuplot script writing figures/<name>.png from data/ files.
struct Figure {
    std::string name, caption, script;
};

class Report {
  public:
    explicit Report(const ReportOptions& o) : m_o(o) {}

    void build() {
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

  private:
    // Runs one stage of the report; with progress on, says on stderr how long it took (where a
    // report's time goes, without a profiler).
    template <class F> void stage(const char* name, F&& run) {
        const auto t0 = std::chrono::steady_clock::now();
        run();
        if (m_o.progress)
            std::fprintf(
                stderr, "report: %s done in %.2f s\n", name,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }

    std::string table_path() const {
        return (fs::path(m_tank.path).parent_path() / m_tank.table).lexically_normal().string();
    }

    void sweep() {
        FillChoice fc;
        if (!m_tank.table_walls.empty())
            fc.table_rows = true;
        else
            fc.case_default = true;
        m_fills = select_fills(m_tank, fc);
        if (m_tank.table_walls.empty()) {
            // The case's own fills and an even spread between its lowest and highest.
            const double a = *std::min_element(m_fills.begin(), m_fills.end());
            const double b = *std::max_element(m_fills.begin(), m_fills.end());
            constexpr int spread = 16;
            for (int k = 0; k <= spread; ++k)
                m_fills.push_back(a + (b - a) * k / spread);
            std::sort(m_fills.begin(), m_fills.end());
            m_fills.erase(std::unique(m_fills.begin(), m_fills.end(),
                                      [](double x, double y) {
                                          return std::abs(x - y) <
                                                 1e-12 * std::max(1.0, std::abs(x));
                                      }),
                          m_fills.end());
        }
        m_settings.problem = fem::preset(m_o.preset);
        if (m_o.tolerance != 0)
            request_tolerance(m_settings, m_o.tolerance, 0);
        m_settings.problem.orders = {0, 1, 2};
        m_settings.problem.modes = m_o.modes;
        m_settings.jobs = m_o.jobs > 0 ? m_o.jobs : default_jobs();
        m_settings.progress = m_o.progress;
        m_settings.bessel_series = true;
        m_results = run_sweep(m_tank, m_fills, m_settings);
        m_rows = compare_fills(m_tank, m_results);
        const auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
        spit(m_stage / "data" / "sweep.csv",
             format_sweep(m_tank, m_settings, m_settings.problem.orders, m_results, "csv", cols));
        spit(m_stage / "data" / "sweep.json",
             format_sweep(m_tank, m_settings, m_settings.problem.orders, m_results, "json", cols));
        // Comparison data (one row per fill) in report units: the columns of slosh compare.
        m_columns = comparison_columns(m_tank);
        spit(m_stage / "data" / "comparison.csv", comparison_csv(m_columns, m_rows));
        m_regions = std::make_unique<TankRegions>(m_loop);
        m_assess = assess_rows(m_tank, *m_regions, m_rows);
        if (!m_tank.table.empty())
            m_tol = table_tolerances(table_path());
        m_rep = m_fills[m_fills.size() / 2];
    }

    // The accuracy the sweep ran with, and how its error estimates were made.
    std::string tolerance_statement() const {
        const int p = m_settings.problem.element_order;
        std::string t =
            "error estimates from elements of order " + std::to_string(p - 1) + ", " +
            std::to_string(p) + " and " + std::to_string(p + 1) +
            " on each fill's mesh, the order-" + std::to_string(p) +
            " values reported (observed contraction, docs/theory.md \"Error estimates\")";
        if (m_settings.tolerance > 0) {
            int short_fills = 0;
            for (const auto& r : m_results)
                short_fills += !r.short_of.empty();
            t += "; tolerance " + g(m_settings.tolerance) +
                 " relative requested on every lambda and the first slosh "
                 "mass and depth, reached at " +
                 std::to_string(m_results.size() - short_fills) + " of " +
                 std::to_string(m_results.size()) + " fills";
        } else {
            t += "; no tolerance requested (preset " + m_o.preset + " as it is)";
        }
        return t;
    }

    // The convergence study at one fill: three meshes, six quantities.
    struct Conv {
        std::string name, unit;
        double q1, q2, q3, order, error;
    };
    struct Level {
        double scale;
        int unknowns;
        std::vector<double> q;
    };
    struct ConvFill {
        double fill = 0, theory = 0;
        std::string region;
        std::vector<Level> levels;
        std::vector<Conv> conv;
    };

    // A sentence on the observed orders of a study fill against the theory.
    std::string order_sentence(const ConvFill& cf) const {
        // Non-nested meshes scatter observed orders: within a quarter of the theory counts as
        // the theory (the band of the three-mesh rule, docs/theory.md).
        constexpr double band = 0.25;
        std::string below, noisy;
        for (const auto& c : cf.conv) {
            if (!std::isfinite(c.order))
                noisy += (noisy.empty() ? "" : ", ") + c.name;
            else if (c.order < (1 - band) * cf.theory)
                below += (below.empty() ? "" : ", ") + c.name;
        }
        std::string s;
        if (below.empty() && noisy.empty())
            s = "Every observed order is at or above the theory (within 25 %).";
        if (!below.empty())
            s += "Below the theory: " + below +
                 ". The three meshes are made anew, not nested, so observed orders scatter" +
                 std::string(
                     m_tank.table_walls.empty()
                         ? ""
                         : "; the theory is already the tabulated wall's (once differentiable "
                           "at its rows: at most order 4)") +
                 "; the error bars do not assume the rate.";
        if (!noisy.empty())
            s += std::string(s.empty() ? "" : " ") +
                 "No order (differences of changing sign or at round-off): " + noisy + ".";
        return s;
    }

    // The fills of the convergence study: one per region of the contour the table covers (the
    // middle fill of each of bottom dome, barrel and top), where the rates may differ.
    std::vector<double> convergence_fills() const {
        std::map<int, std::vector<double>> by_region;
        for (double h : m_fills) {
            const TankRegion r = m_regions->at(h);
            const int key = r == TankRegion::aft_dome ? 0 : r == TankRegion::barrel ? 1 : 2;
            by_region[key].push_back(h);
        }
        std::vector<double> out;
        for (const auto& [key, fills] : by_region)
            out.push_back(fills[fills.size() / 2]);
        return out;
    }

    // Three meshes at each study fill: the observed order in h of each quantity beside the
    // theory (2p, docs/theory.md "Error estimates") and the Richardson error of the finest.
    void convergence() {
        const char* names[] = {"lambda_1", "slosh_mass_1", "slosh_xcg_1",
                               "lambda_5", "fixed_mass",   "fixed_inertia"};
        const char* units[] = {"-", "mass", "length", "-", "mass", "inertia"};
        slosh::mesh::TextStream c;
        c << "fill_height_" << m_u.l
          << ",region,quantity,unit,coarse,medium,fine,observed_order,"
             "theoretical_order,richardson_error_of_fine\n";
        for (double h : convergence_fills()) {
            ConvFill cf;
            cf.fill = h;
            cf.region = region_name(m_regions->at(h));
            auto s = fem::preset(m_o.preset);
            // 2p for smooth walls and graded corners; a tabulated wall is C1 at its rows, where
            // the curvature jump leaves a term rho^2 log rho (H^(3-eps)): 4 at most, whatever p
            // (docs/theory.md "Mesh").
            constexpr double table_wall_rate = 4.0;
            cf.theory = 2.0 * s.element_order;
            if (!m_tank.table_walls.empty())
                cf.theory = std::min(cf.theory, table_wall_rate);
            for (double scale : {1.0, 1 / 1.5, 1 / 2.25}) {
                s.orders = {1};
                s.modes = m_o.modes;
                s.mesh.scale = scale;
                fem::SloshProblem p(m_loop, h, s);
                p.setup();
                p.solve();
                const auto a = p.analog(m_tank.density, m_tank.axial_acceleration);
                const double rad = p.region().surface_radius();
                cf.levels.push_back(
                    {scale,
                     p.space().size(),
                     {std::sqrt(a.modes.front().kappa * rad), a.modes[0].mass / m_u.M,
                      a.modes[0].depth / m_u.L, std::sqrt(a.modes.back().kappa * rad),
                      a.fixed_mass / m_u.M, a.fixed_inertia / m_u.I}});
            }
            for (std::size_t i = 0; i < 6; ++i) {
                const double q1 = cf.levels[0].q[i], q2 = cf.levels[1].q[i], q3 = cf.levels[2].q[i];
                const auto e = three_mesh_error(q3, q2, q1, 1.5, cf.theory, round_off_floor(q3));
                const std::string unit = std::string(units[i]) == "mass"      ? m_u.m
                                         : std::string(units[i]) == "length"  ? m_u.l
                                         : std::string(units[i]) == "inertia" ? m_u.i
                                                                              : "-";
                c << g(h / m_u.L, 10) << "," << cf.region << "," << names[i] << "," << unit << ","
                  << g(q1, 12) << "," << g(q2, 12) << "," << g(q3, 12) << ","
                  << (std::isfinite(e.observed_order) ? g(e.observed_order, 3) : std::string())
                  << "," << g(cf.theory, 2) << "," << g(e.error, 3) << "\n";
                cf.conv.push_back({names[i], unit, q1, q2, q3, e.observed_order, e.error});
            }
            m_conv_fills.push_back(std::move(cf));
        }
        spit(m_stage / "data" / "convergence.csv", c.str());
    }

    // Two modes of each of m = 0, 1, 2: six surface profiles, the most a figure shows distinctly.
    static constexpr int profile_modes = 2;

    void modes_and_mesh() {
        auto s = fem::preset(m_o.preset);
        s.orders = {0, 1, 2};
        s.modes = profile_modes;
        fem::SloshProblem p(m_loop, m_rep, s);
        p.setup();
        p.solve();
        const auto& mesh = p.triangulation();
        m_rep_triangles = mesh.triangles.size();
        m_rep_unknowns = p.space().size();
        slosh::mesh::TextStream e;
        for (const auto& t : mesh.triangles) {
            for (int k = 0; k <= 3; ++k) {
                const auto& v = mesh.vertices[t[k % 3]];
                e << g(v[0] / m_u.L, 9) << " " << g(v[1] / m_u.L, 9) << "\n";
            }
            e << "\n";
        }
        spit(m_stage / "data" / "mesh_edges.dat", e.str());
        // Free-surface profiles: the surface nodes sorted by r, each mode scaled to max |Psi| = 1.
        const auto& V = p.space();
        std::vector<int> f = V.surface_dofs();
        std::sort(f.begin(), f.end(),
                  [&](int a, int b) { return V.nodes()[a][0] < V.nodes()[b][0]; });
        slosh::mesh::TextStream sp;
        sp << "r_" << m_u.l;
        for (const auto& m : p.modes())
            sp << ",psi_m" << m.m << "_n" << m.n;
        sp << "\n";
        std::vector<double> peak;
        for (const auto& m : p.modes()) {
            double mx = 0;
            for (int i : f)
                mx = std::max(mx, std::abs(m.psi[i]));
            peak.push_back(mx > 0 ? mx : 1);
        }
        for (int i : f) {
            sp << g(V.nodes()[i][0] / m_u.L, 9);
            for (std::size_t k = 0; k < p.modes().size(); ++k)
                sp << "," << g(p.modes()[k].psi[i] / peak[k], 9);
            sp << "\n";
        }
        spit(m_stage / "data" / "surface_modes.csv", sp.str());
        // Potential of the first m = 1 mode on a regular grid (linear interpolation on the
        // mesh vertices; NaN outside the liquid), for a contour map.
        const fem::Mode* first = nullptr;
        for (const auto& m : p.modes())
            if (m.m == 1 && m.n == 1)
                first = &m;
        // Scaled like the surface profiles: Psi / max |Psi| on the free surface (dimensionless).
        double first_peak = 1;
        for (std::size_t k = 0; k < p.modes().size(); ++k)
            if (&p.modes()[k] == first)
                first_peak = peak[k];
        double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
        for (const auto& v : mesh.vertices)
            r0 = std::min(r0, v[0]), r1 = std::max(r1, v[0]), z0 = std::min(z0, v[1]),
            z1 = std::max(z1, v[1]);
        constexpr int nr = 200,
                      nz = 200; // fine enough that the wall's staircase is under the wall line
        std::vector<double> grid(nr * nz, NAN);
        for (const auto& t : mesh.triangles) {
            const auto &A = mesh.vertices[t[0]], &B = mesh.vertices[t[1]], &C = mesh.vertices[t[2]];
            const double det = (B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]);
            const double bx0 = std::min({A[0], B[0], C[0]}), bx1 = std::max({A[0], B[0], C[0]});
            const double by0 = std::min({A[1], B[1], C[1]}), by1 = std::max({A[1], B[1], C[1]});
            const int i0 =
                std::max(0, static_cast<int>(std::floor((bx0 - r0) / (r1 - r0) * (nr - 1))));
            const int i1 =
                std::min(nr - 1, static_cast<int>(std::ceil((bx1 - r0) / (r1 - r0) * (nr - 1))));
            const int j0 =
                std::max(0, static_cast<int>(std::floor((by0 - z0) / (z1 - z0) * (nz - 1))));
            const int j1 =
                std::min(nz - 1, static_cast<int>(std::ceil((by1 - z0) / (z1 - z0) * (nz - 1))));
            for (int i = i0; i <= i1; ++i)
                for (int j = j0; j <= j1; ++j) {
                    const double x = r0 + (r1 - r0) * i / (nr - 1),
                                 y = z0 + (z1 - z0) * j / (nz - 1);
                    const double l1 =
                        ((x - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (y - A[1])) / det;
                    const double l2 =
                        ((B[0] - A[0]) * (y - A[1]) - (x - A[0]) * (B[1] - A[1])) / det;
                    const double l0 = 1 - l1 - l2;
                    constexpr double inside = -1e-12;
                    if (l0 >= inside && l1 >= inside && l2 >= inside && first)
                        grid[i * nz + j] =
                            l0 * first->psi[t[0]] + l1 * first->psi[t[1]] + l2 * first->psi[t[2]];
                }
        }
        slosh::mesh::TextStream gd;
        for (int i = 0; i < nr; ++i) {
            for (int j = 0; j < nz; ++j) {
                const double x = (r0 + (r1 - r0) * i / (nr - 1)) / m_u.L,
                             y = (z0 + (z1 - z0) * j / (nz - 1)) / m_u.L;
                const double v = grid[i * nz + j] / first_peak;
                gd << g(x, 8) << " " << g(y, 8) << " " << (std::isfinite(v) ? g(v, 8) : "NaN")
                   << "\n";
            }
            gd << "\n";
        }
        spit(m_stage / "data" / "potential_m1_n1.dat", gd.str());
        m_potential_box = {r0 / m_u.L, r1 / m_u.L, z0 / m_u.L, z1 / m_u.L};
        // Contour of the tank and the fills drawn.
        slosh::mesh::TextStream ct;
        for (const auto& lc : m_loop.curves) {
            if (lc.tag == mesh::BoundaryTag::axis)
                continue;
            const int n = std::max(16, lc.curve->sampling_hint());
            for (int k = 0; k <= n; ++k) {
                const auto q = lc.curve->point(double(k) / n);
                ct << g(q.r / m_u.L, 9) << " " << g(q.z / m_u.L, 9) << "\n";
            }
        }
        ct << "\n";
        spit(m_stage / "data" / "contour.dat", ct.str());
        slosh::mesh::TextStream fl;
        const std::size_t step = std::max<std::size_t>(1, m_fills.size() / 8);
        for (std::size_t k = 0; k < m_fills.size(); k += step) {
            const auto region = mesh::clip(m_loop, m_fills[k]);
            for (auto [a, b] : region.free_surface)
                fl << g(a / m_u.L) << " " << g(m_fills[k] / m_u.L) << "\n"
                   << g(b / m_u.L) << " " << g(m_fills[k] / m_u.L) << "\n\n";
        }
        spit(m_stage / "data" / "fill_lines.dat", fl.str());
        m_mode_list.clear();
        for (const auto& m : p.modes())
            m_mode_list.push_back({m.m, m.n, std::sqrt(m.kappa * p.region().surface_radius())});
    }

    bool check() {
        m_findings = check_table(table_path());
        slosh::mesh::TextStream c;
        c << "kind,row,line,column,reason\n";
        for (const auto& f : m_findings.findings) {
            std::string r = f.reason;
            std::replace(r.begin(), r.end(), '"', '\'');
            // A table-wide finding has no row or line: empty fields, never 0.
            c << f.kind << "," << (f.row > 0 ? std::to_string(f.row) : "") << ","
              << (f.line > 0 ? std::to_string(f.line) : "") << "," << f.column << ",\"" << r
              << "\"\n";
        }
        spit(m_stage / "data" / "table_findings.csv", c.str());
        return true;
    }

    void plot(const std::string& name, const std::string& caption, const std::string& body) {
        const std::string head =
            "set terminal pngcairo size 960,600 font 'sans,11'\nset output 'figures/" + name +
            ".png'\nset termoption noenhanced\nset datafile separator ','\nset key outside right "
            "top box\nset grid\n";
        const fs::path gp = m_stage / "figures" / (name + ".gp");
        spit(gp, head + body + "\n");
        m_figures.push_back({name, caption, body});
    }

    // Every figure's gnuplot, as many at a time as the report's jobs, then checked in the
    // figures' order.
    void draw_figures() {
        std::vector<std::string> names;
        for (const auto& f : m_figures)
            names.push_back(f.name);
        try {
            verify::draw_figures(m_stage, names, "png", m_settings.jobs);
        } catch (const OutputError& e) {
            throw OutputError(std::string("report: ") + e.what());
        }
    }

    void plots() {
        const std::string L = m_u.l, M = m_u.m;
        const std::string hx = "set xlabel 'fill height h [" + L + "]'\n";
        plot("contour",
             "Tank contour (meridian, mirrored about the axis) with a selection of the fill levels "
             "of the sweep.",
             "set datafile separator whitespace\nset size ratio -1\nset xlabel 'r [" + L +
                 "]'\nset ylabel 'z [" + L +
                 "]'\nplot 'data/contour.dat' using 1:2 with lines lw 2 lc rgb '#1f4e79' title "
                 "'wall', '' using (-$1):2 with lines lw 2 lc rgb '#1f4e79' notitle, "
                 "'data/fill_lines.dat' using 1:2 with lines lc rgb '#2ca02c' title 'free "
                 "surfaces', '' using (-$1):2 with lines lc rgb '#2ca02c' notitle");
        plot("mesh",
             "Finite-element mesh of the liquid at h = " + g(m_rep / m_u.L) + " " + L + " (" +
                 std::to_string(m_rep_triangles) + " triangles, " + std::to_string(m_rep_unknowns) +
                 " unknowns).",
             "set datafile separator whitespace\nset size ratio -1\nset xlabel 'r [" + L +
                 "]'\nset ylabel 'z [" + L +
                 "]'\nplot 'data/mesh_edges.dat' using 1:2 with lines lw 0.5 lc rgb '#444444' "
                 "title 'elements'");
        plot("surface_modes",
             "Free-surface profiles Psi(r, h) of the first modes of m = 0, 1, 2 at h = " +
                 g(m_rep / m_u.L) + " " + L + " (each scaled to max |Psi| = 1).",
             "set xlabel 'r [" + L + "]'\nset ylabel 'Psi / max|Psi| [-]'\n" + six_styles() +
                 "plot for [k=2:" + std::to_string(1 + 3 * profile_modes) +
                 "] 'data/surface_modes.csv' using 1:k with lines ls (k-1) title columnheader(k)");
        plot("potential",
             "Velocity potential of the first lateral mode (m = 1, n = 1) at h = " +
                 g(m_rep / m_u.L) + " " + L +
                 " in the meridian plane, scaled to max |Psi| = 1 on the free surface: colour, "
                 "labelled contour lines and the wall.",
             "set datafile separator whitespace\nset view map\nset size ratio -1\nset xlabel 'r [" +
                 L + "]'\nset ylabel 'z [" + L + "]'\nset xrange [" + g(m_potential_box[0]) + ":" +
                 g(m_potential_box[1]) + "]\nset yrange [" + g(m_potential_box[2]) + ":" +
                 g(m_potential_box[3]) +
                 "]\nset cblabel 'Psi / max|Psi| on the surface [-]'\nset palette rgbformulae "
                 "33,13,10\n"
                 // The contour lines first, into a table, then one 2D plot: the map, the lines,
                 // their levels as labels and the wall drawn over the map's edge.
                 "set contour base\nset cntrparam levels incremental -1,0.2,1\nunset surface\nset "
                 "table 'figures/potential_contours.dat'\n"
                 "splot 'data/potential_m1_n1.dat' using 1:2:3 with lines notitle\nunset "
                 "table\nunset contour\nset key outside right top box\n"
                 "plot 'data/potential_m1_n1.dat' using 1:2:3 with image notitle, "
                 "'figures/potential_contours.dat' using 1:2 with lines "
                 "lc rgb 'black' lw 1 title 'contours of Psi', 'figures/potential_contours.dat' "
                 "using 1:2:(sprintf('%.1f', $3)) every 60 "
                 "with labels boxed font ',9' notitle, 'data/contour.dat' using 1:2 with lines lw "
                 "3 lc rgb '#333333' title 'wall'");
        const std::string cmp = "'data/comparison.csv'", rows = "'data/table_rows.csv'",
                          band = "'data/geometry_band.csv'";
        const bool table = has_table_values();
        // Distinct colours and dash types; the table under review drawn as markers at its rows.
        const std::string styles = "set style line 1 lc rgb '#1f4e79' lw 2.5 dt 1\nset style line "
                                   "2 lc rgb '#d62728' pt 7 ps 0.6 lw 1\n"
                                   "set style line 3 lc rgb '#ff7f0e' pt 9 ps 0.6 lw 1\nset style "
                                   "line 4 lc rgb '#2ca02c' lw 1.5 dt 2\n"
                                   "set style line 5 lc rgb '#9467bd' lw 1.5 dt 4\nset style line "
                                   "6 lc rgb '#8c8c8c' lw 1\n"
                                   "set style line 7 lc rgb '#17becf' lw 1.5 dt 3\nset style fill "
                                   "transparent solid 0.25 noborder\n";
        struct Quantity {
            std::string name, fig, fem, table, label, unit;
            double scale;
        };
        const Quantity quantities[] = {
            {"lambda", "lambda", "fem_lambda", "table_lambda_fcs",
             "lambda = omega / sqrt(a_x / a) [-]", "", 1.0},
            {"slosh_mass", "mass", "fem_slosh_mass_" + M, "table_slosh_mass_" + M,
             "slosh mass [" + M + "]", M, m_u.M},
            {"slosh_xcg_from_surface", "xcg", "fem_slosh_xcg_from_surface_" + L,
             "table_slosh_xcg_from_surface_" + L, "slosh XCG below the surface [" + L + "]", L,
             m_u.L}};
        const std::string captions[] = {
            "Frequency factor lambda = omega / sqrt(a_x / a) of the first lateral mode over the "
            "fill: FEM (line) against the published "
            "table at its rows (markers) and the legacy methods.",
            "First slosh mass over the fill: FEM (line) against the published table at its rows "
            "(markers) and the legacy methods.",
            "Depth of the first slosh mass below the free surface (NSTS 08209 'slosh XCG from "
            "surface'): FEM against the table at its "
            "rows (markers) and the legacy methods."};
        for (int q = 0; q < 3; ++q) {
            const Quantity& x = quantities[q];
            const std::string u = x.unit.empty() ? "" : "_" + x.unit;
            std::string p = "plot " + cmp + " using 1:" + comparison_ref(x.fem) +
                            " with lines ls 1 title 'FEM'";
            if (table) {
                p += ", " + cmp + " using 1:" + comparison_ref(x.table) +
                     " with points ls 2 title 'table" + (q == 0 ? " FCS" : "") + " (rows)'";
                if (q == 0)
                    p += ", " + cmp + " using 1:" + comparison_ref("table_lambda_gnc") +
                         " with points ls 3 title 'table GN&C (rows)'";
            }
            const std::string stem = q == 0 ? "lambda" : x.name;
            p += ", " + cmp + " using 1:" + comparison_ref("equivalent_cylinder_" + stem + u) +
                 " with lines ls 4 title 'equivalent cylinder', " + cmp +
                 " using 1:" + comparison_ref("bessel_series_" + stem + u) +
                 " with lines ls 5 title 'Bessel series'";
            plot(x.fig, captions[q], hx + styles + "set ylabel '" + x.label + "'\n" + p);
            // Differences from the FEM, in %: the table with its tolerance as error bars, the FEM's
            // discretisation error and the geometry band around zero.
            const std::string tcol = q == 0 ? "lambda_fcs" : x.name;
            // The range of the differences themselves: a tolerance bar of a nearly empty tank (2
            // slug on a 2 slug mass) must not flatten every curve.
            double lo = 0, hi = 0;
            for (const auto& r : m_rows)
                for (const Triple* t : {&r.table, &r.cylinder, &r.ritz}) {
                    const double v = percent((*t).*(q == 0   ? &Triple::lambda
                                                    : q == 1 ? &Triple::mass
                                                             : &Triple::xcg),
                                             r.fem.*(q == 0   ? &Triple::lambda
                                                     : q == 1 ? &Triple::mass
                                                              : &Triple::xcg));
                    if (std::isfinite(v))
                        lo = std::min(lo, v), hi = std::max(hi, v);
                }
            constexpr double margin = 0.1; // of the range, on either side
            const double pad = margin * std::max(hi - lo, 1.0);
            std::string d = "set yrange [" + g(lo - pad, 3) + ":" + g(hi + pad, 3) +
                            "]\nset ylabel 'difference from the FEM [%]'\nplot ";
            d += cmp + " using 1:(100*" + comparison_ref("fem_" + stem + "_error" + u) + "/" +
                 comparison_ref(x.fem) + "):(-100*" + comparison_ref("fem_" + stem + "_error" + u) +
                 "/" + comparison_ref(x.fem) +
                 ") with filledcurves ls 6 title 'FEM discretisation error'";
            if (!m_band.empty())
                d += ", " + band + " using 1:(0):(100*" + band_ref(stem + "_geometry_band" + u) +
                     "/" + band_ref("fem_" + stem + u) +
                     ") with yerrorbars ls 7 pt 0 title 'FEM geometry band'";
            if (table) {
                d += ", " + rows + " using 3:" + row_ref(tcol + "_diff_percent") + ":(100*" +
                     row_ref(tcol + "_tolerance" + u) + "/" + row_ref("fem_" + stem + u) +
                     ") with yerrorbars ls 2 title 'table" + (q == 0 ? " FCS" : "") +
                     " (bars: its tolerance)'";
                if (q == 0)
                    d += ", " + rows + " using 3:" + row_ref("lambda_gnc_diff_percent") +
                         " with points ls 3 title 'table GN&C'";
            }
            d += ", " + cmp +
                 " using 1:" + comparison_ref("equivalent_cylinder_" + stem + "_diff_percent") +
                 " with lines ls 4 title 'equivalent cylinder', " + cmp +
                 " using 1:" + comparison_ref("bessel_series_" + stem + "_diff_percent") +
                 " with lines ls 5 title 'Bessel series'";
            plot(x.fig + "_diff",
                 "Difference of the " +
                     std::string(q == 0   ? "frequency factor"
                                 : q == 1 ? "slosh mass"
                                          : "slosh XCG") +
                     " from the FEM in % of the FEM value: the table at its rows with its own "
                     "tolerance as bars; around zero the FEM's "
                     "discretisation error (shaded) and its geometry band (bars, at the fills of "
                     "section 4).",
                 hx + styles + d);
        }
        const std::string sw = "'data/sweep.csv'";
        plot("higher_modes",
             "Frequency factors of the first " + std::to_string(m_o.modes) +
                 " lateral (m = 1) modes over the fill.",
             hx + six_styles() + "set ylabel 'lambda_n [-]'\nplot " + sw + " using 2:" +
                 column_ref("lambda") + " with lines ls 1 title 'n = 1'" + higher_mode_plots(sw));
        plot("analog",
             "Masses of the analog as fractions of the liquid mass: first slosh mass, fixed mass "
             "(modes kept) and impulsive mass; sum-rule residual.",
             hx + six_styles() +
                 "set ylabel 'fraction of liquid mass [-]'\nset y2label 'sum-rule residual "
                 "[-]'\nset y2tics\nset logscale y2\nplot " +
                 sw + " using 2:($4/$10) with lines ls 1 title 'slosh mass, mode 1', " + sw +
                 " using 2:(" + column_ref("fixed_mass_" + mass_tag()) +
                 "/$10) with lines ls 2 title 'fixed mass (modes kept)', " + sw + " using 2:(" +
                 column_ref("impulsive_mass_" + mass_tag()) +
                 "/$10) every 4 with points ls 3 title 'impulsive mass', " + sw + " using 2:(abs(" +
                 column_ref("sum_rule_residual_" + mass_tag()) +
                 ")/$10) axes x1y2 with lines ls 4 title 'sum-rule residual (right)'");
        plot("analog_inertia",
             "Fixed-mass height z_0 above the lowest point and fixed-mass pitch inertia I_0 over "
             "the fill.",
             hx + "set ylabel 'z_0 [" + L + "]'\nset y2label 'I_0 [" + m_u.i +
                 "]'\nset y2tics\nplot " + sw + " using 2:" + column_ref("fixed_mass_height_" + L) +
                 " with lines lw 2 title 'z_0', " + sw +
                 " using 2:" + column_ref("fixed_inertia_" + inertia_tag()) +
                 " axes x1y2 with lines title 'I_0 (right)'");
        draw_figures();
    }

    // Six line styles, distinct in colour and in dash type (points for style 3).
    static std::string six_styles() {
        return "set style line 1 lc rgb '#1f4e79' lw 2 dt 1\nset style line 2 lc rgb '#d62728' lw "
               "2 dt 2\n"
               "set style line 3 lc rgb '#2ca02c' lw 2 dt 3 pt 6 ps 0.8\nset style line 4 lc rgb "
               "'#ff7f0e' lw 2 dt 4\n"
               "set style line 5 lc rgb '#9467bd' lw 2 dt 5\nset style line 6 lc rgb '#8c564b' lw "
               "2 dt 6\n";
    }

    static std::string ref_in(const std::vector<std::string>& header, const std::string& name,
                              const char* file) {
        for (std::size_t k = 0; k < header.size(); ++k)
            if (header[k] == name)
                return "($" + std::to_string(k + 1) + ")";
        throw std::runtime_error(std::string("report: no column ") + name + " in " + file);
    }
    std::string comparison_ref(const std::string& name) const {
        std::vector<std::string> h;
        for (const auto& c : m_columns)
            h.push_back(c.name);
        return ref_in(h, name, "data/comparison.csv");
    }
    std::string header_of(const std::string& file) const {
        std::ifstream in(m_stage / "data" / file);
        std::string line;
        std::getline(in, line);
        return line;
    }
    std::string csv_ref(const std::string& file, const std::string& name) const {
        std::vector<std::string> h;
        std::stringstream ss(header_of(file));
        for (std::string c; std::getline(ss, c, ',');)
            h.push_back(c);
        return ref_in(h, name, file.c_str());
    }
    std::string row_ref(const std::string& name) const { return csv_ref("table_rows.csv", name); }
    std::string band_ref(const std::string& name) const {
        return csv_ref("geometry_band.csv", name);
    }

    std::string mass_tag() const { return m_u.imperial ? "slug" : "kg"; }
    std::string inertia_tag() const { return m_u.imperial ? "slug_ft2" : "kg_m2"; }
    std::vector<std::string> sweep_header() const {
        std::vector<std::string> h;
        const auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
        for (const auto& c : cols)
            h.push_back(c.name);
        return h;
    }
    std::string column_ref(const std::string& name) const {
        const auto h = sweep_header();
        for (std::size_t k = 0; k < h.size(); ++k)
            if (h[k] == name)
                return "($" + std::to_string(k + 1) + ")";
        throw std::runtime_error("report: no sweep column " + name);
    }
    std::string higher_mode_plots(const std::string& sw) const {
        std::string s;
        for (int n = 2; n <= m_o.modes; ++n)
            s += ", " + sw + " using 2:" + column_ref("lambda_" + std::to_string(n)) +
                 " with lines ls " + std::to_string(n) + " title 'n = " + std::to_string(n) + "'";
        return s;
    }

    // ---- The table's columns under review, in report units ----
    struct TableColumnSpec {
        std::string key, label,
            unit;                // key: column stem in data/table_rows.csv; unit "" = dimensionless
        double scale, tolerance; // report unit in SI; the table's tolerance in report units
        std::function<double(const ComparisonRow&)> table, fem, error;
    };
    // The table's tolerances (NSTS 08209 3.3.1.2: slug and in) in report units.
    double mass_tolerance() const { return m_tol.slosh_mass * slug_kg / m_u.M; }
    double xcg_tolerance() const { return m_tol.xcg * inch_m / m_u.L; }
    std::vector<TableColumnSpec> table_columns() const {
        const double L = m_u.L, M = m_u.M;
        return {{"lambda_fcs", "FCS lambda", "", 1.0, m_tol.lambda,
                 [](const ComparisonRow& r) { return r.table.lambda; },
                 [](const ComparisonRow& r) { return r.fem.lambda; },
                 [](const ComparisonRow& r) { return r.fem_error.lambda; }},
                {"lambda_gnc", "GN&C lambda", "", 1.0, m_tol.lambda,
                 [](const ComparisonRow& r) { return r.table_gnc; },
                 [](const ComparisonRow& r) { return r.fem.lambda; },
                 [](const ComparisonRow& r) { return r.fem_error.lambda; }},
                {"slosh_mass", "slosh mass", m_u.m, M, mass_tolerance(),
                 [](const ComparisonRow& r) { return r.table.mass; },
                 [](const ComparisonRow& r) { return r.fem.mass; },
                 [](const ComparisonRow& r) { return r.fem_error.mass; }},
                {"slosh_xcg_from_surface", "slosh XCG (depth below the surface)", m_u.l, L,
                 xcg_tolerance(), [](const ComparisonRow& r) { return r.table.xcg; },
                 [](const ComparisonRow& r) { return r.fem.xcg; },
                 [](const ComparisonRow& r) { return r.fem_error.xcg; }}};
    }
    // Within the table's tolerance: |table - FEM| <= tolerance + the FEM's discretisation error.
    static bool passes(const TableColumnSpec& c, const ComparisonRow& r) {
        return std::abs(c.table(r) - c.fem(r)) / c.scale <= c.tolerance + c.error(r) / c.scale;
    }
    bool has_table_values() const {
        return std::any_of(m_rows.begin(), m_rows.end(),
                           [](const ComparisonRow& r) { return std::isfinite(r.table.lambda); });
    }

    // ---- Uncertainty of the geometry: the table's thinning tolerances and the wall interpolation
    // ----
    struct BandRow {
        std::size_t row;                      // index into m_rows
        Triple radius, height, interpolation; // largest |change| of each quantity, SI
        Triple total() const {
            return {radius.lambda + height.lambda + interpolation.lambda,
                    radius.mass + height.mass + interpolation.mass,
                    radius.xcg + height.xcg + interpolation.xcg};
        }
    };
    void geometry_band() {
        if (m_tank.table_walls.empty() || m_tank.contour.segments().size() != 1) {
            m_band_note = "not computed: the band needs a wall that is one tabulated segment";
            return;
        }
        const TableContour& w = m_tank.table_walls.front();
        // The fills: the table rows nearest to the case's own fill levels, and the rows flagged as
        // geometry artefacts (where the band shows why).
        std::vector<std::size_t> pick;
        for (double f : m_tank.fills) {
            std::size_t best = 0;
            for (std::size_t k = 1; k < m_rows.size(); ++k)
                if (std::abs(m_rows[k].h - f) < std::abs(m_rows[best].h - f))
                    best = k;
            pick.push_back(best);
        }
        for (std::size_t k = 0; k < m_rows.size(); ++k)
            if (!m_assess[k].geometry_artefact.empty())
                pick.push_back(k);
        std::sort(pick.begin(), pick.end());
        pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
        const Tolerances tol;
        const double dr = tol.radius * inch_m,
                     dh = tol.height * inch_m; // the tolerances are in inches
        auto wall_with = [&](mesh::CurvePtr c) {
            mesh::Contour k;
            k.add(std::move(c));
            return k.close();
        };
        std::vector<double> plus = w.r, minus = w.r;
        for (auto& r : plus)
            r += dr;
        for (auto& r : minus)
            r = std::max(r - dr, 0.5 * r);
        // Straight segments between the rows: the monotone cubic through points that split every
        // interval in three is exactly linear on the middle third and turns within the outer
        // thirds (a shape-preserving cubic is linear between collinear data).
        std::vector<double> zl, rl;
        for (std::size_t i = 0; i + 1 < w.z.size(); ++i)
            for (int q = 0; q < 3; ++q) {
                zl.push_back(w.z[i] + (w.z[i + 1] - w.z[i]) * q / 3.0);
                rl.push_back(w.r[i] + (w.r[i + 1] - w.r[i]) * q / 3.0);
            }
        zl.push_back(w.z.back()), rl.push_back(w.r.back());
        const mesh::BoundaryLoop walls[] = {
            wall_with(std::make_shared<mesh::TabulatedCurve>(w.z, plus)),
            wall_with(std::make_shared<mesh::TabulatedCurve>(w.z, minus)),
            wall_with(std::make_shared<mesh::TabulatedCurve>(zl, rl))};
        struct Job {
            std::size_t pick;
            const mesh::BoundaryLoop* loop;
            double h;
            Triple value;
        };
        std::vector<Job> jobs;
        for (std::size_t p = 0; p < pick.size(); ++p) {
            const double h = m_rows[pick[p]].h;
            jobs.push_back({p, &walls[0], h, {}});
            jobs.push_back({p, &walls[1], h, {}});
            jobs.push_back({p, &walls[2], h, {}});
            jobs.push_back({p, &m_loop, std::min(h + dh, 0.5 * (h + m_loop.z_max)), {}});
            jobs.push_back({p, &m_loop, std::max(h - dh, 0.5 * (h + m_loop.z_min)), {}});
        }
        auto s = fem::preset(m_o.preset);
        s.orders = {1};
        s.modes = 1;
        std::atomic<std::size_t> next{0};
        std::vector<std::exception_ptr> errors(jobs.size());
        auto work = [&] {
            for (std::size_t i; (i = next++) < jobs.size();)
                try {
                    fem::SloshProblem p(*jobs[i].loop, jobs[i].h, s);
                    p.setup();
                    p.solve();
                    const auto a = p.analog(m_tank.density, m_tank.axial_acceleration);
                    const auto& m1 = a.modes.at(0);
                    jobs[i].value = {std::sqrt(m1.kappa * p.region().surface_radius()), m1.mass,
                                     m1.depth};
                } catch (...) {
                    errors[i] = std::current_exception();
                }
        };
        std::vector<std::thread> pool;
        for (int j = 1; j < m_settings.jobs; ++j)
            pool.emplace_back(work);
        work();
        for (auto& t : pool)
            t.join();
        for (std::size_t i = 0; i < jobs.size(); ++i)
            if (errors[i]) {
                try {
                    std::rethrow_exception(errors[i]);
                } catch (const std::bad_alloc&) {
                    throw; // a resource failure (exit 6), not a numerical one
                } catch (const std::exception& e) {
                    throw fem::NumericalError("report: geometry band at h = " +
                                              g(jobs[i].h / m_u.L) + " " + m_u.l + ": " + e.what());
                }
            }
        for (std::size_t p = 0; p < pick.size(); ++p) {
            const ComparisonRow& r = m_rows[pick[p]];
            auto change = [&](const Triple& v) {
                return Triple{std::abs(v.lambda - r.fem.lambda), std::abs(v.mass - r.fem.mass),
                              std::abs(v.xcg - r.fem.xcg)};
            };
            auto larger = [](const Triple& a, const Triple& b) {
                return Triple{std::max(a.lambda, b.lambda), std::max(a.mass, b.mass),
                              std::max(a.xcg, b.xcg)};
            };
            const Job* j = &jobs[5 * p];
            m_band.push_back({pick[p], larger(change(j[0].value), change(j[1].value)),
                              larger(change(j[3].value), change(j[4].value)), change(j[2].value)});
        }
        slosh::mesh::TextStream c;
        const std::string L = m_u.l, M = m_u.m;
        std::vector<std::string> names = {"surface_height_" + L, "table_row"};
        for (const std::string q : {"lambda", "slosh_mass", "slosh_xcg_from_surface"}) {
            const std::string u = q == "lambda" ? "" : q == "slosh_mass" ? "_" + M : "_" + L;
            for (const char* part : {"", "_error", "_radius_band", "_height_band",
                                     "_interpolation_band", "_geometry_band"})
                names.push_back(
                    (std::string(part).empty() || std::string(part) == "_error" ? "fem_" : "") + q +
                    part + u);
        }
        c << csv_header(names);
        for (const auto& b : m_band) {
            const ComparisonRow& r = m_rows[b.row];
            c << g(r.h / m_u.L, 10) << ","
              << (r.table_row.row ? std::to_string(r.table_row.row) : "");
            const Triple t = b.total();
            const double scale[] = {1.0, m_u.M, m_u.L};
            const double Triple::*get[] = {&Triple::lambda, &Triple::mass, &Triple::xcg};
            for (int q = 0; q < 3; ++q)
                for (const Triple* v :
                     {&r.fem, &r.fem_error, &b.radius, &b.height, &b.interpolation, &t})
                    c << "," << g(v->*get[q] / scale[q], 10);
            c << "\n";
        }
        spit(m_stage / "data" / "geometry_band.csv", c.str());
    }

    // ---- Verdict ----
    // Fill ranges (merged over consecutive rows where `keep` holds), each with its regions.
    std::string ranges_with_regions(const std::function<bool(std::size_t)>& keep) const {
        std::string out;
        for (std::size_t i = 0; i < m_rows.size();) {
            if (!keep(i)) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j + 1 < m_rows.size() && keep(j + 1))
                ++j;
            std::vector<std::string> names;
            for (std::size_t k = i; k <= j; ++k) {
                const std::string n = region_name(m_assess[k].region);
                if (std::find(names.begin(), names.end(), n) == names.end())
                    names.push_back(n);
            }
            std::string joined;
            for (const auto& n : names)
                joined += (joined.empty() ? "" : ", ") + n;
            out += (out.empty() ? "" : "; ") + g(m_rows[i].h / m_u.L, 5) +
                   (j > i ? "-" + g(m_rows[j].h / m_u.L, 5) : "") + " " + m_u.l + " (" + joined +
                   ")";
            i = j + 1;
        }
        return out.empty() ? "none" : out;
    }

    std::string verdict() const {
        slosh::mesh::TextStream s;
        const std::string L = m_u.l, M = m_u.m;
        if (!has_table_values()) {
            s << "<p>The case names no published table: the report compares the FEM with the "
                 "legacy methods only "
                 "(sections 4 and 5).</p>\n";
            return s.str();
        }
        if (m_check_done) {
            // The table "is" the equivalent cylinder when that model reproduces nearly all of its
            // rows within the table's tolerances.
            constexpr double reproduced_fraction = 0.95;
            const int off = m_findings.count("out-of-tolerance");
            const bool is_cylinder =
                m_findings.checked > 0 &&
                m_findings.checked - off >= reproduced_fraction * m_findings.checked;
            s << "<p>The table under review "
              << (is_cylinder ? "is the <b>equivalent cylinder</b>"
                              : "is <b>not</b> reproduced by the equivalent cylinder")
              << " of NSTS 08209 section 3.3.1.2: slosh check-table recomputes "
              << m_findings.checked << " of its " << m_findings.rows
              << " rows from their own volume and radius, and " << off
              << " of them differ from that model by more than the table's "
              << "tolerances (section 8). "
              << "The FEM solves the potential-flow problem that model approximates by a cylinder "
                 "on the tank's own contour, the "
                 "wall read from the table's radius column. Differences below are table minus FEM, "
                 "in % of the FEM value; a row <b>holds</b> where |table - FEM| is "
                 "within the table's tolerance (lambda "
              << g(m_tol.lambda) << ", slosh mass " << g(mass_tolerance()) << " " << M
              << ", slosh XCG " << g(xcg_tolerance()) << " " << L
              << ") plus the FEM's discretisation error.</p>\n";
        }
        // Rows set aside from the headline numbers, and rows where the tank differs.
        auto flagged = [&](std::size_t k) { return m_assess[k].flagged(); };
        const std::string vol =
            ranges_with_regions([&](std::size_t k) { return m_assess[k].volume_differs; });
        const std::string geo = ranges_with_regions(
            [&](std::size_t k) { return !m_assess[k].geometry_artefact.empty(); });
        s << "<p><b>Rows set aside</b> (shown in section 5, left out of the statements below): "
             "geometry artefacts at "
          << geo;
        for (std::size_t k = 0; k < m_rows.size(); ++k)
            if (!m_assess[k].geometry_artefact.empty()) {
                s << ": " << escape(m_assess[k].geometry_artefact);
                break;
            }
        s << ".</p>\n<p><b>Where the tank differs</b> (marked V in section 5): "
          << volume_finding(vol) << "</p>\n";
        s << "<ul>\n";
        // Standard gravity in ft/s^2 as NSTS 08209 rounds it, or in m/s^2.
        const double g0 = m_u.imperial ? 32.174 : standard_gravity;
        const std::string force = m_u.imperial ? "lbf" : "N",
                          moment = m_u.imperial ? "lbf in" : "N m";
        // Moments with the report's length unit: slug in (lbf in per g) or kg m (N m per g).
        const double arm = m_u.L;
        for (const auto& c : table_columns()) {
            double worst = 0;
            std::size_t at = m_rows.size();
            for (std::size_t k = 0; k < m_rows.size(); ++k) {
                const double d = percent(c.table(m_rows[k]), c.fem(m_rows[k]));
                if (!flagged(k) && std::isfinite(d) && std::abs(d) > std::abs(worst))
                    worst = d, at = k;
            }
            if (at == m_rows.size())
                continue;
            const bool depth = c.key == "slosh_xcg_from_surface";
            const std::string sense =
                depth ? (worst < 0 ? "too shallow" : "too deep") : (worst < 0 ? "low" : "high");
            constexpr double within_percent =
                1.0; // the threshold the legacy-method summary also uses
            s << "<li><b>" << escape(c.label) << "</b>: the table is " << sense << " by up to "
              << g(std::abs(worst), 3) << " % in the " << region_name(m_assess[at].region) << " ("
              << (c.unit.empty() ? "lambda " : "") << g(c.table(m_rows[at]) / c.scale, 5)
              << " against " << g(c.fem(m_rows[at]) / c.scale, 6)
              << (c.unit.empty() ? "" : " " + c.unit) << " at h = " << g(m_rows[at].h / m_u.L)
              << " " << L << ", row " << m_rows[at].table_row.row << ", source line "
              << m_rows[at].table_row.source_line << "). By region:";
            for (TankRegion reg : {TankRegion::aft_dome, TankRegion::barrel, TankRegion::ogive,
                                   TankRegion::forward_dome, TankRegion::nose}) {
                double lo = 1e300, hi = -1e300;
                for (std::size_t k = 0; k < m_rows.size(); ++k) {
                    const double d = percent(c.table(m_rows[k]), c.fem(m_rows[k]));
                    if (m_assess[k].region == reg && !flagged(k) && std::isfinite(d))
                        lo = std::min(lo, d), hi = std::max(hi, d);
                }
                if (lo <= hi)
                    s << " " << region_name(reg) << " " << g(lo, 3) << " to " << g(hi, 3) << " %;";
            }
            s << " within its own tolerance at " << ranges_with_regions([&](std::size_t k) {
                return !flagged(k) && std::isfinite(c.table(m_rows[k])) && passes(c, m_rows[k]);
            }) << "; within 1 % at "
              << ranges_with_regions([&](std::size_t k) {
                     return !flagged(k) && std::abs(percent(c.table(m_rows[k]),
                                                            c.fem(m_rows[k]))) <= within_percent;
                 })
              << ".";
            if (m_assess[at].volume_differs)
                s << " (At that row the tank differs: see above.)";
            if (c.key == "slosh_mass" || depth) {
                // Consequence: the slosh force (m_1 per g of lateral acceleration) and its moment
                // about the free surface (m_1 d_1).
                double worst_m = 0, worst_md = 0, md_pct = 0;
                std::size_t at_m = 0, at_md = 0;
                for (std::size_t k = 0; k < m_rows.size(); ++k) {
                    const auto& r = m_rows[k];
                    if (flagged(k) || !std::isfinite(r.table.mass))
                        continue;
                    const double dm = r.table.mass - r.fem.mass,
                                 dmd = r.table.mass * r.table.xcg - r.fem.mass * r.fem.xcg;
                    if (std::abs(dm) > std::abs(worst_m))
                        worst_m = dm, at_m = k;
                    if (std::abs(dmd) > std::abs(worst_md))
                        worst_md = dmd, at_md = k,
                        md_pct = percent(r.table.mass * r.table.xcg, r.fem.mass * r.fem.xcg);
                }
                if (c.key == "slosh_mass")
                    s << " Consequence: the table's slosh mass is "
                      << g(std::abs(worst_m) / m_u.M, 4) << " " << M
                      << (worst_m < 0 ? " short" : " over") << " at " << g(m_rows[at_m].h / m_u.L)
                      << " " << L << ", a slosh force " << g(std::abs(worst_m) / m_u.M * g0, 4)
                      << " " << force << (worst_m < 0 ? " too small" : " too large")
                      << " per g of lateral acceleration.";
                else
                    s << " Consequence: with the slosh mass, the table's m_1 d_1 is "
                      << g(std::abs(worst_md) / (m_u.M * arm), 4) << " "
                      << (m_u.imperial ? "slug in" : "kg m") << (worst_md < 0 ? " short" : " over")
                      << " (" << g(md_pct, 3) << " %, at " << g(m_rows[at_md].h / m_u.L) << " " << L
                      << "): the slosh force's moment about the free surface is off by "
                      << g(std::abs(worst_md) / (m_u.M * arm) * g0, 4) << " " << moment
                      << " per g of lateral acceleration.";
            }
            s << "</li>\n";
        }
        s << "</ul>\n<p><b>What the error bars cover.</b> The FEM values carry their "
             "discretisation error only (element orders "
             "p - 1, p, p + 1 on each fill's mesh; section 7), at most "
          << g(100 * max_relative_error(), 2) << " % of lambda here. ";
        if (!m_band.empty()) {
            double lam = 0, mass = 0, xcg = 0;
            for (const auto& b : m_band) {
                const auto t = b.total();
                const auto& r = m_rows[b.row];
                if (m_assess[b.row].flagged())
                    continue;
                lam = std::max(lam, 100 * t.lambda / r.fem.lambda),
                mass = std::max(mass, 100 * t.mass / r.fem.mass),
                xcg = std::max(xcg, 100 * t.xcg / r.fem.xcg);
            }
            s << "The geometry is less certain than the mesh: the table's own thinning tolerances "
                 "(radius "
              << g(Tolerances{}.radius * inch_m / m_u.L) << " " << L << ", height "
              << g(Tolerances{}.height * inch_m / m_u.L) << " " << L
              << ") and the wall's interpolation (monotone cubic against straight segments) move "
                 "lambda by up to "
              << g(lam, 2) << " %, the slosh mass by " << g(mass, 2) << " % and the slosh XCG by "
              << g(xcg, 2) << " % at the " << m_band.size()
              << " fills of the geometry band (section 4; rows set aside excluded).";
        } else {
            s << "Geometry band " << escape(m_band_note) << ".";
        }
        s << "</p>\n";
        return s.str();
    }
    double max_relative_error() const {
        double worst = 0;
        for (const auto& r : m_rows)
            worst = std::max(worst, r.fem_error.lambda / r.fem.lambda);
        return worst;
    }

    std::string acceleration_text() const {
        return m_u.imperial ? g(m_tank.axial_acceleration / foot_m, 6) + " ft/s^2 (" +
                                  g(m_tank.axial_acceleration / standard_gravity, 4) + " g0)"
                            : g(m_tank.axial_acceleration) + " m/s^2";
    }
    std::string density_text() const {
        return m_u.imperial ? g(m_tank.density / (pound_kg / cubic_foot_m3), 6) + " lb/ft^3"
                            : g(m_tank.density) + " kg/m^3";
    }
    // The volume finding: where the table's liquid and the meshed liquid differ, by how much, and
    // what the table says about it.
    std::string volume_finding(const std::string& where) const {
        if (where == "none")
            return "nowhere: the table's liquid volume and the meshed volume agree within the "
                   "volume its tolerances allow.";
        double worst_rel = 0, worst_abs = 0, at_rel = 0, at_abs = 0;
        for (const auto& r : m_rows) {
            const double d = r.table_row.volume - r.volume,
                         p = percent(r.table_row.volume, r.volume);
            if (std::isfinite(p) && std::abs(p) > std::abs(worst_rel))
                worst_rel = p, at_rel = r.h;
            if (std::isfinite(d) && std::abs(d) > std::abs(worst_abs))
                worst_abs = d, at_abs = r.h;
        }
        slosh::mesh::TextStream s;
        const Tolerances tol;
        s << "at " << where
          << " the table's liquid volume and the meshed one (the liquid below the surface inside "
             "the wall through "
          << "the table's own radius column) differ by more than the table's tolerances allow "
             "there (the radius tolerance "
          << g(tol.radius * inch_m / m_u.L) << " " << m_u.l
          << " times the integral of 2 pi r dz plus the height tolerance "
          << g(tol.height * inch_m / m_u.L) << " " << m_u.l << " times pi r^2): by up to "
          << g(worst_rel, 3) << " % (at " << g(at_rel / m_u.L) << " " << m_u.l << ") and "
          << g(worst_abs / m_u.V, 4) << " " << m_u.v << " (at " << g(at_abs / m_u.L) << " " << m_u.l
          << ", " << region_name(m_regions->at(at_abs)) << "). "
          << "Where the difference is the table's own: its liquid volume is not the volume of "
             "revolution of its radius column"
          << (m_check_done ? " (slosh check-table finds " +
                                 std::to_string(m_findings.count("volume-contour")) +
                                 " volume increments beyond 2 % and " + g(cubic_foot_m3 / m_u.V) +
                                 " " + m_u.v + ", section 8)"
                           : std::string())
          << ". The table gives no reason; its only stated adjustment is the feedline volume "
             "subtracted below the adjustment "
             "station (NSTS 08209 section 3.3.1.2). "
          << "The slosh values compared at these rows belong in part to a different tank.";
        return s.str();
    }

    std::string assumptions() const {
        return "<ul>\n<li>Potential flow: inviscid, irrotational and incompressible liquid (no "
               "damping; baffle damping is not "
               "modelled).</li>\n<li>Linear, small-amplitude motion about a flat free surface; no "
               "surface tension (high Bond "
               "number).</li>\n<li>Rigid, axisymmetric wall: no tank elasticity, no baffles or "
               "internal hardware; the wall is the "
               "table's surface-radius column joined by a monotone (Fritsch-Carlson) cubic, flat "
               "rigid lids where the column "
               "ends off the axis.</li>\n<li>Constant axial acceleration " +
               acceleration_text() + " and uniform density " + density_text() +
               " (the case's propellant density).</li>\n<li>Only the first lateral (m = 1) mode is "
               "compared with the table; "
               "higher modes and the fixed mass are in section 7.</li>\n<li>Error bars are "
               "discretisation errors; the geometry band "
               "(section 4) is separate and covers a subset of the fills.</li>\n</ul>\n";
    }
    // ---- The per-row table: every compared fill against the table's own tolerances ----
    std::string flag_text(std::size_t k) const {
        std::string f;
        if (m_assess[k].volume_differs)
            f = "volume";
        if (!m_assess[k].geometry_artefact.empty())
            f += std::string(f.empty() ? "" : "+") + "geometry";
        return f;
    }
    void write_row_data() {
        const std::string L = m_u.l, V = m_u.imperial ? "ft3" : "m3";
        const double Vs = m_u.V;
        std::vector<std::string> names = {"table_row",
                                          "table_source_line",
                                          "surface_height_" + L,
                                          "region",
                                          "flag",
                                          "table_fluid_volume_" + V,
                                          "fluid_volume_" + V,
                                          "fluid_volume_diff_" + V,
                                          "table_fluid_volume_tolerance_" + V};
        const auto cols = table_columns();
        for (const auto& c : cols) {
            const std::string u =
                c.unit.empty() ? ""
                               : "_" + (c.unit == "slug ft^2" ? std::string("slug_ft2") : c.unit);
            const std::string fem = c.key.starts_with("lambda") ? "lambda" : c.key;
            for (const std::string& n :
                 {"table_" + c.key + u, "fem_" + fem + u, "fem_" + fem + "_error" + u,
                  c.key + "_diff" + u, c.key + "_diff_percent", c.key + "_tolerance" + u,
                  c.key + "_pass"})
                names.push_back(n);
        }
        slosh::mesh::TextStream o;
        o << csv_header(names);
        auto num = [](double v) { return std::isfinite(v) ? g(v, 10) : std::string(); };
        for (std::size_t k = 0; k < m_rows.size(); ++k) {
            const auto& r = m_rows[k];
            o << (r.table_row.row ? std::to_string(r.table_row.row) : "") << ","
              << (r.table_row.source_line ? std::to_string(r.table_row.source_line) : "") << ","
              << num(r.h / m_u.L) << "," << region_name(m_assess[k].region) << "," << flag_text(k)
              << "," << num(r.table_row.volume / Vs) << "," << num(r.volume / Vs) << ","
              << num((r.table_row.volume - r.volume) / Vs) << ","
              << num(r.table_row.volume_tolerance / Vs);
            for (const auto& c : cols) {
                const double t = c.table(r), f = c.fem(r);
                o << "," << num(t / c.scale) << "," << num(f / c.scale) << ","
                  << num(c.error(r) / c.scale) << "," << num((t - f) / c.scale) << ","
                  << num(percent(t, f)) << "," << num(std::isfinite(t) ? c.tolerance : NAN) << ","
                  << (std::isfinite(t) ? (passes(c, r) ? "pass" : "fail") : "");
            }
            o << "\n";
        }
        spit(m_stage / "data" / "table_rows.csv", o.str());
    }

    void row_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
        const std::string L = m_u.l, V = m_u.v;
        const auto cols = table_columns();
        h << "<h2>5. Values at every fill</h2>\n<p>One row per fill: the table's row number and "
             "the line of the source text it "
             "was transcribed from; liquid volume of the table and of the meshed contour (flag "
             "<b>V</b>: they differ by more than "
             "the table's tolerances allow, the radius tolerance times the integral of 2 pi r dz "
             "plus the height tolerance times pi r^2); for each table column "
             "its value, the FEM value with its discretisation error, the signed difference table "
             "- FEM, and <b>pass</b> where that "
             "is within the table's tolerance plus the FEM error. Flag <b>G</b>: geometry artefact "
             "(the verdict gives the cause). "
             "Every value is also in <code>data/table_rows.csv</code>.</p>\n<div "
             "style='overflow-x:auto'><table id='fills'>\n"
             "<tr><th>row</th><th>source line</th><th>h ["
          << L << "]</th><th>region</th><th>flag</th><th>V table [" << V << "]</th><th>V FEM [" << V
          << "]</th><th>V diff [%]</th>";
        md << "## 5. Values at every fill\n\n| row | source line | h [" << L
           << "] | region | flag | V table [" << V << "] | V FEM [" << V << "] | V diff [%] |";
        int ncol = 8;
        for (const auto& c : cols) {
            // Every column names its unit ([-]: lambda); the pass column its tolerance.
            const std::string u = " [" + (c.unit.empty() ? std::string("-") : c.unit) + "]";
            const std::string tol =
                c.unit.empty() ? "lambda " + g(c.tolerance) : g(c.tolerance) + " " + c.unit;
            h << "<th>table " << escape(c.label) << u << "</th><th>FEM" << u
              << " +/- error</th><th>diff" << u << " (%)</th><th>pass (tol. " << escape(tol)
              << ")</th>";
            md << " table " << c.label << u << " | FEM" << u << " | +/-" << u << " | diff" << u
               << " (%) | pass (tol. " << tol << ") |";
            ncol += 5;
        }
        h << "</tr>\n";
        md << "\n|";
        for (int k = 0; k < ncol; ++k)
            md << " --- |";
        md << "\n";
        for (std::size_t k = 0; k < m_rows.size(); ++k) {
            const auto& r = m_rows[k];
            const auto& a = m_assess[k];
            const std::string flag =
                std::string(a.volume_differs ? "V" : "") + (a.geometry_artefact.empty() ? "" : "G");
            const std::string row = r.table_row.row ? std::to_string(r.table_row.row) : "";
            const std::string line =
                r.table_row.source_line ? std::to_string(r.table_row.source_line) : "";
            const double dv = percent(r.table_row.volume, r.volume);
            h << "<tr><td>" << row << "</td><td>" << line << "</td><td>" << g(r.h / m_u.L)
              << "</td><td>" << region_name(a.region) << "</td><td>" << flag << "</td><td>"
              << g(r.table_row.volume / m_u.V, 7) << "</td><td>" << g(r.volume / m_u.V, 7)
              << "</td><td>" << g(dv, 3) << "</td>";
            md << "| " << row << " | " << line << " | " << g(r.h / m_u.L) << " | "
               << region_name(a.region) << " | " << flag << " | "
               << g(r.table_row.volume / m_u.V, 7) << " | " << g(r.volume / m_u.V, 7) << " | "
               << g(dv, 3) << " |";
            for (const auto& c : cols) {
                const double t = c.table(r), f = c.fem(r);
                const bool has = std::isfinite(t);
                const std::string pass = has ? (passes(c, r) ? "pass" : "fail") : "";
                h << "<td>" << g(t / c.scale, 6) << "</td><td>" << g(f / c.scale, 8) << " &plusmn; "
                  << g(c.error(r) / c.scale, 2) << "</td><td>" << g((t - f) / c.scale, 4) << " ("
                  << g(percent(t, f), 3) << ")</td><td>" << pass << "</td>";
                md << " " << g(t / c.scale, 6) << " | " << g(f / c.scale, 8) << " | "
                   << g(c.error(r) / c.scale, 2) << " | " << g((t - f) / c.scale, 4) << " ("
                   << g(percent(t, f), 3) << ") | " << pass << " |";
            }
            h << "</tr>\n";
            md << "\n";
        }
        h << "</table></div>\n";
        md << "\n";
    }

    void band_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
        h << "<h3>Geometry band</h3>\n";
        md << "### Geometry band\n\n";
        if (m_band.empty()) {
            h << "<p>Geometry band " << escape(m_band_note) << ".</p>\n";
            md << "Geometry band " << m_band_note << ".\n\n";
            return;
        }
        const Tolerances tol;
        h << "<p>The uncertainty the table's own geometry leaves, beside the discretisation error: "
             "the largest change of each "
             "FEM value when the wall's radius moves by +/- "
          << g(tol.radius * inch_m / m_u.L) << " " << m_u.l << ", the fill height by +/- "
          << g(tol.height * inch_m / m_u.L) << " " << m_u.l
          << " (the table's thinning tolerances, NSTS 08209 section 3.3.1.2), and when the wall "
             "runs in straight segments between "
             "the rows instead of the monotone cubic; the band is their sum. Computed at the table "
             "rows nearest to the case's own fill "
             "levels and at the rows flagged G ("
          << m_band.size()
          << " fills; each needs five more solutions). Data: "
             "<code>data/geometry_band.csv</code>.</p>\n"
          << "<table><tr><th>h [" << m_u.l
          << "]</th><th>region</th><th>lambda [-]</th><th>disc. error [-]</th><th>radius "
             "[-]</th><th>height [-]</th>"
             "<th>interp. [-]</th><th>band [%]</th><th>slosh mass ["
          << m_u.m << "]</th><th>disc. error [" << m_u.m << "]</th><th>band [%]</th><th>slosh XCG ["
          << m_u.l << "]</th><th>disc. error [" << m_u.l << "]</th><th>band [%]</th></tr>\n";
        md << "| h [" << m_u.l
           << "] | region | lambda [-] | disc. error [-] | radius [-] | height [-] | interp. [-] | "
              "band [%] | slosh mass ["
           << m_u.m << "] | disc. error [" << m_u.m << "] | band [%] | slosh XCG [" << m_u.l
           << "] | disc. error [" << m_u.l << "] | band [%] |\n|"
           << " --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
              "|\n";
        for (const auto& b : m_band) {
            const auto& r = m_rows[b.row];
            const auto t = b.total();
            const std::string cells[] = {g(r.h / m_u.L),
                                         region_name(m_assess[b.row].region),
                                         g(r.fem.lambda, 7),
                                         g(r.fem_error.lambda, 2),
                                         g(b.radius.lambda, 2),
                                         g(b.height.lambda, 2),
                                         g(b.interpolation.lambda, 2),
                                         g(100 * t.lambda / r.fem.lambda, 2),
                                         g(r.fem.mass / m_u.M, 7),
                                         g(r.fem_error.mass / m_u.M, 2),
                                         g(100 * t.mass / r.fem.mass, 2),
                                         g(r.fem.xcg / m_u.L, 7),
                                         g(r.fem_error.xcg / m_u.L, 2),
                                         g(100 * t.xcg / r.fem.xcg, 2)};
            h << "<tr>";
            md << "|";
            for (const auto& c : cells)
                h << "<td>" << c << "</td>", md << " " << c << " |";
            h << "</tr>\n";
            md << "\n";
        }
        h << "</table>\n";
        md << "\n";
    }

    std::string conclusions() const {
        slosh::mesh::TextStream s;
        const std::string L = m_u.l;
        double worst_fem = 0;
        for (const auto& r : m_rows)
            worst_fem = std::max(worst_fem, r.fem_error.lambda / r.fem.lambda);
        s << "<li>The FEM frequency factor of the first lateral mode carries an estimated "
             "discretisation error of at most "
          << g(100 * worst_fem, 2) << " % over the " << m_rows.size()
          << " fills (element-order hierarchy; the m = 1 mode's own error).</li>\n";
        const char* qn[] = {"lambda", "slosh mass", "slosh XCG"};
        auto get = [](const Triple& t, int q) {
            return q == 0 ? t.lambda : q == 1 ? t.mass : t.xcg;
        };
        for (int m = 0; m < 3; ++m) {
            const char* mn = m == 0   ? "equivalent cylinder"
                             : m == 1 ? "published table"
                                      : "Bessel series";
            if (m == 1)
                continue; // the table has the verdict above
            for (int q = 0; q < 3; ++q) {
                // The largest difference leaves out the rows set aside (geometry artefacts, a
                // different tank); the ranges below cover every fill.
                double worst = 0, at = 0;
                for (std::size_t k = 0; k < m_rows.size(); ++k) {
                    const auto& r = m_rows[k];
                    const Triple& t = m == 0 ? r.cylinder : m == 1 ? r.table : r.ritz;
                    const double d = std::abs(percent(get(t, q), get(r.fem, q)));
                    if (!m_assess[k].flagged() && std::isfinite(d) && d > worst)
                        worst = d, at = r.h;
                }
                auto diff = [&](const ComparisonRow& r) {
                    const Triple& t = m == 0 ? r.cylinder : m == 1 ? r.table : r.ritz;
                    return percent(get(t, q), get(r.fem, q));
                };
                s << "<li>" << mn << ", " << qn[q] << ": largest difference " << g(worst, 3)
                  << " % outside the rows set aside (at h = " << g(at / m_u.L) << " " << L
                  << "); beyond 1 %: " << exceedance_ranges(m_rows, diff, 1, m_u.L, L)
                  << "; beyond 5 %: " << exceedance_ranges(m_rows, diff, 5, m_u.L, L)
                  << "; beyond 10 %: " << exceedance_ranges(m_rows, diff, 10, m_u.L, L)
                  << ".</li>\n";
            }
        }
        if (m_check_done) {
            for (const auto& f : m_findings.findings)
                if (f.kind == "systematic")
                    s << "<li>Table validation: " << escape(f.reason) << ".</li>\n";
            s << "<li>Table validation: " << m_findings.count("garbled")
              << " unreadable or suspect rows, " << m_findings.count("out-of-tolerance")
              << " rows out of the table's tolerances, " << m_findings.count("volume-contour")
              << " volume increments inconsistent with the radius column.</li>\n";
        }
        return s.str();
    }

    // The damping and propellant-matrix sections solve problems of their own and depend on the
    // sweep's settings alone: with more than one job they run beside the figures (and each
    // other), their results taken when the documents are written.
    void start_sections() {
        const auto policy = m_settings.jobs > 1 ? std::launch::async : std::launch::deferred;
        m_damping =
            std::async(policy, [this] { return damping_section(m_tank, m_settings.problem); });
        m_lagrange = std::async(policy, [this] {
            return lagrange_section(m_tank, m_loop, m_fills, m_settings.problem);
        });
    }

    void write_documents() {
        const std::string L = m_u.l, M = m_u.m;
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
        h << "<h2>1. Verdict</h2>\n"
          << verdict() << "<h3>Legacy methods against the FEM</h3>\n<ul>\n"
          << conclusions() << "</ul>\n";
        md << "## 1. Verdict\n\n"
           << markdown(verdict()) << "\n### Legacy methods against the FEM\n\n"
           << strip_tags(conclusions()) << "\n";
        h << "<h2>Assumptions and limits</h2>\n" << assumptions();
        md << "## Assumptions and limits\n\n" << strip_tags(assumptions()) << "\n";

        h << "<h2>2. Inputs</h2>\n<p>Case file <code>" << escape(m_tank.path) << "</code>; liquid "
          << escape(m_tank.liquid) << ", density " << density_text() << "; axial acceleration "
          << acceleration_text() << ".</p>\n<pre>" << escape(inside_repository(slurp(m_tank.path)))
          << "</pre>\n";
        if (!m_tank.table.empty()) {
            const fs::path meta = fs::path(table_path()).replace_extension(".meta.toml");
            h << "<p>Published table <code>" << escape(table_path())
              << "</code>, provenance:</p>\n<pre>" << escape(inside_repository(slurp(meta)))
              << "</pre>\n";
            md << "Published table `" << table_path() << "`:\n\n```\n"
               << inside_repository(slurp(meta)) << "```\n\n";
        }
        h << "<p>Software: " << escape(mesh::cgal_version() + ", " + fem::library_versions())
          << ".</p>\n";
        h << "<p>Settings: preset " << m_o.preset << " (Lagrange P"
          << m_settings.problem.element_order << ", free-surface element size "
          << g(m_settings.problem.mesh.surface_size) << " times the surface radius a, global "
          << g(m_settings.problem.mesh.global_size) << " times a), orders m = 0, 1, 2, "
          << m_o.modes << " modes each; " << tolerance_statement() << "; " << m_fills.size()
          << " fills.</p>\n";
        md << "## 2. Inputs\n\nCase `" << m_tank.path << "`, density " << density_text()
           << ", axial acceleration " << acceleration_text()
           << ". Software: " << mesh::cgal_version() << ", " << fem::library_versions()
           << ". Preset " << m_o.preset << ", P" << m_settings.problem.element_order << ", "
           << tolerance_statement() << ", " << m_fills.size() << " fills.\n\n";
        figure(h, md, "contour");

        h << "<h2>3. Mesh and mode shapes</h2>\n";
        md << "## 3. Mesh and mode shapes\n\n";
        figure(h, md, "mesh");
        figure(h, md, "surface_modes");
        figure(h, md, "potential");
        h << "<p>Modes at h = " << g(m_rep / m_u.L) << " " << L << ": ";
        for (const auto& [m, n, lam] : m_mode_list)
            h << "(m " << m << ", n " << n << ") lambda " << g(lam, 7) << "; ";
        h << "</p>\n";

        h << "<h2>4. Fill sweeps against the legacy methods</h2>\n";
        md << "## 4. Fill sweeps\n\n";
        for (const char* f : {"lambda", "lambda_diff", "mass", "mass_diff", "xcg", "xcg_diff"})
            figure(h, md, f);
        band_table(h, md);

        row_table(h, md);

        h << "<h2>6. Higher modes and the full analog</h2>\n";
        md << "## 6. Higher modes and the full analog\n\n";
        for (const char* f : {"higher_modes", "analog", "analog_inertia"})
            figure(h, md, f);

        h << "<h2>7. Convergence study</h2>\n<p>The error bars of this report come from elements "
             "of order p - 1, p and p + 1 "
             "on each fill's mesh (docs/theory.md, \"Error estimates\"). Independently of them, at "
             "one fill of each region "
             "of the tank the preset is solved on three meshes, each 1.5 times finer in every "
             "size, to show the observed "
             "order of convergence in the mesh size beside the theory (2p for eigenvalues and the "
             "analog's values on a mesh "
             "graded into the corners; at most order 4 on a tabulated wall, which is only once "
             "differentiable at its rows).</p>\n";
        md << "## 7. Convergence study\n\nError bars: elements of order p - 1, p, p + 1 on each "
              "fill's mesh. Below: three "
              "meshes each 1.5 times finer at one fill per region, observed order in the mesh size "
              "beside the theory (2p; at "
              "most order 4 on a tabulated wall).\n\n";
        for (const auto& cf : m_conv_fills) {
            h << "<h3>h = " << g(cf.fill / m_u.L) << " " << L << " (" << cf.region << ")</h3>\n<p>"
              << cf.levels[0].unknowns << ", " << cf.levels[1].unknowns << ", "
              << cf.levels[2].unknowns << " unknowns; theoretical order " << g(cf.theory, 2) << ". "
              << escape(order_sentence(cf)) << "</p>\n"
              << "<table><tr><th>quantity</th><th>unit</th><th>coarse</th><th>medium</th><th>fine</"
                 "th><th>observed order</th><th>"
                 "theory</th><th>error of fine</th></tr>\n";
            md << "### h = " << g(cf.fill / m_u.L) << " " << L << " (" << cf.region << ")\n\n"
               << cf.levels[0].unknowns << ", " << cf.levels[1].unknowns << ", "
               << cf.levels[2].unknowns << " unknowns; theoretical order " << g(cf.theory, 2)
               << ". " << order_sentence(cf)
               << "\n\n| quantity | unit | coarse | medium | fine | observed order | theory | "
               << "error of fine |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
            for (const auto& c : cf.conv) {
                h << "<tr><td>" << c.name << "</td><td>" << escape(c.unit) << "</td><td>"
                  << g(c.q1, 10) << "</td><td>" << g(c.q2, 10) << "</td><td>" << g(c.q3, 10)
                  << "</td><td>" << g(c.order, 3) << "</td><td>" << g(cf.theory, 2) << "</td><td>"
                  << g(c.error, 2) << "</td></tr>\n";
                md << "| " << c.name << " | " << c.unit << " | " << g(c.q1, 10) << " | "
                   << g(c.q2, 10) << " | " << g(c.q3, 10) << " | " << g(c.order, 3) << " | "
                   << g(cf.theory, 2) << " | " << g(c.error, 2) << " |\n";
            }
            h << "</table>\n";
            md << "\n";
        }

        h << "<h2>8. Table validation</h2>\n";
        md << "## 8. Table validation\n\n";
        if (m_check_done) {
            h << "<p>" << m_findings.rows << " rows, " << m_findings.checked
              << " recomputed with the equivalent-cylinder model of NSTS 08209 "
                 "3.3.1.2.</p>\n<table><tr><th>kind</th><th>row</th><th>column</th><th "
                 "style='text-align:left'>reason</th></tr>\n";
            for (const auto& f : m_findings.findings) {
                h << "<tr><td>" << f.kind << "</td><td>" << (f.row ? std::to_string(f.row) : "")
                  << "</td><td>" << f.column << "</td><td style='text-align:left'>"
                  << escape(f.reason) << "</td></tr>\n";
                md << "- [" << f.kind << "] " << (f.row ? "row " + std::to_string(f.row) + " " : "")
                   << f.column << ": " << f.reason << "\n";
            }
            h << "</table>\n";
        } else {
            h << "<p>The case names no published table.</p>\n";
            md << "The case names no published table.\n";
        }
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

    // HTML paragraphs and list items as Markdown (the verdict is written once, in HTML).
    static std::string markdown(const std::string& html) {
        std::string r;
        std::istringstream in(html);
        for (std::string line; std::getline(in, line);) {
            const bool item = line.starts_with("<li>");
            std::string t = outside_tags(line);
            for (auto [from, to] :
                 {std::pair<std::string, std::string>{"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}})
                for (std::size_t at; (at = t.find(from)) != std::string::npos;)
                    t.replace(at, from.size(), to);
            if (!t.empty())
                r += (item ? "- " : "") + t + (item ? "\n" : "\n\n");
        }
        return r;
    }

    // The text of an HTML fragment without its tags.
    static std::string outside_tags(const std::string& s) {
        std::string o;
        bool tag = false;
        for (char c : s) {
            if (c == '<')
                tag = true;
            else if (c == '>')
                tag = false;
            else if (!tag)
                o += c;
        }
        return o;
    }

    static std::string strip_tags(const std::string& s) {
        const std::string o = outside_tags(s);
        std::string r;
        std::istringstream in(o);
        for (std::string line; std::getline(in, line);)
            if (!line.empty())
                r += "- " + line + "\n";
        return r;
    }

    void figure(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md, const std::string& name) {
        const auto it = std::find_if(m_figures.begin(), m_figures.end(),
                                     [&](const Figure& f) { return f.name == name; });
        if (it == m_figures.end())
            throw std::runtime_error("report: no figure " + name);
        h << figure_html(m_stage, name, "png", it->caption);
        md << "![" << name << "](figures/" << name << ".png)\n\n*" << it->caption << "*\n\n";
    }

    ReportOptions m_o;
    TankCase m_tank;
    mesh::BoundaryLoop m_loop;
    Units m_u{};
    fs::path m_stage;
    std::vector<double> m_fills;
    SweepSettings m_settings;
    std::vector<FillResult> m_results;
    std::vector<ComparisonRow> m_rows;
    double m_rep = 0;
    std::size_t m_rep_triangles = 0;
    int m_rep_unknowns = 0;
    std::vector<ConvFill> m_conv_fills;
    std::vector<std::tuple<int, int, double>> m_mode_list;
    TableCheck m_findings;
    bool m_check_done = false;
    std::vector<Figure> m_figures;
    std::vector<ComparisonColumn> m_columns;
    std::unique_ptr<TankRegions> m_regions;
    std::vector<RowAssessment> m_assess;
    Tolerances m_tol;
    std::vector<BandRow> m_band;
    std::string m_band_note;
    std::array<double, 4> m_potential_box{}; // r0, r1, z0, z1 of the potential map, report units
    // Last: destroyed first, so a report that fails while they run waits for them (their
    // destructors) before the members they read are gone.
    std::future<ReportSection> m_damping;
    std::future<LagrangeSection> m_lagrange;
};

} // namespace

void build_report(const ReportOptions& o) {
    if (o.case_path.empty() || o.output_dir.empty())
        throw InputError("report: --case FILE and -o DIR are required");
    if (o.modes < 1 || o.modes > 20)
        throw InputError("--modes must be 1..20");
    Report(o).build();
}

} // namespace slosh::verify
