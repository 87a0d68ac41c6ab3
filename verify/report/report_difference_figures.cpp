// The fill sweeps' difference figures: the table and the legacy methods in % of the FEM value, with
// the bands that say how far the FEM and the table may be off. Nothing is hidden without a word
// in the figure: the axis spans every difference and every FEM band drawn; a band the axis would
// flatten into a hairline is not drawn but named with its size; the table's tolerance (2 slug
// is 100 % of a nearly empty tank's slosh mass) is the one curve the axis may cut, and the
// figure says at how many points and where.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "verify/output/figure_text.hpp"
#include "verify/output/quoting.hpp"

namespace slosh::verify::report_sections {

namespace {

// A band whose full width is below this share of the axis is a hairline (5 pixels of a
// 500-pixel plot, about the width of the curves beside it): it is named, not drawn.
constexpr double visible_share = 0.01;
// Room above and below the differences: this share of their range (of at least 1 %).
constexpr double margin = 0.1;
// Digits of the axis limits in the script (the notes count against the limits as printed).
constexpr int limit_digits = 6;

// A band around zero: at each fill (x, report units) its half width in %.
struct Band {
    std::vector<double> x, half;
    double widest() const {
        double w = 0;
        for (double v : half)
            if (std::isfinite(v))
                w = std::max(w, v);
        return w;
    }
};

} // namespace

void Report::plot_difference_figure(const SweepQuantity& q) {
    const bool lambda = q.fig == "lambda", table = has_table_values();
    auto of = [&q](const Triple& t) { return t.*(q.get); };
    // The differences drawn, in %, set the axis.
    double lo = 0, hi = 0;
    auto cover = [&](double v) {
        if (std::isfinite(v))
            lo = std::min(lo, v), hi = std::max(hi, v);
    };
    Band error, geometry, tolerance;
    const auto columns = table_columns();
    const auto spec = std::find_if(columns.begin(), columns.end(),
                                   [&](const TableColumnSpec& c) { return c.key == q.table; });
    for (const auto& r : m_rows) {
        const double f = of(r.fem), h = r.h / m_u.L;
        cover(percent(of(r.table), f));
        if (lambda)
            cover(percent(r.table_gnc, f));
        cover(percent(of(r.cylinder), f));
        cover(percent(of(r.ritz), f));
        error.x.push_back(h), error.half.push_back(100 * of(r.fem_error) / std::abs(f));
        if (table && std::isfinite(of(r.table)) && spec != columns.end())
            tolerance.x.push_back(h),
                tolerance.half.push_back(100 * spec->tolerance * q.scale / std::abs(f));
    }
    for (const auto& b : m_band) {
        geometry.x.push_back(m_rows[b.row].h / m_u.L);
        geometry.half.push_back(100 * of(b.total()) / std::abs(of(m_rows[b.row].fem)));
    }
    const double span = std::max(hi - lo, 1e-300);
    auto shows = [&](const Band& b) { return 2 * b.widest() >= visible_share * span; };
    std::vector<std::string> notes;
    auto not_drawn = [&](const std::string& what, const Band& b) {
        notes.push_back(what + " not drawn: at most " + g(b.widest(), 2) +
                        " % of the FEM value, too small to show");
    };
    const bool draw_error = shows(error), draw_geometry = !m_band.empty() && shows(geometry),
               draw_tolerance = !tolerance.x.empty() && shows(tolerance);
    if (draw_error)
        cover(error.widest()), cover(-error.widest());
    else
        not_drawn("FEM discretisation error", error);
    if (draw_geometry)
        cover(geometry.widest()), cover(-geometry.widest());
    else if (!m_band.empty())
        not_drawn("FEM geometry band", geometry);
    if (!tolerance.x.empty() && !draw_tolerance)
        not_drawn("table tolerance", tolerance);
    const double pad = margin * std::max(hi - lo, 1.0);
    const std::string ylo = g(lo - pad, limit_digits), yhi = g(hi + pad, limit_digits);
    if (draw_tolerance) {
        // The one band the axis may cut: how many of its points, and over which fills.
        const double a = std::stod(ylo), b = std::stod(yhi);
        int beyond = 0;
        double first = 0, last = 0;
        for (std::size_t k = 0; k < tolerance.x.size(); ++k)
            if (-tolerance.half[k] < a || tolerance.half[k] > b) {
                first = beyond ? std::min(first, tolerance.x[k]) : tolerance.x[k];
                last = beyond ? std::max(last, tolerance.x[k]) : tolerance.x[k];
                ++beyond;
            }
        if (beyond)
            notes.push_back("table tolerance band: " + std::to_string(beyond) + " of " +
                            std::to_string(tolerance.x.size()) + " points beyond the axis (" +
                            (first == last ? "at h = " + g(first, 4)
                                           : "h from " + g(first, 4) + " to " + g(last, 4)) +
                            " " + m_u.l + ")");
    }

    const std::string cmp = gnuplot_string("data/comparison.csv"),
                      rows = gnuplot_string("data/table_rows.csv"),
                      band = gnuplot_string("data/geometry_band.csv");
    // A band between -100 v / fem and +100 v / fem, the columns by name.
    auto between = [](const std::string& v, const std::string& fem) {
        return ":(-100*" + v + "/" + fem + "):(100*" + v + "/" + fem + ")";
    };
    std::vector<std::string> curves;
    if (draw_error)
        curves.push_back(cmp + " using 1" +
                         between(comparison_ref("fem_" + q.stem + "_error" + q.unit),
                                 comparison_ref("fem_" + q.stem + q.unit)) +
                         " with filledcurves ls 6 title " +
                         gnuplot_string("FEM discretisation error"));
    if (draw_geometry) {
        const std::string v = band_ref(q.stem + "_geometry_band" + q.unit),
                          fem = band_ref("fem_" + q.stem + q.unit);
        curves.push_back(
            band + " using 1" + between(v, fem) + " with filledcurves ls 7 title " +
            gnuplot_string("FEM geometry band (at " + std::to_string(m_band.size()) + " fills)"));
        curves.push_back(band + " using 1:(100*" + v + "/" + fem +
                         ") with linespoints ls 7 notitle");
        curves.push_back(band + " using 1:(-100*" + v + "/" + fem +
                         ") with linespoints ls 7 notitle");
    }
    if (table) {
        const std::string fem = row_ref("fem_" + q.stem + q.unit);
        if (draw_tolerance)
            curves.push_back(rows + " using 3" +
                             between(row_ref(q.table + "_tolerance" + q.unit), fem) +
                             " with filledcurves ls 8 title " + gnuplot_string("table tolerance"));
        curves.push_back(rows + " using 3:" + row_ref(q.table + "_diff_percent") +
                         " with points ls 2 title " +
                         gnuplot_string(lambda ? "table FCS" : "table"));
        if (lambda)
            curves.push_back(rows + " using 3:" + row_ref("lambda_gnc_diff_percent") +
                             " with points ls 3 title " + gnuplot_string("table GN&C"));
    }
    curves.push_back(
        cmp + " using 1:" + comparison_ref("equivalent_cylinder_" + q.stem + "_diff_percent") +
        " with lines ls 4 title " + gnuplot_string("equivalent cylinder"));
    curves.push_back(cmp +
                     " using 1:" + comparison_ref("bessel_series_" + q.stem + "_diff_percent") +
                     " with lines ls 5 title " + gnuplot_string("Bessel series"));

    std::string d = fill_axis() + sweep_styles() + "set yrange [" + ylo + ":" + yhi +
                    "]\nset ylabel " + gnuplot_string("difference from the FEM [%]") + "\n";
    if (!notes.empty()) {
        d += "set title ";
        for (std::size_t k = 0; k < notes.size(); ++k)
            d += (k ? " . \"\\n\" . " : "") + gnuplot_string(notes[k]);
        d += ' ';
        d += figure_font(FigureFormat::png, true);
        d += '\n';
    }
    d += "plot ";
    int entries = 0;
    for (std::size_t k = 0; k < curves.size(); ++k) {
        d += (k ? ", " : "") + curves[k];
        entries += curves[k].find(" notitle") == std::string::npos;
    }
    // Built by appending: the caption names only what this case's figure draws.
    std::string caption = "Difference of the " + q.words + " from the FEM in % of the FEM value: ";
    if (table)
        caption += "the table at its rows, its own tolerance as a band around zero (a row inside "
                   "the band is within it), and ";
    caption += "the legacy methods; around zero the FEM's discretisation error";
    if (!m_band.empty())
        caption += " and its geometry band (tabulated in this section)";
    caption += " where they show at this scale. The figure names what it does not draw and how "
               "many points lie beyond its axis.";
    plot(q.fig + "_diff", caption, d, entries);
}

} // namespace slosh::verify::report_sections
