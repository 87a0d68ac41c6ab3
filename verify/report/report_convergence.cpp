// Section 7 of the report: at one fill per region of the tank, the preset on three meshes each 1.5
// times finer, the observed order of convergence beside the theory.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/analysis/error_estimate.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

namespace {
// Each study mesh is this many times finer in every size than the last.
constexpr double study_refinement = 1.5;
} // namespace

// A sentence on the observed orders of a study fill against the theory.
std::string Report::order_sentence(const ConvFill& cf) const {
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
             std::string(m_tank.table_walls.empty()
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
std::vector<double> Report::convergence_fills() const {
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
void Report::convergence() {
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
        for (double scale :
             {1.0, 1 / study_refinement, 1 / (study_refinement * study_refinement)}) {
            s.orders = {1};
            s.modes = m_o.modes;
            s.mesh.scale = scale;
            fem::SloshProblem p(m_loop, h, s);
            p.setup();
            p.solve();
            const auto a = p.analog(m_tank.density, m_tank.axial_acceleration);
            const double rad = p.region().surface_radius();
            cf.levels.push_back({scale,
                                 p.space().size(),
                                 {std::sqrt(a.modes.front().kappa * rad), a.modes[0].mass / m_u.M,
                                  a.modes[0].depth / m_u.L, std::sqrt(a.modes.back().kappa * rad),
                                  a.fixed_mass / m_u.M, a.fixed_inertia / m_u.I}});
        }
        for (std::size_t i = 0; i < 6; ++i) {
            const double q1 = cf.levels[0].q[i], q2 = cf.levels[1].q[i], q3 = cf.levels[2].q[i];
            const auto e =
                three_mesh_error(q3, q2, q1, study_refinement, cf.theory, round_off_floor(q3));
            const std::string unit = std::string(units[i]) == "mass"      ? m_u.m
                                     : std::string(units[i]) == "length"  ? m_u.l
                                     : std::string(units[i]) == "inertia" ? m_u.i
                                                                          : "-";
            c << g(h / m_u.L, 10) << "," << cf.region << "," << names[i] << "," << unit << ","
              << g(q1, 12) << "," << g(q2, 12) << "," << g(q3, 12) << ","
              << (std::isfinite(e.observed_order) ? g(e.observed_order, 3) : std::string()) << ","
              << g(cf.theory, 2) << "," << g(e.error, 3) << "\n";
            cf.conv.push_back({names[i], unit, q1, q2, q3, e.observed_order, e.error});
        }
        m_conv_fills.push_back(std::move(cf));
    }
    spit(m_stage / "data" / "convergence.csv", c.str());
}

void Report::write_convergence(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    const std::string L = m_u.l;
    heading(h, md, "convergence");
    // The two methods in their own sentences (verify/analysis/error_estimate.hpp), then what the
    // study shows.
    const std::string hierarchy = hierarchy_estimate_sentence(),
                      study = three_mesh_estimate_sentence(study_refinement);
    const std::string shows =
        "The error bars of this report are the first; the study, at one fill of each region of "
        "the tank, shows the observed order of convergence in the mesh size beside the theory "
        "(2p for eigenvalues and the analog's values on a mesh graded into the corners; at most "
        "order 4 on a tabulated wall, which is only once differentiable at its rows).";
    h << "<p>" << escape(hierarchy) << " " << escape(study) << " " << escape(shows) << "</p>\n";
    md << hierarchy << " " << study << " " << shows << "\n\n";
    for (const auto& cf : m_conv_fills) {
        h << "<h3>h = " << g(cf.fill / m_u.L) << " " << L << " (" << cf.region << ")</h3>\n<p>"
          << whole_number(cf.levels[0].unknowns) << ", " << whole_number(cf.levels[1].unknowns)
          << ", " << whole_number(cf.levels[2].unknowns) << " unknowns; theoretical order "
          << g(cf.theory, 2) << ". " << escape(order_sentence(cf)) << "</p>\n"
          << "<table><tr><th>quantity</th><th>unit</th><th>coarse</th><th>medium</th><th>fine</"
             "th><th>observed order</th><th>"
             "theory</th><th>error of fine</th></tr>\n";
        md << "### h = " << g(cf.fill / m_u.L) << " " << L << " (" << cf.region << ")\n\n"
           << whole_number(cf.levels[0].unknowns) << ", " << whole_number(cf.levels[1].unknowns)
           << ", " << whole_number(cf.levels[2].unknowns) << " unknowns; theoretical order "
           << g(cf.theory, 2) << ". " << order_sentence(cf)
           << "\n\n| quantity | unit | coarse | medium | fine | observed order | theory | "
           << "error of fine |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
        for (const auto& c : cf.conv) {
            // The three meshes' values to the decimal place of the finest one's error, so that
            // their differences show and no digit below the error does.
            const std::string q1 = value_with_error(c.q1, c.error).value,
                              q2 = value_with_error(c.q2, c.error).value,
                              q3 = value_with_error(c.q3, c.error).value,
                              error = value_with_error(c.q3, c.error).error;
            h << "<tr><td>" << c.name << "</td><td>" << escape(c.unit) << "</td><td>" << q1
              << "</td><td>" << q2 << "</td><td>" << q3 << "</td><td>" << g(c.order, 3)
              << "</td><td>" << g(cf.theory, 2) << "</td><td>" << escape(error) << "</td></tr>\n";
            md << "| " << c.name << " | " << c.unit << " | " << q1 << " | " << q2 << " | " << q3
               << " | " << g(c.order, 3) << " | " << g(cf.theory, 2) << " | " << error << " |\n";
        }
        h << "</table>\n";
        md << "\n";
    }
}

} // namespace slosh::verify::report_sections
