#include "verify/report/vehicle_report.hpp"
#include "verify/output/quoting.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <thread>

#include "fem/coupled_vehicle.hpp"
#include "mesh/text_stream.hpp"
#include "verify/analysis/comparison.hpp"
#include "verify/output/figure_text.hpp"
#include "verify/output/run_process.hpp"
#include "verify/report/html_page.hpp"
#include "verify/vehicle/vehicle_differences.hpp"

namespace slosh::verify {

namespace {

namespace fs = std::filesystem;

// Points per beam element of a drawn deflection: the Hermite cubic between two nodes is drawn
// as eight chords, closer to the curve than the figure's line width.
constexpr int samples_per_element = 8;
// Digits of the drawn data: the mode-shape CSV's (--shapes), so the figure and the CSV agree
// at the nodes to the printed digits.
constexpr int data_digits = 10;
// Digits of the tables: the table output's.
constexpr int table_digits = 8, share_digits = 4;
// Headroom of the deflection and slosh axes over their largest value (the curve between nodes
// may exceed the largest nodal deflection, 1 length unit, slightly).
constexpr double axis_headroom = 1.2;
// A slosh bar shorter than this fraction of the largest is not named (its name would sit on the
// axis over the other coordinates of its tank).
constexpr double named_bar = 0.05;
// Characters of a title line that fit the figure's width in the title's (small) font: four
// fifths of the canvas, the key beside the plot taking the rest.
const std::size_t title_width =
    static_cast<std::size_t>(figure_text_columns(FigureFormat::svg, 0.8));
// Tank colours, repeated beyond the eighth tank: the slosh bars in the full colour, the span in
// a pale one (opaque: not every SVG renderer draws transparency).
constexpr const char* tank_colours[] = {"#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                        "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
constexpr const char* span_colours[] = {"#f6d3d3", "#d3eed3", "#e4dbef", "#ffe3c6",
                                        "#e8dcd8", "#f9dcef", "#cdf1f5", "#f1f1cb"};
static_assert(std::size(tank_colours) == std::size(span_colours));
constexpr std::size_t colour_count = std::size(tank_colours);

std::string num(double v, int digits) {
    return short_number(v + 0.0, digits);
}

// What a representation is, in words (a representation without words here is named only).
std::string liquid_text(LiquidKind k) {
    static const std::map<std::string, std::string> words = {{"fem", "exact potential flow"},
                                                             {"analog", "spring-mass analog"},
                                                             {"frozen", "frozen liquid, no slosh"}};
    const auto it = words.find(liquid_name(k));
    return it == words.end() ? liquid_name(k) : it->second;
}

std::string figure_name(const VehicleRun& r, std::size_t mode) {
    return "mode_" + liquid_name(r.kind) + "_" + std::to_string(mode + 1);
}

// The tank a slosh coordinate ("<tank>.xi_1") belongs to, and the coordinate's own name.
std::pair<std::size_t, std::string> slosh_owner(const std::vector<TankSolution>& tanks,
                                                const std::string& label) {
    for (std::size_t k = 0; k < tanks.size(); ++k)
        if (label.size() > tanks[k].name.size() + 1 && label.starts_with(tanks[k].name + "."))
            return {k, label.substr(tanks[k].name.size() + 1)};
    return {tanks.size(), label};
}

// The title's lines after the first: the energy shares, broken between owners so that no line
// is wider than the figure. The tanks' shares only where the liquid has slosh coordinates
// (frozen liquid stores none).
std::vector<std::string> shares_lines(const VehicleReportData& d, const VehicleRun& r,
                                      const fem::CoupledMode& m) {
    std::vector<std::string> lines = {"energy shares: structure " +
                                      num(100 * m.structure_share, 3) + " %"};
    for (std::size_t k = 0; has_slosh(r) && k < d.tanks.size() && k < m.tank_shares.size(); ++k) {
        const std::string share = d.tanks[k].name + " " + num(100 * m.tank_shares[k], 3) + " %";
        if (lines.back().size() + share.size() + 2 > title_width)
            lines.back() += ",", lines.push_back(share);
        else
            lines.back() += ", " + share;
    }
    return lines;
}

} // namespace

std::string mode_shape_script(const VehicleReportData& d, const VehicleRun& run, std::size_t mode,
                              const std::string& name) {
    const DisplayUnit &L = d.system.length, &M = d.system.mass;
    const fem::CoupledMode& m = run.modes.at(mode);
    const fem::BeamStructure& s = d.structure;
    const fem::CoupledVehicle beams(s); // the Hermite interpolation of the beam coordinates
    const Eigen::VectorXd q = m.shape.head(s.dof_count());
    mesh::TextStream g;
    g << figure_terminal(FigureFormat::svg) << "set output "
      << gnuplot_string("figures/" + name + ".svg")
      << "\nset termoption noenhanced\nset datafile separator ','\nset key outside right "
         "top box\nset grid\nset xzeroaxis\n";
    // Lines joined by gnuplot's "\n" (a double-quoted string) between the single-quoted texts.
    g << "set title "
      << gnuplot_string("mode " + std::to_string(mode + 1) + ", " + liquid_name(run.kind) +
                        " liquid: " + num(m.frequency, table_digits) + " Hz, generalized mass " +
                        num(M.from_si(m.generalized_mass), 6) + " " + M.symbol);
    for (const auto& line : shares_lines(d, run, m))
        g << " . \"\\n\" . " << gnuplot_string(line);
    g << " " << figure_font(FigureFormat::svg, true) << "\n";
    g << "set xlabel " << gnuplot_string("z [" + L.symbol + "]") << "\nset ylabel "
      << gnuplot_string("beam deflection w [" + L.symbol + "]") << "\nset yrange ["
      << -axis_headroom << ":" << axis_headroom << "]\n";
    // Tank spans: shaded from the liquid's lowest point to its free surface.
    for (std::size_t k = 0; k < d.tanks.size(); ++k) {
        const TankSolution& t = d.tanks[k];
        const double z0 = L.from_si(t.z_bottom + t.offset),
                     z1 = L.from_si(t.fill_height + t.offset);
        g << "set object " << k + 1 << " rect from " << num(z0, data_digits) << ",graph 0 to "
          << num(z1, data_digits) << ",graph 1 behind fc rgb '" << span_colours[k % colour_count]
          << "' fs solid 1.0 noborder\n";
        g << "set label " << k + 1 << " " << gnuplot_string(t.name) << " at "
          << num(0.5 * (z0 + z1), data_digits) << ",graph 0.97 rotate by 90 right "
          << figure_font(FigureFormat::svg, true) << "\n";
    }
    // The deflection along each beam (a blank line between beams: a spring joint is a jump).
    g << "$w << EOD\n";
    std::vector<std::vector<const fem::BeamStructure::Element*>> by_beam;
    for (const auto& e : s.elements()) {
        if (by_beam.size() <= static_cast<std::size_t>(e.beam))
            by_beam.resize(e.beam + 1);
        by_beam[e.beam].push_back(&e);
    }
    Eigen::RowVectorXd N, dN;
    for (std::size_t b = 0; b < by_beam.size(); ++b) {
        auto& els = by_beam[b];
        std::sort(els.begin(), els.end(), [&s](const auto* x, const auto* y) {
            return s.node_z(x->lower) < s.node_z(y->lower);
        });
        for (std::size_t e = 0; e < els.size(); ++e) {
            const double z1 = s.node_z(els[e]->lower), z2 = s.node_z(els[e]->upper);
            for (int k = e == 0 ? 0 : 1; k <= samples_per_element; ++k) {
                // The nodes themselves exactly (the CSV's heights), the points between evenly.
                const double z =
                    k == samples_per_element ? z2 : z1 + (z2 - z1) * k / samples_per_element;
                beams.interpolation(static_cast<int>(b), z, N, dN);
                g << num(L.from_si(z), data_digits) << "," << num(N.dot(q), data_digits) << "\n";
            }
        }
        if (b + 1 < by_beam.size())
            g << "\n";
    }
    g << "EOD\n";
    // Slosh coordinates at their tank's free-surface height, in their unit (a length: the
    // largest deflection is 1 length unit, so the amplitude keeps its number in either system).
    struct Amplitude {
        std::size_t tank;
        double z, value;
        std::string coordinate;
    };
    std::vector<Amplitude> amplitudes;
    double largest = 0;
    for (std::size_t i = 0; i < run.labels.size(); ++i) {
        if (!std::isnan(run.coordinate_z[i]))
            continue;
        const auto [k, coordinate] = slosh_owner(d.tanks, run.labels[i]);
        if (k == d.tanks.size())
            continue;
        const TankSolution& t = d.tanks[k];
        const double a = m.shape(static_cast<Eigen::Index>(i));
        largest = std::max(largest, std::abs(a));
        amplitudes.push_back({k, L.from_si(t.fill_height + t.offset), a, coordinate});
    }
    std::vector<std::string> blocks(d.tanks.size());
    for (const auto& a : amplitudes)
        // Only the bars that show are named: the others' names would print over each other.
        blocks[a.tank] += num(a.z, data_digits) + "," + num(a.value, data_digits) + "," +
                          (std::abs(a.value) >= named_bar * largest ? a.coordinate : "") + "\n";
    std::string plot = "plot $w using 1:2 with lines lw 2 lc rgb '#1f4e79' title " +
                       gnuplot_string("beam deflection w [" + L.symbol + "]");
    if (largest > 0) {
        g << "set ytics nomirror\nset y2tics\nset y2label "
          << gnuplot_string("slosh amplitude (xi_n or x_n) [" + L.symbol + "]") << "\nset y2range ["
          << num(-axis_headroom * largest, 6) << ":" << num(axis_headroom * largest, 6) << "]\n";
        for (std::size_t k = 0; k < blocks.size(); ++k) {
            if (blocks[k].empty())
                continue;
            const std::string block = "$slosh" + std::to_string(k + 1);
            g << block << " << EOD\n" << blocks[k] << "EOD\n";
            plot += ", \\\n  " + block + " using 1:2 axes x1y2 with impulses lw 3 lc rgb '" +
                    tank_colours[k % colour_count] + "' title " +
                    gnuplot_string(d.tanks[k].name + " slosh [" + L.symbol + "]") + ", \\\n  " +
                    block + " using 1:2:3 axes x1y2 with labels left offset 0.5,0 " +
                    figure_font(FigureFormat::svg, true) + " notitle";
        }
    }
    g << plot << "\n";
    return g.str();
}

VehicleReport::VehicleReport(const std::string& dir) : m_folder(dir, false, "--report") {}

void VehicleReport::write(const VehicleReportData& d) {
    const fs::path& stage = m_folder.stage();
    fs::create_directories(stage / "figures");
    const DisplayUnit &L = d.system.length, &M = d.system.mass, &A = d.system.acceleration;
    const std::string l = L.symbol, mu = M.symbol;
    std::vector<std::string> names;
    for (const auto& r : d.runs)
        for (std::size_t m = 0; m < std::min(r.modes.size(), d.listed); ++m) {
            const std::string name = figure_name(r, m);
            spit(stage / "figures" / (name + ".gp"), mode_shape_script(d, r, m, name));
            names.push_back(name);
        }
    const bool gnuplot = run_process({"gnuplot", "--version"}, stage).succeeded();
    if (gnuplot)
        draw_figures(stage, names, "svg", static_cast<int>(std::thread::hardware_concurrency()));

    const VehicleModel& v = d.model;
    mesh::TextStream h;
    h << html_head("slosh vehicle: " + v.name);
    h << "<h1>Coupled modes of a vehicle: " << escape(v.name) << "</h1>\n<p>"
      << escape(v.description) << "</p>\n<p>Vehicle file <code>" << escape(v.path)
      << "</code>; written by slosh " << SLOSH_REPORT_VERSION << " (tank FEM preset "
      << escape(d.preset) << ").</p>\n";
    h << "<h2>1. Vehicle</h2>\n<p>Structure: " << d.structure.node_count() << " nodes, "
      << d.structure.elements().size() << " elements, mass " << num(M.from_si(d.structure_mass), 6)
      << " " << mu << "; axial acceleration " << num(A.from_si(v.axial_acceleration), 6) << " "
      << A.symbol << "; reference z " << num(L.from_si(v.reference_z), 6) << " " << l
      << " (the centre of the rigid-body rotation).</p>\n<p>" << escape(vehicle_conventions(l, mu, d.runs.front().frame))
      << "</p>\n";

    h << "<h2>2. Tanks</h2>\n<table><tr><th>tank</th><th>case</th><th>beam</th><th>fill height ["
      << l << "]</th><th>liquid mass [" << mu << "]</th><th>z bottom [" << l
      << "]</th><th>z surface [" << l
      << "]</th><th>slosh coordinates</th><th>first slosh frequency, tank-fixed "
         "[Hz]</th></tr>\n";
    for (std::size_t i = 0; i < d.tanks.size(); ++i) {
        const TankSolution& k = d.tanks[i];
        const double first =
            std::sqrt(v.axial_acceleration * k.kappa.front()) / (2 * std::numbers::pi);
        h << "<tr><td>" << escape(k.name) << "</td><td>" << escape(v.tanks[i].case_path)
          << "</td><td>" << escape(v.beams[k.beam].name) << "</td><td>"
          << num(L.from_si(k.fill_height), table_digits) << "</td><td>"
          << num(M.from_si(k.liquid_mass), table_digits) << "</td><td>"
          << num(L.from_si(k.z_bottom + k.offset), table_digits) << "</td><td>"
          << num(L.from_si(k.fill_height + k.offset), table_digits) << "</td><td>" << k.kappa.size()
          << " modes</td><td>" << num(first, table_digits) << "</td></tr>\n";
    }
    h << "</table>\n<p>Fill heights in the tank's own frame; z bottom and z surface (the liquid's "
         "lowest point and its free surface) in the vehicle's.</p>\n";

    h << "<h2>3. System modes</h2>\n";
    for (const auto& r : d.runs) {
        h << "<h3>Liquid: " << liquid_name(r.kind) << " (" << liquid_text(r.kind)
          << ")</h3>\n<table><tr><th>mode</th><th>frequency [Hz]</th><th>omega "
             "[rad/s]</th><th>generalized mass ["
          << mu << "]</th><th>structure share [-]</th>";
        for (const auto& k : d.tanks)
            h << "<th>" << escape(k.name) << " slosh share [-]</th>";
        h << "</tr>\n";
        for (std::size_t m = 0; m < std::min(r.modes.size(), d.listed); ++m) {
            const auto& md = r.modes[m];
            h << "<tr><td>" << m + 1 << "</td><td>" << num(md.frequency, table_digits)
              << "</td><td>" << num(std::sqrt(md.omega2), table_digits) << "</td><td>"
              << num(M.from_si(md.generalized_mass), table_digits) << "</td><td>"
              << num(md.structure_share, share_digits) << "</td>";
            for (double sh : md.tank_shares)
                h << "<td>" << num(sh, share_digits) << "</td>";
            h << "</tr>\n";
        }
        h << "</table>\n";
    }

    const auto differences = representation_differences(d.runs, d.listed);
    if (!differences.empty()) {
        h << "<h2>4. Differences between the representations</h2>\n";
        for (const auto& df : differences) {
            const std::string ref = liquid_name(df.reference), rep = liquid_name(df.kind);
            h << "<h3>" << rep << " against " << ref << "</h3>\n<p>"
              << (df.against_bending
                      ? "The k-th mode of " + rep +
                            " (no slosh coordinates) against the k-th bending mode of " + ref +
                            " (a mode whose structure share exceeds the ratio " +
                            num(bending_share, 3) + ")."
                      : "The k-th mode of " + rep + " against the k-th of " + ref +
                            " (both have the same slosh coordinates).")
              << "</p>\n<table><tr><th>mode</th>"
              << (df.against_bending ? "<th>" + ref + " mode</th>" : std::string()) << "<th>" << ref
              << " [Hz]</th><th>" << rep << " [Hz]</th><th>difference [-]</th></tr>\n";
            for (const auto& row : df.rows) {
                h << "<tr><td>" << row.mode + 1 << "</td>";
                if (df.against_bending)
                    h << "<td>mode " << row.reference_mode + 1 << "</td>";
                char rel[32];
                std::snprintf(rel, sizeof rel, "%+.2e", row.relative);
                h << "<td>" << num(row.reference_hz, table_digits) << "</td><td>"
                  << num(row.hz, table_digits) << "</td><td>" << rel << "</td></tr>\n";
            }
            h << "</table>\n";
        }
        h << "<p>" << escape(vehicle_differences_note()) << "</p>\n";
    }

    h << "<h2>" << (differences.empty() ? "4" : "5")
      << ". Mode shapes</h2>\n<p>As the coupling report's Figs. 12-49 give each system mode's "
         "shape with its frequency and generalized mass on top: each figure is one mode of one "
         "liquid representation. Along the vehicle (z, horizontal) the beam deflection w(z) "
         "(left axis) is drawn through the elements' Hermite shapes, not only at the nodes; the "
         "tanks' spans (liquid bottom to free surface) are shaded; each slosh coordinate (fem: "
         "xi_n, the free-surface elevation at the wall; analog: x_n, the slosh mass's "
         "displacement) stands as a bar at its tank's free-surface height on the right axis, "
         "whose scale is its own (slosh amplitudes of a slosh mode dwarf the beam's). The title "
         "gives the frequency, the generalized mass and the energy shares. One figure per "
         "representation: their k-th modes are not one mode (frozen liquid has no slosh modes) "
         "and their slosh coordinates mean different things; the differences are in the tables "
         "above.</p>\n";
    if (!gnuplot)
        h << "<p>gnuplot is not installed: the figures were not drawn. Each script in "
             "<code>figures/</code> draws its figure when run with gnuplot in this folder.</p>\n";
    for (const auto& r : d.runs) {
        if (r.modes.empty())
            continue;
        h << "<h3>Liquid: " << liquid_name(r.kind) << "</h3>\n";
        for (std::size_t m = 0; m < std::min(r.modes.size(), d.listed); ++m) {
            const std::string name = figure_name(r, m);
            const std::string caption = "System mode " + std::to_string(m + 1) + ", liquid " +
                                        liquid_name(r.kind) + " (" + liquid_text(r.kind) + ").";
            if (gnuplot)
                h << figure_html(stage, name, "svg", caption);
            else
                h << "<p>" << escape(caption) << " Script: <code>figures/" << name
                  << ".gp</code>.</p>\n";
        }
    }
    h << "</body></html>\n";
    spit(stage / "vehicle.html", h.str());
    m_folder.commit();
}

} // namespace slosh::verify
