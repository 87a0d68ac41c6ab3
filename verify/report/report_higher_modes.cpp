// Section 6 of the report: the higher lateral modes and the full mechanical analog over the fill
// (fixed mass, impulsive mass, sum rule), plotted from the columns of data/sweep.csv.
#include "verify/report/report_document.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "verify/output/quoting.hpp"

namespace slosh::verify::report_sections {

std::string Report::mass_tag() const {
    return m_u.imperial ? "slug" : "kg";
}

std::string Report::inertia_tag() const {
    return m_u.imperial ? "slug_ft2" : "kg_m2";
}

std::vector<std::string> Report::sweep_header() const {
    std::vector<std::string> h;
    const auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
    for (const auto& c : cols)
        h.push_back(c.name);
    return h;
}

std::string Report::column_ref(const std::string& name) const {
    const auto h = sweep_header();
    for (std::size_t k = 0; k < h.size(); ++k)
        if (h[k] == name)
            return "($" + std::to_string(k + 1) + ")";
    throw std::runtime_error("report: no sweep column " + name);
}

std::string Report::higher_mode_plots(const std::string& sw) const {
    std::string s;
    for (int n = 2; n <= m_o.modes; ++n)
        s += ", " + sw + " using 2:" + column_ref("lambda_" + std::to_string(n)) +
             " with lines ls " + std::to_string(n) + " title " +
             gnuplot_string("n = " + std::to_string(n));
    return s;
}

// The higher lateral modes and the masses of the analog over the fill, from data/sweep.csv.
void Report::plot_higher_mode_figures() {
    const std::string L = m_u.l;
    const std::string hx = fill_axis();
    const std::string sw = gnuplot_string("data/sweep.csv");
    plot("higher_modes",
         "Frequency factors of the first " + std::to_string(m_o.modes) +
             " lateral (m = 1) modes over the fill.",
         hx + six_styles() + "set ylabel " + gnuplot_string("lambda_n [-]") + "\nplot " + sw +
             " using 2:" + column_ref("lambda_1") + " with lines ls 1 title " +
             gnuplot_string("n = 1") + higher_mode_plots(sw),
         m_o.modes);
    // Fractions of the liquid mass; the residual's log axis labelled 1e-8, not 0.00000001.
    const std::string liquid = column_ref("liquid_mass_" + mass_tag());
    auto fraction = [&](const std::string& column) {
        return "(" + column_ref(column) + "/" + liquid + ")";
    };
    plot("analog",
         "Masses of the analog as fractions of the liquid mass: first slosh mass, fixed mass "
         "(modes kept) and impulsive mass (line and rings: it lies on the fixed mass where the "
         "modes kept carry the whole slosh mass); sum-rule residual.",
         hx + six_styles() + "set ylabel " + gnuplot_string("fraction of liquid mass [-]") +
             "\nset y2label " + gnuplot_string("sum-rule residual [-]") +
             "\nset y2tics\nset logscale y2\nset format y2 '%.0te%T'\nplot " + sw +
             " using 2:" + fraction("slosh_mass_1_" + mass_tag()) + " with lines ls 1 title " +
             gnuplot_string("slosh mass, mode 1") + ", " + sw +
             " using 2:" + fraction("fixed_mass_" + mass_tag()) + " with lines ls 2 title " +
             gnuplot_string("fixed mass (modes kept)") + ", " + sw +
             " using 2:" + fraction("impulsive_mass_" + mass_tag()) +
             " with linespoints ls 3 pi 8 title " + gnuplot_string("impulsive mass") + ", " + sw +
             " using 2:(abs(" + column_ref("sum_rule_residual_" + mass_tag()) + ")/" + liquid +
             ") axes x1y2 with lines ls 4 title " + gnuplot_string("sum-rule residual (right)"),
         4);
    plot("analog_inertia",
         "Fixed-mass height z_0 above the lowest point and fixed-mass pitch inertia I_0 over "
         "the fill.",
         hx + "set ylabel " + gnuplot_string("z_0 [" + L + "]") + "\nset y2label " +
             gnuplot_string("I_0 [" + m_u.i + "]") + "\nset y2tics\nplot " + sw +
             " using 2:" + column_ref("fixed_mass_height_" + L) + " with lines lw 2 title " +
             gnuplot_string("z_0") + ", " + sw +
             " using 2:" + column_ref("fixed_inertia_" + inertia_tag()) +
             " axes x1y2 with lines title " + gnuplot_string("I_0 (right)"),
         2);
}

void Report::write_higher_modes(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    heading(h, md, "higher_modes");
    for (const char* f : {"higher_modes", "analog", "analog_inertia"})
        figure(h, md, f);
}

} // namespace slosh::verify::report_sections
