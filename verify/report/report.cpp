#include "verify/report/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "fem/analog.hpp"
#include "fem/slosh_problem.hpp"
#include "fem/version.hpp"
#include "mesh/mesher.hpp"
#include "mesh/version.hpp"
#include "verify/report/comparison.hpp"
#include "verify/commands/fill_selection.hpp"
#include "verify/report/sweep.hpp"
#include "verify/tables/table_check.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

struct Units {
    bool imperial;
    double L, M, V, I;
    std::string l, m, v, i;
};

Units units_of(const TankCase& t) {
    constexpr double in = 0.0254, ft = 0.3048, slug = 14.593902937206364;
    if (t.length_unit_name == "in" || t.length_unit_name == "ft")
        return {true, in, slug, ft * ft * ft, slug * ft * ft, "in", "slug", "ft^3", "slug ft^2"};
    return {false, 1, 1, 1, 1, "m", "kg", "m^3", "kg m^2"};
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const fs::path& p, const std::string& s) {
    std::ofstream out(p, std::ios::binary);
    out << s;
    if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else o += c;
    }
    return o;
}

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                           static_cast<unsigned char>(in[i + 2]);
        out += t[n >> 18], out += t[(n >> 12) & 63], out += t[(n >> 6) & 63], out += t[n & 63];
    }
    if (i + 1 == in.size()) {
        const unsigned n = static_cast<unsigned char>(in[i]) << 16;
        out += t[n >> 18], out += t[(n >> 12) & 63], out += "==";
    } else if (i + 2 == in.size()) {
        const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
        out += t[n >> 18], out += t[(n >> 12) & 63], out += t[(n >> 6) & 63], out += '=';
    }
    return out;
}

std::string g(double v, int digits = 6) { return short_number(v, digits); }

// One figure: a gnuplot script writing figures/<name>.png from data/ files.
struct Figure {
    std::string name, caption, script;
};

class Report {
public:
    explicit Report(const ReportOptions& o) : m_o(o) {}

    void build() {
        m_tank = load_case(m_o.case_path);
        m_loop = m_tank.contour.close();
        m_u = units_of(m_tank);
        m_stage = fs::path(m_o.output_dir).lexically_normal();
        m_stage = m_stage.parent_path() / (".tmp." + m_stage.filename().string() + "." + std::to_string(::getpid()));
        fs::remove_all(m_stage);
        fs::create_directories(m_stage / "figures");
        fs::create_directories(m_stage / "data");
        try {
            if (std::system("gnuplot --version >/dev/null 2>&1") != 0)
                throw InputError("report: gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh installs it)");
            sweep();
            convergence();
            modes_and_mesh();
            if (!m_tank.table_walls.empty() && !m_tank.table.empty()) m_check_done = check();
            plots();
            write_documents();
            const fs::path target(m_o.output_dir);
            fs::remove_all(target);
            fs::rename(m_stage, target);
        } catch (...) {
            std::error_code ec;
            fs::remove_all(m_stage, ec);
            throw;
        }
    }

private:
    std::string table_path() const {
        return (fs::path(m_tank.path).parent_path() / m_tank.table).lexically_normal().string();
    }

