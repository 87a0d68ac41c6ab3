// The geometry band of section 4: how far the table's own thinning tolerances and the choice of
// wall interpolation move the FEM values, beside their discretisation error.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "fem/slosh_problem.hpp"
#include "mesh/curve.hpp"
#include "verify/cases/units.hpp"
#include "verify/tables/column_names.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

void Report::geometry_band() {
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
                throw fem::NumericalError("report: geometry band at h = " + g(jobs[i].h / m_u.L) +
                                          " " + m_u.l + ": " + e.what());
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
        c << g(r.h / m_u.L, 10) << "," << (r.table_row.row ? std::to_string(r.table_row.row) : "");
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

void Report::band_table(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    if (m_band.empty() && m_tank.table_walls.empty())
        return; // the band is the uncertainty of a tabulated wall: none here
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
        // Each value with the digits of its discretisation error, the geometry's changes as error
        // bars (verify/output/number_text).
        const ValueWithError lam = value_with_error(r.fem.lambda, r.fem_error.lambda),
                             mass = value_with_error(r.fem.mass / m_u.M, r.fem_error.mass / m_u.M),
                             xcg = value_with_error(r.fem.xcg / m_u.L, r.fem_error.xcg / m_u.L);
        const std::string cells[] = {g(r.h / m_u.L),
                                     region_name(m_assess[b.row].region),
                                     lam.value,
                                     lam.error,
                                     error_text(b.radius.lambda),
                                     error_text(b.height.lambda),
                                     error_text(b.interpolation.lambda),
                                     error_text(100 * t.lambda / r.fem.lambda),
                                     mass.value,
                                     mass.error,
                                     error_text(100 * t.mass / r.fem.mass),
                                     xcg.value,
                                     xcg.error,
                                     error_text(100 * t.xcg / r.fem.xcg)};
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

} // namespace slosh::verify::report_sections
