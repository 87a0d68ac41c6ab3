// Section 3 of the report: the mesh and the mode shapes at the middle fill of the sweep (surface
// profiles, the potential of the first lateral mode), and the tank contour with the fills drawn.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "mesh/liquid_region.hpp"
#include "verify/output/figure_text.hpp"
#include "verify/output/quoting.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

namespace {

// Two modes of each of m = 0, 1, 2: six surface profiles, the most a figure shows distinctly.
constexpr int profile_modes = 2;

} // namespace

void Report::modes_and_mesh() {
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
    std::sort(f.begin(), f.end(), [&](int a, int b) { return V.nodes()[a][0] < V.nodes()[b][0]; });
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
        const int i0 = std::max(0, static_cast<int>(std::floor((bx0 - r0) / (r1 - r0) * (nr - 1))));
        const int i1 =
            std::min(nr - 1, static_cast<int>(std::ceil((bx1 - r0) / (r1 - r0) * (nr - 1))));
        const int j0 = std::max(0, static_cast<int>(std::floor((by0 - z0) / (z1 - z0) * (nz - 1))));
        const int j1 =
            std::min(nz - 1, static_cast<int>(std::ceil((by1 - z0) / (z1 - z0) * (nz - 1))));
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j) {
                const double x = r0 + (r1 - r0) * i / (nr - 1), y = z0 + (z1 - z0) * j / (nz - 1);
                const double l1 = ((x - A[0]) * (C[1] - A[1]) - (C[0] - A[0]) * (y - A[1])) / det;
                const double l2 = ((B[0] - A[0]) * (y - A[1]) - (x - A[0]) * (B[1] - A[1])) / det;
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
            gd << g(x, 8) << " " << g(y, 8) << " " << (std::isfinite(v) ? g(v, 8) : "NaN") << "\n";
        }
        gd << "\n";
    }
    spit(m_stage / "data" / "potential_m1_n1.dat", gd.str());
    // Contour of the tank and the fills drawn; the wall below the free surface (for the map,
    // whose axes fit the liquid), ending where the wall meets the surface.
    slosh::mesh::TextStream ct, wet;
    for (const auto& lc : m_loop.curves) {
        if (lc.tag == mesh::BoundaryTag::axis)
            continue;
        const int n = std::max(16, lc.curve->sampling_hint());
        bool was_wet = false;
        mesh::Point last{};
        for (int k = 0; k <= n; ++k) {
            const auto q = lc.curve->point(double(k) / n);
            ct << g(q.r / m_u.L, 9) << " " << g(q.z / m_u.L, 9) << "\n";
            const bool is_wet = q.z <= m_rep;
            if (k > 0 && is_wet != was_wet) { // the surface between the two samples
                const double t = (m_rep - last.z) / (q.z - last.z);
                wet << g((last.r + t * (q.r - last.r)) / m_u.L, 9) << " " << g(m_rep / m_u.L, 9)
                    << "\n"
                    << (is_wet ? "" : "\n");
            }
            if (is_wet)
                wet << g(q.r / m_u.L, 9) << " " << g(q.z / m_u.L, 9) << "\n";
            was_wet = is_wet, last = q;
        }
        wet << "\n";
    }
    ct << "\n";
    spit(m_stage / "data" / "contour.dat", ct.str());
    spit(m_stage / "data" / "wetted_wall.dat", wet.str());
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