    void sweep() {
        FillChoice fc;
        if (!m_tank.table_walls.empty()) fc.table_rows = true;
        else fc.case_default = true;
        m_fills = select_fills(m_tank, fc);
        if (m_tank.table_walls.empty()) {
            // The case's own fills and an even spread between its lowest and highest.
            const double a = *std::min_element(m_fills.begin(), m_fills.end());
            const double b = *std::max_element(m_fills.begin(), m_fills.end());
            constexpr int spread = 16;
            for (int k = 0; k <= spread; ++k) m_fills.push_back(a + (b - a) * k / spread);
            std::sort(m_fills.begin(), m_fills.end());
            m_fills.erase(std::unique(m_fills.begin(), m_fills.end(),
                                      [](double x, double y) { return std::abs(x - y) < 1e-12 * std::max(1.0, std::abs(x)); }),
                          m_fills.end());
        }
        m_settings.problem = fem::preset(m_o.preset);
        if (m_o.tolerance != 0)
            request_tolerance(m_settings, m_o.tolerance, 0);
        m_settings.problem.orders = {0, 1, 2};
        m_settings.problem.modes = m_o.modes;
        m_settings.jobs = m_o.jobs > 0 ? m_o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        m_settings.progress = m_o.progress;
        m_settings.bessel_series = true;
        m_results = run_sweep(m_tank, m_fills, m_settings);
        m_rows = compare_fills(m_tank, m_results);
        const auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
        spit(m_stage / "data" / "sweep.csv", format_sweep(m_tank, m_settings, m_settings.problem.orders, m_results, "csv", cols));
        spit(m_stage / "data" / "sweep.json", format_sweep(m_tank, m_settings, m_settings.problem.orders, m_results, "json", cols));
        // Comparison data (one row per fill) in report units.
        std::ostringstream c;
        c << "h_" << m_u.l << ",fem_lambda,fem_lambda_error,cylinder_lambda,table_lambda_fcs,table_lambda_gnc,bessel_lambda,"
          << "fem_mass_" << m_u.m << ",fem_mass_error,cylinder_mass,table_mass,bessel_mass,fem_xcg_" << m_u.l
          << ",fem_xcg_error,cylinder_xcg,table_xcg,bessel_xcg,cylinder_lambda_pct,table_lambda_pct,bessel_lambda_pct,"
          << "cylinder_mass_pct,table_mass_pct,bessel_mass_pct,cylinder_xcg_pct,table_xcg_pct,bessel_xcg_pct\n";
        auto v = [](double x) { return std::isfinite(x) ? g(x, 10) : std::string("NaN"); };
        for (const auto& r : m_rows) {
            const double L = m_u.L, M = m_u.M;
            c << v(r.h / L) << "," << v(r.fem.lambda) << "," << v(r.fem_error.lambda) << "," << v(r.cylinder.lambda) << ","
              << v(r.table.lambda) << "," << v(r.table_gnc) << "," << v(r.ritz.lambda) << "," << v(r.fem.mass / M) << ","
              << v(r.fem_error.mass / M) << "," << v(r.cylinder.mass / M) << "," << v(r.table.mass / M) << ","
              << v(r.ritz.mass / M) << "," << v(r.fem.xcg / L) << "," << v(r.fem_error.xcg / L) << ","
              << v(r.cylinder.xcg / L) << "," << v(r.table.xcg / L) << "," << v(r.ritz.xcg / L);
            for (auto get : {&Triple::lambda, &Triple::mass, &Triple::xcg})
                for (const Triple* t : {&r.cylinder, &r.table, &r.ritz}) c << "," << v(percent(t->*get, r.fem.*get));
            c << "\n";
        }
        spit(m_stage / "data" / "comparison.csv", c.str());
        m_rep = m_fills[m_fills.size() / 2];
    }

