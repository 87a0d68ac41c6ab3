// The report's low-gravity section, for a case with a surface tension: at the representative
// fill, the sweep over axial accelerations from 1 g0 down to 1e-6 g0 (the columns of
// `slosh sweep --accel`, in data/bond_sweep.csv), its first capillary-gravity frequency factor
// against the Bond number beside the flat surface's, and the same fill at zero gravity
// (data/zero_gravity.csv) with its frequency, slosh mass and depth and why it has no pendulum.
#include "verify/report/report_document.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "verify/analysis/capillary_analysis.hpp"
#include "verify/analysis/mode_damping.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/units.hpp"
#include "verify/output/number_text.hpp"
#include "verify/output/quoting.hpp"
#include "verify/report/html_page.hpp"
#include "verify/tables/column_names.hpp"

namespace slosh::verify::report_sections {

namespace {

// Issue 35's range of flight: upper stages in coast and spacecraft at 1e-6 to 1e-2 g0, and 1 g0
// where the flat surface holds; a decade apart.
constexpr int bond_decades = 6;

std::vector<double> bond_accelerations() {
    std::vector<double> a;
    for (int k = 0; k <= bond_decades; ++k)
        a.push_back(standard_gravity * std::pow(10.0, -k));
    return a;
}

// The capillary-gravity row of the first lateral mode (m = 1, n = 1).
std::size_t first_lateral(const FillResult& r) {
    for (std::size_t k = 0; k < r.capillary.size(); ++k)
        if (r.capillary[k].m == 1 && r.capillary[k].n == 1)
            return k;
    throw fem::NumericalError("report: no m = 1 capillary-gravity mode");
}

} // namespace

bool Report::has_low_gravity() const {
    return m_tank.surface_tension > 0;
}

std::vector<SweepColumn> Report::bond_columns() const {
    auto cols = sweep_columns(m_tank, m_settings, m_settings.problem.orders);
    cols.insert(cols.begin(), acceleration_column(m_tank)); // as `slosh sweep --accel` has it
    return cols;
}

// The sweep over the accelerations at the representative fill, and zero gravity (not with
// damping: the viscous boundary layer needs an acceleration).
void Report::bond_sweep() {
    if (!has_low_gravity())
        return;
    const auto orders = m_settings.problem.orders;
    m_bond_results = run_sweep_at(m_tank, {m_rep}, m_settings, bond_accelerations());
    spit(m_stage / "data" / "bond_sweep.csv",
         format_sweep(m_tank, m_settings, orders, m_bond_results, "csv", bond_columns()));
    if (damping_method(m_tank) != "none")
        return;
    m_zero_gravity = run_sweep_at(m_tank, {m_rep}, m_settings, {0.0});
    spit(m_stage / "data" / "zero_gravity.csv",
         format_sweep(m_tank, m_settings, orders, m_zero_gravity, "csv", bond_columns()));
}

// The static meniscus at the representative fill at every other decade of the sweep's
// accelerations and at zero gravity (when solved): its shape in data/meniscus.csv, columns
// r_<k>_<L>, z_<k>_<L> for the k-th acceleration. None where the case's contact angle is the flat
// surface's angle at the wall there: the meniscus is then flat at every Bond number.
void Report::static_menisci() {
    if (!has_low_gravity())
        return;
    fem::SloshProblem p(m_loop, m_rep, m_settings.problem);
    p.setup();
    if (flat_is_equilibrium(contact_points(p.region()), m_tank.contact_angle)) {
        m_flat_meniscus = true;
        return;
    }
    const auto all = bond_accelerations();
    for (std::size_t k = 0; k < all.size(); k += 2)
        m_meniscus_accelerations.push_back(all[k]);
    if (!m_zero_gravity.empty())
        m_meniscus_accelerations.push_back(0.0);
    for (double a : m_meniscus_accelerations)
        m_menisci.push_back(static_meniscus(m_tank, p, a));
    std::vector<std::string> names;
    for (std::size_t k = 1; k <= m_menisci.size(); ++k)
        for (const char* q : {"r_", "z_"})
            names.push_back(q + std::to_string(k) + "_" + m_u.l);
    slosh::mesh::TextStream t;
    t << csv_header(names);
    for (std::size_t i = 0; i < m_menisci.front().points.size(); ++i) {
        for (std::size_t k = 0; k < m_menisci.size(); ++k) {
            const auto& pt = m_menisci[k].points.at(i);
            t << (k ? "," : "") << fixed(pt.r / m_u.L, "%.10g") << ','
              << fixed(pt.z / m_u.L, "%.10g");
        }
        t << "\n";
    }
    spit(m_stage / "data" / "meniscus.csv", t.str());
}

// "1 g0, Bo = 336": a meniscus's acceleration and Bond number.
static std::string meniscus_label(double a, double bond) {
    return (a > 0 ? g(a / standard_gravity, 3) + " g0" : std::string("zero gravity")) +
           ", Bo = " + g(bond, 3);
}

void Report::plot_meniscus_figure() {
    if (m_menisci.empty())
        return;
    const std::string file = "meniscus.csv", data = gnuplot_string("data/" + file);
    std::string curves, legend;
    const double a = m_bond_results.front().surface_radius;
    for (std::size_t k = 0; k < m_menisci.size(); ++k) {
        const std::string n = std::to_string(k + 1);
        const std::string label = meniscus_label(
            m_meniscus_accelerations[k],
            bond_number(m_tank.density, m_meniscus_accelerations[k], a, m_tank.surface_tension));
        curves += (k ? ", " : "") + data + " using " + csv_ref(file, "r_" + n + "_" + m_u.l) + ":" +
                  csv_ref(file, "z_" + n + "_" + m_u.l) + " with lines ls " + n + " title " +
                  gnuplot_string(label);
        legend += (k ? "; " : "") + label;
    }
    plot("meniscus",
         "The static meniscus (Young-Laplace at the liquid's volume and the case's contact angle " +
             g(m_tank.contact_angle * 180 / M_PI) +
             " deg) at the representative fill h = " + quantity(m_rep / m_u.L, m_u.l, 6) +
             " (the flat surface of the same volume), from the axis to the contact point on the "
             "wall, at " +
             legend + " (data/meniscus.csv, columns r_k, z_k in this order).",
         six_styles() + "set xlabel " + gnuplot_string("r [" + m_u.l + "]") + "\nset ylabel " +
             gnuplot_string("z [" + m_u.l + "]") +
             "\nset offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\nplot " + curves,
         static_cast<int>(m_menisci.size()));
}

void Report::plot_bond_figure() {
    if (!has_low_gravity())
        return;
    const std::string file = "bond_sweep.csv";
    const std::string data = gnuplot_string("data/" + file);
    const std::string bo = csv_ref(file, bond_number_key);
    plot("bond_sweep",
         "Frequency factor lambda = omega sqrt(a / a_x) of the first lateral capillary-gravity "
         "mode against the Bond number Bo = rho a_x a^2 / sigma (markers: the accelerations of "
         "data/bond_sweep.csv, 1 g0 to 1e-6 g0), and the flat surface's lambda, the same at "
         "every acceleration (line), at the fill h = " +
             quantity(m_rep / m_u.L, m_u.l, 6) + ".",
         six_styles() + "set xlabel " + gnuplot_string("Bond number Bo [-]") + "\nset ylabel " +
             gnuplot_string("frequency factor lambda [-]") +
             "\nset logscale x\nset format x '%.0te%T'\nset logscale y\nset format y "
             "'%.0te%T'\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot " +
             data + " using " + bo + ":" + csv_ref(file, "capillary_lambda") +
             " with linespoints ls 1 pt 7 title " + gnuplot_string("capillary-gravity (FEM)") +
             ", " + data + " using " + bo + ":" + csv_ref(file, "lambda_1") +
             " with lines ls 2 title " + gnuplot_string("flat surface (FEM)"),
         2);
}

void Report::write_low_gravity(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    if (!has_low_gravity())
        return;
    heading(h, md, "low_gravity");
    const std::string intro =
        "The representative fill h = " + quantity(m_rep / m_u.L, m_u.l, 6) +
        " solved at axial accelerations from 1 g0 down to 1e-6 g0, a decade apart (the columns "
        "of slosh sweep --accel, in data/bond_sweep.csv): the first lateral capillary-gravity "
        "mode with the case's surface tension " +
        quantity(m_u.imperial ? m_tank.surface_tension / lbf_per_in : m_tank.surface_tension,
                 m_u.imperial ? "lbf/in" : "N/m", 6) +
        ", beside the flat-surface model at the same acceleration. As Bo grows the capillary "
        "value tends to the flat one (their squares differ by the capillary stiffness, a "
        "share of order 1/Bo); below Bo of about 10 capillarity restores more than the weight.";
    h << "<p>" << escape(intro) << "</p>\n";
    md << intro << "\n\n";
    figure(h, md, "bond_sweep");
    const std::string head[] = {"a_x [g0]",
                                "Bo [-]",
                                "lambda, capillary [-]",
                                "lambda, flat [-]",
                                "omega, capillary [rad/s]",
                                "omega, flat [rad/s]",
                                "slosh mass, capillary [" + m_u.m + "]",
                                "slosh depth, capillary [" + m_u.l + "]"};
    h << "<table id='low_gravity'><thead><tr>";
    md << "|";
    for (const auto& c : head)
        h << "<th>" << escape(c) << "</th>", md << " " << c << " |";
    h << "</tr></thead>\n";
    md << "\n|";
    for (std::size_t k = 0; k < std::size(head); ++k)
        md << " --- |";
    md << "\n";
    std::vector<const FillResult*> rows;
    for (const auto& r : m_bond_results)
        rows.push_back(&r);
    for (const auto& r : m_zero_gravity)
        rows.push_back(&r);
    for (const FillResult* r : rows) {
        const CapillaryModeRow& c = r->capillary.at(first_lateral(*r));
        const bool weight = r->axial_acceleration > 0;
        const double factor = weight ? std::sqrt(r->surface_radius / r->axial_acceleration) : 0;
        const std::string cells[] = {g(r->axial_acceleration / standard_gravity),
                                     g(bond_number(m_tank.density, r->axial_acceleration,
                                                   r->surface_radius, m_tank.surface_tension)),
                                     weight ? g(c.omega * factor) : std::string("-"),
                                     g(lambda_of(*r, 1, 1).value),
                                     g(c.omega),
                                     g(c.omega_flat),
                                     g(c.slosh_mass / m_u.M),
                                     g(c.slosh_depth / m_u.L)};
        h << "<tr>";
        md << "|";
        for (const auto& v : cells)
            h << "<td>" << v << "</td>", md << " " << v << " |";
        h << "</tr>\n";
        md << "\n";
    }
    h << "</table>\n";
    md << "\n";
    const std::string zero =
        m_zero_gravity.empty()
            ? "Zero gravity is not solved for this case: its damping (a viscosity or baffles) "
              "needs an acceleration."
            : "The last row is zero gravity (a_x = 0, Bo = 0; a log axis has no zero, so it is "
              "in this table and data/zero_gravity.csv, not in the figure): " +
                  zero_gravity_note(m_zero_gravity) + ".";
    h << "<p>" << escape(zero) << "</p>\n";
    md << zero << "\n\n";
    const std::string shape =
        m_flat_meniscus
            ? "At this fill the case's contact angle is the angle at which the flat surface meets "
              "the wall, so the static meniscus is the flat surface at every Bond number (no "
              "figure of it)."
            : "The static meniscus at this fill, solved on the tank's wall at the liquid's volume "
              "(docs/theory.md, \"The static meniscus\"): as Bo falls the wall layer of the "
              "capillary length l_c = sqrt(sigma / (rho a_x)) widens into the curved surface "
              "the contact angle sets, a spherical cap at zero gravity; the capillary-gravity "
              "modes above are solved under it.";
    h << "<p>" << escape(shape) << "</p>\n";
    md << shape << "\n\n";
    if (!m_menisci.empty())
        figure(h, md, "meniscus");
}

} // namespace slosh::verify::report_sections
