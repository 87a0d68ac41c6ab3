// Section 4 of the report: the sweep over the fill levels (the FEM with its error estimates, the
// legacy methods, the table at its rows) and its figures.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "verify/analysis/fill_selection.hpp"
#include "verify/output/quoting.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

// The fills: those given (--fills, --range, --table-rows, as `slosh sweep` takes them); else
// every kept row of the case's table; else the case's [fill] and an even spread between its
// lowest and highest; else the default range by volume. m_fill_source says which, in the
// settings.
void Report::sweep() {
    const FillChoice& given = m_o.fills;
    if (!given.fills.empty() || !given.range.empty() || given.table_rows) {
        m_fills = select_fills(m_tank, given);
        m_fill_source = !given.fills.empty()   ? "the fills given (--fills)"
                        : !given.range.empty() ? "the range given (--range " + given.range + ")"
                                               : "every kept row of the table (--table-rows)";
    } else if (!m_tank.table_walls.empty()) {
        FillChoice fc;
        fc.table_rows = true;
        m_fills = select_fills(m_tank, fc);
        m_fill_source = "every kept row of the table";
    } else if (!m_tank.fills.empty()) {
        m_fills = m_tank.fills;
        // The case's own fills and an even spread between its lowest and highest.
        const double a = *std::min_element(m_fills.begin(), m_fills.end());
        const double b = *std::max_element(m_fills.begin(), m_fills.end());
        constexpr int spread = 16;
        for (int k = 0; k <= spread; ++k)
            m_fills.push_back(a + (b - a) * k / spread);
        m_fill_source = "the case's [fill] levels and " + std::to_string(spread + 1) +
                        " fills evenly between its lowest and highest";
    } else {
        FillChoice fc;
        fc.range = report_default_range;
        m_fills = select_fills(m_tank, fc);
        m_fill_source = "5 to 95 % of the capacity by volume, 5 % apart: the default, the case "
                        "file has no [fill] (add [fill] heights or levels to " +
                        m_tank.path + ", or give --fills, --range)";
    }
    std::sort(m_fills.begin(), m_fills.end());
    m_fills.erase(std::unique(m_fills.begin(), m_fills.end(),
                              [](double x, double y) {
                                  return std::abs(x - y) < 1e-12 * std::max(1.0, std::abs(x));
                              }),
                  m_fills.end());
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

std::vector<SweepQuantity> Report::sweep_quantities() const {
    const std::string L = m_u.l, M = m_u.m;
    return {{"lambda", "lambda", "lambda_fcs", "", "lambda = omega / sqrt(a_x / a) [-]",
             "frequency factor", &Triple::lambda, 1.0},
            {"mass", "slosh_mass", "slosh_mass", "_" + M, "slosh mass [" + M + "]", "slosh mass",
             &Triple::mass, m_u.M},
            {"xcg", "slosh_xcg_from_surface", "slosh_xcg_from_surface", "_" + L,
             "slosh XCG below the surface [" + L + "]", "slosh XCG", &Triple::xcg, m_u.L}};
}

// lambda, the slosh mass and its depth over the fill against the table and the legacy methods,
// and each one's difference from the FEM (report_difference_figures.cpp).
void Report::plot_sweep_figures() {
    const std::string cmp = gnuplot_string("data/comparison.csv");
    const bool table = has_table_values();
    // Captions name only what the figure draws: the table where the case has one.
    const std::string against = table ? "against the published table at its rows (markers) and "
                                        "the legacy methods."
                                      : "against the legacy methods.";
    const std::string captions[] = {
        "Frequency factor lambda = omega / sqrt(a_x / a) of the first lateral mode over the "
        "fill: FEM (line) " +
            against,
        "First slosh mass over the fill: FEM (line) " + against,
        "Depth of the first slosh mass below the free surface (NSTS 08209 'slosh XCG from "
        "surface'): FEM (line) " +
            against};
    const auto quantities = sweep_quantities();
    for (std::size_t k = 0; k < quantities.size(); ++k) {
        const SweepQuantity& x = quantities[k];
        const bool lambda = x.fig == "lambda";
        std::string p = "plot " + cmp + " using 1:" + comparison_ref("fem_" + x.stem + x.unit) +
                        " with lines ls 1 title " + gnuplot_string("FEM");
        if (table) {
            p += ", " + cmp +
                 " using 1:" + comparison_ref("table_" + x.stem + (lambda ? "_fcs" : "") + x.unit) +
                 " with points ls 2 title " +
                 gnuplot_string(std::string("table") + (lambda ? " FCS" : "") + " (rows)");
            if (lambda)
                p += ", " + cmp + " using 1:" + comparison_ref("table_lambda_gnc") +
                     " with points ls 3 title " + gnuplot_string("table GN&C (rows)");
        }
        p += ", " + cmp + " using 1:" + comparison_ref("equivalent_cylinder_" + x.stem + x.unit) +
             " with lines ls 4 title " + gnuplot_string("equivalent cylinder") + ", " + cmp +
             " using 1:" + comparison_ref("bessel_series_" + x.stem + x.unit) +
             " with lines ls 5 title " + gnuplot_string("Bessel series");
        const int entries = 3 + (table ? 1 + lambda : 0); // FEM, table, legacy methods
        plot(x.fig, captions[k],
             fill_axis() + sweep_styles() + "set ylabel " + gnuplot_string(x.label) + "\n" + p,
             entries);
        plot_difference_figure(x);
    }
}

void Report::write_sweeps(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    heading(h, md, "sweeps");
    for (const char* f : {"lambda", "lambda_diff", "mass", "mass_diff", "xcg", "xcg_diff"})
        figure(h, md, f);
    band_table(h, md);
}

} // namespace slosh::verify::report_sections