    // The accuracy the sweep ran with, and how its error estimates were made.
    std::string tolerance_statement() const {
        std::string t =
            "error estimates from three meshes each " + g(m_settings.coarsening) +
            " times coarser than the next (observed order, grid convergence index; docs/theory.md)";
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

    // Three meshes at the representative fill: observed order and Richardson error per quantity.
    void convergence() {
        const char* names[] = {"lambda_1", "slosh_mass_1", "slosh_xcg_1", "lambda_5", "fixed_mass", "fixed_inertia"};
        for (double scale : {1.0, 1 / 1.5, 1 / 2.25}) {
            auto s = fem::preset(m_o.preset);
            s.orders = {1};
            s.modes = m_o.modes;
            s.mesh.scale = scale;
            fem::SloshProblem p(m_loop, m_rep, s);
            p.setup();
            p.solve();
            const auto a = p.analog(m_tank.density, m_tank.axial_acceleration);
            const double rad = p.region().surface_radius();
            m_levels.push_back({scale, p.space().size(),
                                {std::sqrt(a.modes.front().kappa * rad), a.modes[0].mass / m_u.M, a.modes[0].depth / m_u.L,
                                 std::sqrt(a.modes.back().kappa * rad), a.fixed_mass / m_u.M, a.fixed_inertia / m_u.I}});
        }
        std::ostringstream c;
        c << "quantity,unit,coarse,medium,fine,observed_order,richardson_error_of_fine\n";
        const char* units[] = {"-", "mass", "length", "-", "mass", "inertia"};
        for (std::size_t i = 0; i < 6; ++i) {
            const double q1 = m_levels[0].q[i], q2 = m_levels[1].q[i], q3 = m_levels[2].q[i];
            const double d1 = std::abs(q2 - q1), d2 = std::abs(q3 - q2);
            const double order = d2 > 0 && d1 > 0 ? std::log(d1 / d2) / std::log(1.5) : NAN;
            const double err = std::isfinite(order) && order > 0 ? d2 / (std::pow(1.5, order) - 1) : d2;
            const std::string unit = std::string(units[i]) == "mass" ? m_u.m : std::string(units[i]) == "length" ? m_u.l
                                   : std::string(units[i]) == "inertia" ? m_u.i : "-";
            c << names[i] << "," << unit << "," << g(q1, 12) << "," << g(q2, 12) << "," << g(q3, 12) << "," << g(order, 3)
              << "," << g(err, 3) << "\n";
            m_conv.push_back({names[i], unit, q1, q2, q3, order, err});
        }
        spit(m_stage / "data" / "convergence.csv", c.str());
    }

    void modes_and_mesh() {
        auto s = fem::preset(m_o.preset);
        s.orders = {0, 1, 2};
        s.modes = 3;
        fem::SloshProblem p(m_loop, m_rep, s);
        p.setup();
        p.solve();
        const auto& mesh = p.triangulation();
        m_rep_triangles = mesh.triangles.size();
        m_rep_unknowns = p.space().size();
        std::ostringstream e;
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
        std::sort(f.begin(), f.end(), [&](int a, int b) { return V.nodes()[a][0] < V.nodes()[b][0]; });
        std::ostringstream sp;
        sp << "r_" << m_u.l;
        for (const auto& m : p.modes()) sp << ",m" << m.m << "_n" << m.n;
        sp << "\n";
        std::vector<double> peak;
        for (const auto& m : p.modes()) {
            double mx = 0;
            for (int i : f) mx = std::max(mx, std::abs(m.psi[i]));
            peak.push_back(mx > 0 ? mx : 1);
        }
        for (int i : f) {
            sp << g(V.nodes()[i][0] / m_u.L, 9);
            for (std::size_t k = 0; k < p.modes().size(); ++k) sp << "," << g(p.modes()[k].psi[i] / peak[k], 9);
            sp << "\n";
        }
        spit(m_stage / "data" / "surface_modes.csv", sp.str());
        // Potential of the first m = 1 mode on a regular grid (linear interpolation on the
        // mesh vertices; NaN outside the liquid), for a contour map.
        const fem::Mode* first = nullptr;
        for (const auto& m : p.modes())
            if (m.m == 1 && m.n == 1) first = &m;
        double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
        for (const auto& v : mesh.vertices) r0 = std::min(r0, v[0]), r1 = std::max(r1, v[0]), z0 = std::min(z0, v[1]), z1 = std::max(z1, v[1]);
        constexpr int nr = 90, nz = 90;
        std::vector<double> grid(nr * nz, NAN);
        for (const auto& t : mesh.triangles) {
            const auto &A = mesh.vertices[t[0]], &B = mesh.vertices[t[1]], &C = mesh.vertices[t[2]];
            const double det = (B[0] - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (B[1] - A[1]);
            const double bx0 = std::min({A[0], B[0], C[0]}), bx1 = std::max({A[0], B[0], C[0]});
            const double by0 = std::min({A[1], B[1], C[1]}), by1 = std::max({A[1], B[1], C[1]});
            const int i0 = std::max(0, static_cast<int>(std::floor((bx0 - r0) / (r1 - r0) * (nr - 1))));
            const int i1 = std::min(nr - 1, static_cast<int>(std::ceil((bx1 - r0) / (r1 - r0) * (nr - 1))));
            const int j0 = std::max(0, static_cast<int>(std::floor((by0 - z0) / (z1 - z0) * (nz - 1))));
            const int j1 = std::min(nz - 1, static_cast<int>(std::ceil((by1 - z0) / (z1 - z0) * (nz - 1))));
            for (int i = i0; i <= i1; ++i)
                for (int j = j0; j <= j1; ++j) {
                    const double x = r0 + (r1 - r0) * i / (nr - 1), y = z0 + (z1 - z0) * j / (nz - 1);
                    const double l1 = ((x - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (y - A[1])) / det;
                    const double l2 = ((B[0] - A[0]) * (y - A[1]) - (x - A[0]) * (B[1] - A[1])) / det;
                    const double l0 = 1 - l1 - l2;
                    constexpr double inside = -1e-12;
                    if (l0 >= inside && l1 >= inside && l2 >= inside && first)
                        grid[i * nz + j] = l0 * first->psi[t[0]] + l1 * first->psi[t[1]] + l2 * first->psi[t[2]];
                }
        }
        std::ostringstream gd;
        for (int i = 0; i < nr; ++i) {
            for (int j = 0; j < nz; ++j) {
                const double x = (r0 + (r1 - r0) * i / (nr - 1)) / m_u.L, y = (z0 + (z1 - z0) * j / (nz - 1)) / m_u.L;
                gd << g(x, 8) << " " << g(y, 8) << " " << (std::isfinite(grid[i * nz + j]) ? g(grid[i * nz + j], 8) : "NaN") << "\n";
            }
            gd << "\n";
        }
        spit(m_stage / "data" / "potential_m1_n1.dat", gd.str());
        // Contour of the tank and the fills drawn.
        std::ostringstream ct;
        for (const auto& lc : m_loop.curves) {
            if (lc.tag == mesh::BoundaryTag::axis) continue;
            const int n = std::max(16, lc.curve->sampling_hint());
            for (int k = 0; k <= n; ++k) {
                const auto q = lc.curve->point(double(k) / n);
                ct << g(q.r / m_u.L, 9) << " " << g(q.z / m_u.L, 9) << "\n";
            }
        }
        ct << "\n";
        spit(m_stage / "data" / "contour.dat", ct.str());
        std::ostringstream fl;
        const std::size_t step = std::max<std::size_t>(1, m_fills.size() / 8);
        for (std::size_t k = 0; k < m_fills.size(); k += step) {
            const auto region = mesh::clip(m_loop, m_fills[k]);
            for (auto [a, b] : region.free_surface)
                fl << g(a / m_u.L) << " " << g(m_fills[k] / m_u.L) << "\n" << g(b / m_u.L) << " " << g(m_fills[k] / m_u.L) << "\n\n";
        }
        spit(m_stage / "data" / "fill_lines.dat", fl.str());
        m_mode_list.clear();
        for (const auto& m : p.modes()) m_mode_list.push_back({m.m, m.n, std::sqrt(m.kappa * p.region().surface_radius())});
    }

    bool check() {
        m_findings = check_table(table_path());
        std::ostringstream c;
        c << "kind,row,line,column,reason\n";
        for (const auto& f : m_findings.findings) {
            std::string r = f.reason;
            std::replace(r.begin(), r.end(), '"', '\'');
            c << f.kind << "," << f.row << "," << f.line << "," << f.column << ",\"" << r << "\"\n";
        }
        spit(m_stage / "data" / "table_findings.csv", c.str());
        return true;
    }

    void plot(const std::string& name, const std::string& caption, const std::string& body) {
        const std::string head = "set terminal pngcairo size 960,600 font 'sans,11'\nset output 'figures/" + name +
                                 ".png'\nset termoption noenhanced\nset datafile separator ','\nset key outside right top box\nset grid\n";
        const fs::path gp = m_stage / "figures" / (name + ".gp");
        spit(gp, head + body + "\n");
        const std::string cmd = "cd '" + m_stage.string() + "' && gnuplot 'figures/" + name + ".gp' > 'figures/" + name + ".log' 2>&1";
        if (std::system(cmd.c_str()) != 0 || !fs::exists(m_stage / "figures" / (name + ".png")))
            throw std::runtime_error("report: gnuplot failed on figures/" + name + ".gp: " +
                                     slurp(m_stage / "figures" / (name + ".log")));
        m_figures.push_back({name, caption, body});
    }

    void plots() {
        const std::string L = m_u.l, M = m_u.m;
        const std::string hx = "set xlabel 'fill height h [" + L + "]'\n";
        plot("contour", "Tank contour (meridian, mirrored about the axis) with a selection of the fill levels of the sweep.",
             "set datafile separator whitespace\nset size ratio -1\nset xlabel 'r [" + L + "]'\nset ylabel 'z [" + L +
                 "]'\nplot 'data/contour.dat' using 1:2 with lines lw 2 lc rgb '#1f4e79' title 'wall', '' using (-$1):2 with lines lw 2 lc rgb '#1f4e79' notitle, "
                 "'data/fill_lines.dat' using 1:2 with lines lc rgb '#2ca02c' title 'free surfaces', '' using (-$1):2 with lines lc rgb '#2ca02c' notitle");
        plot("mesh", "Finite-element mesh of the liquid at h = " + g(m_rep / m_u.L) + " " + L + " (" +
                         std::to_string(m_rep_triangles) + " triangles, " + std::to_string(m_rep_unknowns) + " unknowns).",
             "set datafile separator whitespace\nset size ratio -1\nset xlabel 'r [" + L + "]'\nset ylabel 'z [" + L +
                 "]'\nplot 'data/mesh_edges.dat' using 1:2 with lines lw 0.5 lc rgb '#444444' title 'elements'");
        plot("surface_modes", "Free-surface profiles Psi(r, h) of the first modes of m = 0, 1, 2 at h = " + g(m_rep / m_u.L) +
                                  " " + L + " (each scaled to max |Psi| = 1).",
             "set xlabel 'r [" + L + "]'\nset ylabel 'Psi / max|Psi| [-]'\nplot for [k=2:10] 'data/surface_modes.csv' using 1:k every ::1 with lines lw 2 title columnheader(k)");
        plot("potential", "Velocity potential of the first lateral mode (m = 1, n = 1) at h = " + g(m_rep / m_u.L) + " " + L +
                              " in the meridian plane: colour and contour lines.",
             "set datafile separator whitespace\nset view map\nset size ratio -1\nset xlabel 'r [" + L + "]'\nset ylabel 'z [" + L +
                 "]'\nset cblabel 'Psi [1/m]'\nset contour base\nset cntrparam levels 12\nunset surface\nset pm3d at b\nset palette rgbformulae 33,13,10\n"
                 "splot 'data/potential_m1_n1.dat' using 1:2:3 with pm3d notitle, '' using 1:2:3 with lines lc rgb 'black' notitle");
        const std::string cmp = "'data/comparison.csv'";
        plot("lambda", "Frequency factor lambda = omega / sqrt(a_x / a) of the first lateral mode: FEM (error bars: estimate) against the legacy methods.",
             hx + "set ylabel 'lambda [-]'\nplot " + cmp + " using 1:2:3 with yerrorlines lw 2 title 'FEM', " + cmp +
                 " using 1:4 with lines dt 2 title 'equivalent cylinder', " + cmp + " using 1:5 with lines dt 3 title 'table (FCS)', " + cmp +
                 " using 1:6 with lines dt 4 title 'table (GN&C)', " + cmp + " using 1:7 with lines dt 5 title 'Bessel series'");
        plot("lambda_diff", "Difference of lambda from the FEM, in % of the FEM value.",
             hx + "set ylabel 'difference [%]'\nplot " + cmp + " using 1:18 with lines title 'equivalent cylinder', " + cmp +
                 " using 1:19 with lines title 'table (FCS)', " + cmp + " using 1:20 with lines title 'Bessel series'");
        plot("mass", "First slosh mass: FEM (with error estimate) against the legacy methods.",
             hx + "set ylabel 'slosh mass [" + M + "]'\nplot " + cmp + " using 1:8:9 with yerrorlines lw 2 title 'FEM', " + cmp +
                 " using 1:10 with lines dt 2 title 'equivalent cylinder', " + cmp + " using 1:11 with lines dt 3 title 'table', " + cmp +
                 " using 1:12 with lines dt 5 title 'Bessel series'");
        plot("mass_diff", "Difference of the first slosh mass from the FEM, in % of the FEM value.",
             hx + "set ylabel 'difference [%]'\nplot " + cmp + " using 1:21 with lines title 'equivalent cylinder', " + cmp +
                 " using 1:22 with lines title 'table', " + cmp + " using 1:23 with lines title 'Bessel series'");
        plot("xcg", "Depth of the first slosh mass below the free surface (NSTS 08209 'slosh XCG from surface').",
             hx + "set ylabel 'slosh XCG below surface [" + L + "]'\nplot " + cmp + " using 1:13:14 with yerrorlines lw 2 title 'FEM', " + cmp +
                 " using 1:15 with lines dt 2 title 'equivalent cylinder', " + cmp + " using 1:16 with lines dt 3 title 'table', " + cmp +
                 " using 1:17 with lines dt 5 title 'Bessel series'");
        plot("xcg_diff", "Difference of the slosh XCG from the FEM, in % of the FEM value.",
             hx + "set ylabel 'difference [%]'\nplot " + cmp + " using 1:24 with lines title 'equivalent cylinder', " + cmp +
                 " using 1:25 with lines title 'table', " + cmp + " using 1:26 with lines title 'Bessel series'");
        const std::string sw = "'data/sweep.csv'";
        plot("higher_modes", "Frequency factors of the first " + std::to_string(m_o.modes) + " lateral (m = 1) modes over the fill.",
             hx + "set ylabel 'lambda_n [-]'\nplot " + sw + " using 2:6 with lines lw 2 title 'n = 1'" + higher_mode_plots(sw));
        plot("analog", "Masses of the analog as fractions of the liquid mass: first slosh mass, fixed mass (modes kept) and impulsive mass; sum-rule residual.",
             hx + "set ylabel 'fraction of liquid mass [-]'\nset y2label 'sum-rule residual [-]'\nset y2tics\nset logscale y2\nplot " + sw +
                 " using 2:($4/$10) with lines lw 2 title 'slosh mass 1', " + sw + " using 2:(" + column_ref("fixed_mass_" + mass_tag()) +
                 "/$10) with lines title 'fixed mass', " + sw + " using 2:(" + column_ref("impulsive_mass_" + mass_tag()) +
                 "/$10) with lines dt 2 title 'impulsive mass', " + sw + " using 2:(abs(" + column_ref("sum_rule_residual_" + mass_tag()) +
                 ")/$10) axes x1y2 with lines dt 3 title 'sum-rule residual (right)'");
        plot("analog_inertia", "Fixed-mass height z_0 above the lowest point and fixed-mass pitch inertia I_0 over the fill.",
             hx + "set ylabel 'z_0 [" + L + "]'\nset y2label 'I_0 [" + m_u.i + "]'\nset y2tics\nplot " + sw + " using 2:" +
                 column_ref("fixed_mass_height_" + L) + " with lines lw 2 title 'z_0', " + sw + " using 2:" +
                 column_ref("fixed_inertia_" + inertia_tag()) + " axes x1y2 with lines title 'I_0 (right)'");
    }

    std::string mass_tag() const { return m_u.imperial ? "slug" : "kg"; }
    std::string inertia_tag() const { return m_u.imperial ? "slug_ft2" : "kg_m2"; }
    std::vector<std::string> sweep_header() const {
        std::vector<std::string> h;
        const auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
        for (const auto& c : cols) h.push_back(c.name);
        return h;
    }
    std::string column_ref(const std::string& name) const {
        const auto h = sweep_header();
        for (std::size_t k = 0; k < h.size(); ++k)
            if (h[k] == name) return "($" + std::to_string(k + 1) + ")";
        throw std::runtime_error("report: no sweep column " + name);
    }
    std::string higher_mode_plots(const std::string& sw) const {
        std::string s;
        for (int n = 2; n <= m_o.modes; ++n)
            s += ", " + sw + " using 2:" + column_ref("lambda_" + std::to_string(n)) + " with lines title 'n = " + std::to_string(n) + "'";
        return s;
    }

    struct Conv {
        std::string name, unit;
        double q1, q2, q3, order, error;
    };

    std::string conclusions() const {
        std::ostringstream s;
        const std::string L = m_u.l;
        double worst_fem = 0;
        for (const auto& r : m_rows) worst_fem = std::max(worst_fem, r.fem_error.lambda / r.fem.lambda);
        s << "<li>The FEM frequency factor of the first lateral mode carries an estimated discretisation error of at most "
          << g(100 * worst_fem, 2) << " % over the " << m_rows.size() << " fills (Richardson, two meshes).</li>\n";
        const char* qn[] = {"lambda", "slosh mass", "slosh XCG"};
        auto get = [](const Triple& t, int q) { return q == 0 ? t.lambda : q == 1 ? t.mass : t.xcg; };
        for (int m = 0; m < 3; ++m) {
            const char* mn = m == 0 ? "equivalent cylinder" : m == 1 ? "published table" : "Bessel series";
            if (m == 1 && m_tank.table.empty()) continue;
            for (int q = 0; q < 3; ++q) {
                double worst = 0, at = 0;
                for (const auto& r : m_rows) {
                    const Triple& t = m == 0 ? r.cylinder : m == 1 ? r.table : r.ritz;
                    const double d = std::abs(percent(get(t, q), get(r.fem, q)));
                    if (std::isfinite(d) && d > worst) worst = d, at = r.h;
                }
                auto diff = [&](const ComparisonRow& r) {
                    const Triple& t = m == 0 ? r.cylinder : m == 1 ? r.table : r.ritz;
                    return percent(get(t, q), get(r.fem, q));
                };
                s << "<li>" << mn << ", " << qn[q] << ": largest difference " << g(worst, 3) << " % (at h = " << g(at / m_u.L)
                  << " " << L << "); beyond 1 %: " << exceedance_ranges(m_rows, diff, 1, m_u.L, L)
                  << "; beyond 5 %: " << exceedance_ranges(m_rows, diff, 5, m_u.L, L)
                  << "; beyond 10 %: " << exceedance_ranges(m_rows, diff, 10, m_u.L, L) << ".</li>\n";
            }
        }
        if (m_check_done) {
            for (const auto& f : m_findings.findings)
                if (f.kind == "systematic") s << "<li>Table validation: " << escape(f.reason) << ".</li>\n";
            s << "<li>Table validation: " << m_findings.count("garbled") << " unreadable or suspect rows, "
              << m_findings.count("out-of-tolerance") << " rows out of the table's tolerances, "
              << m_findings.count("volume-contour") << " volume increments inconsistent with the radius column.</li>\n";
        }
        return s.str();
    }

    void write_documents() {
        const std::string L = m_u.l, M = m_u.m;
        std::ostringstream h, md;
        const auto now = std::time(nullptr);
        char date[64];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
        h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>slosh report: " << escape(m_tank.name)
          << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}"
             "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
             "th{background:#eef}pre{background:#f6f6f6;padding:0.6em;overflow-x:auto;font-size:0.85em}"
             "figure{margin:1em 0}figcaption{font-size:0.9em;color:#333}img{max-width:100%}</style>\n"
             "<script>window.addEventListener('load',function(){var im=document.images,ok=0;for(var i=0;i<im.length;i++)"
             "if(im[i].complete&&im[i].naturalWidth>0)ok++;document.title=(ok==im.length?'images-ok ':'images-broken ')+ok+'/'+im.length;"
             "document.body.setAttribute('data-images',ok+'/'+im.length);});</script>\n</head><body>\n";
        h << "<h1>Slosh verification report: " << escape(m_tank.name) << "</h1>\n<p>" << escape(m_tank.description)
          << "</p>\n<p>Generated " << date << " by slosh " << SLOSH_REPORT_VERSION << ".</p>\n";
        md << "# Slosh verification report: " << m_tank.name << "\n\n" << m_tank.description << "\n\nGenerated " << date << ".\n\n";
        h << "<h2>1. Conclusions</h2>\n<ul>\n" << conclusions() << "</ul>\n";
        md << "## 1. Conclusions\n\n" << strip_tags(conclusions()) << "\n";

        h << "<h2>2. Inputs</h2>\n<p>Case file <code>" << escape(m_tank.path) << "</code>; liquid " << escape(m_tank.liquid)
          << ", density " << g(m_tank.density) << " kg/m^3; axial acceleration " << g(m_tank.axial_acceleration)
          << " m/s^2.</p>\n<pre>" << escape(slurp(m_tank.path)) << "</pre>\n";
        if (!m_tank.table.empty()) {
            const fs::path meta = fs::path(table_path()).replace_extension(".meta.toml");
            h << "<p>Published table <code>" << escape(table_path()) << "</code>, provenance:</p>\n<pre>" << escape(slurp(meta)) << "</pre>\n";
            md << "Published table `" << table_path() << "`:\n\n```\n" << slurp(meta) << "```\n\n";
        }
        h << "<p>Software: " << escape(mesh::cgal_version() + ", " + fem::library_versions()) << ".</p>\n";
        h << "<p>Settings: preset " << m_o.preset << " (Lagrange P"
          << m_settings.problem.element_order << ", free-surface element size "
          << g(m_settings.problem.mesh.surface_size) << " a, global "
          << g(m_settings.problem.mesh.global_size) << " a), orders m = 0, 1, 2, " << m_o.modes
          << " modes each; " << tolerance_statement() << "; " << m_fills.size()
          << " fill levels.</p>\n";
        md << "## 2. Inputs\n\nCase `" << m_tank.path << "`, density " << g(m_tank.density)
           << " kg/m^3, axial acceleration " << g(m_tank.axial_acceleration)
           << " m/s^2. Software: " << mesh::cgal_version() << ", " << fem::library_versions()
           << ". Preset " << m_o.preset << ", P" << m_settings.problem.element_order << ", "
           << tolerance_statement() << ", " << m_fills.size() << " fills.\n\n";
        figure(h, md, "contour");

        h << "<h2>3. Mesh and mode shapes</h2>\n";
        md << "## 3. Mesh and mode shapes\n\n";
        figure(h, md, "mesh");
        figure(h, md, "surface_modes");
        figure(h, md, "potential");
        h << "<p>Modes at h = " << g(m_rep / m_u.L) << " " << L << ": ";
        for (const auto& [m, n, lam] : m_mode_list) h << "(m " << m << ", n " << n << ") lambda " << g(lam, 7) << "; ";
        h << "</p>\n";

        h << "<h2>4. Fill sweeps against the legacy methods</h2>\n";
        md << "## 4. Fill sweeps\n\n";
        for (const char* f : {"lambda", "lambda_diff", "mass", "mass_diff", "xcg", "xcg_diff"}) figure(h, md, f);

        h << "<h2>5. Values at every fill</h2>\n<p>FEM values with their error estimates, and the legacy values (table: linear in height between readable rows).</p>\n"
             "<table id='fills'><tr><th>h [" << L << "]</th><th>FEM lambda</th><th>+/-</th><th>table FCS</th><th>table GN&amp;C</th>"
             "<th>equiv. cyl.</th><th>Bessel</th><th>FEM mass [" << M << "]</th><th>+/-</th><th>table</th><th>equiv. cyl.</th>"
             "<th>FEM XCG [" << L << "]</th><th>+/-</th><th>table</th><th>equiv. cyl.</th></tr>\n";
        md << "## 5. Values at every fill\n\n| h [" << L << "] | FEM lambda | +/- | table FCS | table GN&C | equiv. cyl. | Bessel | FEM mass [" << M
           << "] | +/- | table | FEM XCG [" << L << "] | +/- | table |\n|" << std::string(13 * 4, '-').substr(0, 0);
        for (int k = 0; k < 13; ++k) md << " --- |";
        md << "\n";
        for (const auto& r : m_rows) {
            h << "<tr><td>" << g(r.h / m_u.L) << "</td><td>" << g(r.fem.lambda, 8) << "</td><td>" << g(r.fem_error.lambda, 2)
              << "</td><td>" << g(r.table.lambda, 5) << "</td><td>" << g(r.table_gnc, 5) << "</td><td>" << g(r.cylinder.lambda, 5)
              << "</td><td>" << g(r.ritz.lambda, 6) << "</td><td>" << g(r.fem.mass / m_u.M, 8) << "</td><td>"
              << g(r.fem_error.mass / m_u.M, 2) << "</td><td>" << g(r.table.mass / m_u.M) << "</td><td>" << g(r.cylinder.mass / m_u.M)
              << "</td><td>" << g(r.fem.xcg / m_u.L, 8) << "</td><td>" << g(r.fem_error.xcg / m_u.L, 2) << "</td><td>"
              << g(r.table.xcg / m_u.L) << "</td><td>" << g(r.cylinder.xcg / m_u.L) << "</td></tr>\n";
            md << "| " << g(r.h / m_u.L) << " | " << g(r.fem.lambda, 8) << " | " << g(r.fem_error.lambda, 2) << " | " << g(r.table.lambda, 5)
               << " | " << g(r.table_gnc, 5) << " | " << g(r.cylinder.lambda, 5) << " | " << g(r.ritz.lambda, 6) << " | "
               << g(r.fem.mass / m_u.M, 8) << " | " << g(r.fem_error.mass / m_u.M, 2) << " | " << g(r.table.mass / m_u.M) << " | "
               << g(r.fem.xcg / m_u.L, 8) << " | " << g(r.fem_error.xcg / m_u.L, 2) << " | " << g(r.table.xcg / m_u.L) << " |\n";
        }
        h << "</table>\n";
        md << "\n";

        h << "<h2>6. Higher modes and the full analog</h2>\n";
        md << "## 6. Higher modes and the full analog\n\n";
        for (const char* f : {"higher_modes", "analog", "analog_inertia"}) figure(h, md, f);

        h << "<h2>7. Convergence study</h2>\n<p>At h = " << g(m_rep / m_u.L) << " " << L << " on three meshes, each 1.5 times finer ("
          << m_levels[0].unknowns << ", " << m_levels[1].unknowns << ", " << m_levels[2].unknowns
          << " unknowns): observed order and the Richardson error of the finest value.</p>\n"
             "<table><tr><th>quantity</th><th>unit</th><th>coarse</th><th>medium</th><th>fine</th><th>observed order</th><th>error of fine</th></tr>\n";
        md << "## 7. Convergence study\n\n| quantity | unit | coarse | medium | fine | observed order | error of fine |\n| --- | --- | --- | --- | --- | --- | --- |\n";
        for (const auto& c : m_conv) {
            h << "<tr><td>" << c.name << "</td><td>" << escape(c.unit) << "</td><td>" << g(c.q1, 10) << "</td><td>" << g(c.q2, 10)
              << "</td><td>" << g(c.q3, 10) << "</td><td>" << g(c.order, 3) << "</td><td>" << g(c.error, 2) << "</td></tr>\n";
            md << "| " << c.name << " | " << c.unit << " | " << g(c.q1, 10) << " | " << g(c.q2, 10) << " | " << g(c.q3, 10) << " | "
               << g(c.order, 3) << " | " << g(c.error, 2) << " |\n";
        }
        h << "</table>\n";
        md << "\n";

        h << "<h2>8. Table validation</h2>\n";
        md << "## 8. Table validation\n\n";
        if (m_check_done) {
            h << "<p>" << m_findings.rows << " rows, " << m_findings.checked
              << " recomputed with the equivalent-cylinder model of NSTS 08209 3.3.1.2.</p>\n<table><tr><th>kind</th><th>row</th><th>column</th><th style='text-align:left'>reason</th></tr>\n";
            for (const auto& f : m_findings.findings) {
                h << "<tr><td>" << f.kind << "</td><td>" << (f.row ? std::to_string(f.row) : "") << "</td><td>" << f.column
                  << "</td><td style='text-align:left'>" << escape(f.reason) << "</td></tr>\n";
                md << "- [" << f.kind << "] " << (f.row ? "row " + std::to_string(f.row) + " " : "") << f.column << ": " << f.reason << "\n";
            }
            h << "</table>\n";
        } else {
            h << "<p>The case names no published table.</p>\n";
            md << "The case names no published table.\n";
        }
        h << "<h2>9. Data</h2>\n<p>Beside this file: <code>data/sweep.csv</code>, <code>data/sweep.json</code>, <code>data/comparison.csv</code>, "
             "<code>data/convergence.csv</code>, <code>data/surface_modes.csv</code>, <code>data/potential_m1_n1.dat</code>, "
             "<code>data/mesh_edges.dat</code>, <code>data/contour.dat</code>"
          << (m_check_done ? ", <code>data/table_findings.csv</code>" : "") << "; the gnuplot scripts in <code>figures/</code>.</p>\n</body></html>\n";
        md << "\n## 9. Data\n\nSee `data/` and `figures/` beside this file.\n";
        spit(m_stage / "report.html", h.str());
        spit(m_stage / "report.md", md.str());
    }

    static std::string strip_tags(const std::string& s) {
        std::string o;
        bool tag = false;
        for (char c : s) {
            if (c == '<') tag = true;
            else if (c == '>') tag = false;
            else if (!tag) o += c;
        }
        std::string r;
        std::istringstream in(o);
        for (std::string line; std::getline(in, line);)
            if (!line.empty()) r += "- " + line + "\n";
        return r;
    }

    void figure(std::ostringstream& h, std::ostringstream& md, const std::string& name) {
        const auto it = std::find_if(m_figures.begin(), m_figures.end(), [&](const Figure& f) { return f.name == name; });
        if (it == m_figures.end()) throw std::runtime_error("report: no figure " + name);
        const std::string png = slurp(m_stage / "figures" / (name + ".png"));
        h << "<figure><img alt='" << name << "' src='data:image/png;base64," << base64(png) << "'><figcaption>"
          << escape(it->caption) << " Data and script: <code>figures/" << name << ".gp</code>.</figcaption></figure>\n";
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
    struct Level {
        double scale;
        int unknowns;
        std::vector<double> q;
    };
    std::vector<Level> m_levels;
    std::vector<Conv> m_conv;
    std::vector<std::tuple<int, int, double>> m_mode_list;
    TableCheck m_findings;
    bool m_check_done = false;
    std::vector<Figure> m_figures;
};

} // namespace

void build_report(const ReportOptions& o) {
    if (o.case_path.empty() || o.output_dir.empty()) throw InputError("report: --case FILE and -o DIR are required");
    if (o.modes < 1 || o.modes > 20) throw InputError("--modes must be 1..20");
    Report(o).build();
}

} // namespace slosh::verify