// The tank contour, the mesh, the free-surface profiles and the potential map.
void Report::plot_mode_figures() {
    const std::string L = m_u.l;
    const std::string meridian = "set datafile separator whitespace\nset size ratio -1\nset "
                                 "xlabel " +
                                 gnuplot_string("r [" + L + "]") + "\nset ylabel " +
                                 gnuplot_string("z [" + L + "]") + "\n";
    const std::string contour = gnuplot_string("data/contour.dat"),
                      fills = gnuplot_string("data/fill_lines.dat");
    plot("contour",
         "Tank contour (meridian, mirrored about the axis) with a selection of the fill levels "
         "of the sweep.",
         meridian + "plot " + contour + " using 1:2 with lines lw 2 lc rgb '#1f4e79' title " +
             gnuplot_string("wall") + ", " + contour +
             " using (-$1):2 with lines lw 2 lc rgb '#1f4e79' notitle, " + fills +
             " using 1:2 with lines lc rgb '#2ca02c' title " + gnuplot_string("free surfaces") +
             ", " + fills + " using (-$1):2 with lines lc rgb '#2ca02c' notitle",
         2);
    plot("mesh",
         "Finite-element mesh of the liquid at h = " + g(m_rep / m_u.L) + " " + L + " (" +
             count_of(m_rep_triangles, "triangle", "triangles") + ", " +
             count_of(static_cast<std::size_t>(m_rep_unknowns), "unknown", "unknowns") + ").",
         meridian + "plot " + gnuplot_string("data/mesh_edges.dat") +
             " using 1:2 with lines lw 0.5 lc rgb '#444444' title " + gnuplot_string("elements"),
         1);
    plot("surface_modes",
         "Free-surface profiles Psi(r, h) of the first modes of m = 0, 1, 2 at h = " +
             g(m_rep / m_u.L) + " " + L + " (each scaled to max |Psi| = 1).",
         "set xlabel " + gnuplot_string("r [" + L + "]") + "\nset ylabel " +
             gnuplot_string("Psi / max|Psi| [-]") + "\n" + six_styles() +
             "plot for [k=2:" + std::to_string(1 + 3 * profile_modes) + "] " +
             gnuplot_string("data/surface_modes.csv") +
             " using 1:k with lines ls (k-1) title columnheader(k)",
         3 * profile_modes);
    // The map's axes fit the liquid exactly (autoscale fix): the map, its contour lines and the
    // wetted wall all lie inside, nothing is cut.
    const std::string potential = gnuplot_string("data/potential_m1_n1.dat"),
                      lines = gnuplot_string("figures/potential_contours.dat");
    plot("potential",
         "Velocity potential of the first lateral mode (m = 1, n = 1) at h = " + g(m_rep / m_u.L) +
             " " + L +
             " in the meridian plane, scaled to max |Psi| = 1 on the free surface: colour, "
             "labelled contour lines and the wetted wall.",
         meridian + "set view map\nset autoscale xfix\nset autoscale yfix\nset cblabel " +
             gnuplot_string("Psi / max|Psi| on the surface [-]") +
             "\nset palette rgbformulae 33,13,10\n"
             // The contour lines first, into a table, then one 2D plot: the map, the lines,
             // their levels as labels and the wall drawn over the map's edge.
             "set contour base\nset cntrparam levels incremental -1,0.2,1\nunset surface\nset "
             "table " +
             lines + "\nsplot " + potential +
             " using 1:2:3 with lines notitle\nunset table\nunset contour\nplot " + potential +
             " using 1:2:3 with image notitle, " + lines +
             " using 1:2 with lines lc rgb 'black' lw 1 title " +
             gnuplot_string("contours of Psi") + ", " + lines +
             " using 1:2:(sprintf('%.1f', $3)) every 60 with labels boxed " +
             figure_font(FigureFormat::png, true) + " notitle, " +
             gnuplot_string("data/wetted_wall.dat") +
             " using 1:2 with lines lw 3 lc rgb '#333333' title " + gnuplot_string("wetted wall"),
         2);
}

void Report::write_mesh_and_modes(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    const std::string L = m_u.l;
    heading(h, md, "mesh");
    figure(h, md, "mesh");
    figure(h, md, "surface_modes");
    figure(h, md, "potential");
    h << "<p>Modes at h = " << g(m_rep / m_u.L) << " " << L << ": ";
    for (const auto& [m, n, lam] : m_mode_list)
        h << "(m " << m << ", n " << n << ") lambda " << g(lam, 7) << "; ";
    h << "</p>\n";
}

} // namespace slosh::verify::report_sections
