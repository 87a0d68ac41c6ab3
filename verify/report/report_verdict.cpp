// Section 1 of the report: the verdict on the table under review, the legacy methods against the
// FEM, and the assumptions and limits of the comparison. Written once, in HTML; the Markdown twin
// is derived from it.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "verify/cases/units.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

// Fill ranges (merged over consecutive rows where `keep` holds), each with its regions.
std::string Report::ranges_with_regions(const std::function<bool(std::size_t)>& keep) const {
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
               (j > i ? "-" + g(m_rows[j].h / m_u.L, 5) : "") + " " + m_u.l + " (" + joined + ")";
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}

std::string Report::verdict() const {
    slosh::mesh::TextStream s;
    const std::string L = m_u.l, M = m_u.m;
    if (!has_table_values())
        return {}; // no table, no findings on one (the summary says so)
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
          << " of NSTS 08209 section 3.3.1.2: slosh check-table recomputes " << m_findings.checked
          << " of its " << m_findings.rows << " rows from their own volume and radius, and " << off
          << (off == 1 ? " of them differs" : " of them differ")
          << " from that model by more than the table's "
          << "tolerances (" << m_sec.ref("validation") << "). "
          << "The FEM solves the potential-flow problem that model approximates by a cylinder "
             "on the tank's own contour, the "
             "wall read from the table's radius column. Differences below are table minus FEM, "
             "in % of the FEM value; a row <b>holds</b> where |table - FEM| is "
             "within the table's tolerance (lambda "
          << g(m_tol.lambda) << ", slosh mass " << g(mass_tolerance()) << " " << M << ", slosh XCG "
          << g(xcg_tolerance()) << " " << L << ") plus the FEM's discretisation error.</p>\n";
    }
    // Rows set aside from the headline numbers, and rows where the tank differs.
    auto flagged = [&](std::size_t k) { return m_assess[k].flagged(); };
    const std::string vol =
        ranges_with_regions([&](std::size_t k) { return m_assess[k].volume_differs; });
    const std::string geo =
        ranges_with_regions([&](std::size_t k) { return !m_assess[k].geometry_artefact.empty(); });
    s << "<p><b>Rows set aside</b> (shown in " << m_sec.ref("values")
      << ", left out of the statements below): "
         "geometry artefacts at "
      << geo;
    for (std::size_t k = 0; k < m_rows.size(); ++k)
        if (!m_assess[k].geometry_artefact.empty()) {
            s << ": " << escape(m_assess[k].geometry_artefact);
            break;
        }
    s << ".</p>\n<p><b>Where the tank differs</b> (marked V in " << m_sec.ref("values")
      << "): " << volume_finding(vol) << "</p>\n";
    s << "<ul>\n";
    const double g0 = m_u.g0;
    const std::string &force = m_u.force, &moment = m_u.moment;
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
        constexpr double within_percent = 1.0; // the threshold the legacy-method summary also uses
        s << "<li><b>" << escape(c.label) << "</b>: the table is " << sense << " by up to "
          << g(std::abs(worst), 3) << " % in the " << region_name(m_assess[at].region) << " ("
          << (c.unit.empty() ? "lambda " : "") << table_value(c, c.table(m_rows[at]) / c.scale)
          << " against "
          << escape(value_pm_error(c.fem(m_rows[at]) / c.scale, c.error(m_rows[at]) / c.scale))
          << (c.unit.empty() ? "" : " " + c.unit) << " at h = " << g(m_rows[at].h / m_u.L) << " "
          << L << ", row " << m_rows[at].table_row.row << ", source line "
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
                 return !flagged(k) &&
                        std::abs(percent(c.table(m_rows[k]), c.fem(m_rows[k]))) <= within_percent;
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
                  << table_value(c, std::abs(worst_m) / m_u.M) << " " << M
                  << (worst_m < 0 ? " short" : " over") << " at " << g(m_rows[at_m].h / m_u.L)
                  << " " << L << ", a slosh force "
                  << quantity(std::abs(worst_m) / m_u.M * g0, force)
                  << (worst_m < 0 ? " too small" : " too large")
                  << " per g of lateral acceleration.";
            else
                s << " Consequence: with the slosh mass, the table's m_1 d_1 is "
                  << quantity(std::abs(worst_md) / (m_u.M * arm), m_u.imperial ? "slug in" : "kg m")
                  << (worst_md < 0 ? " short" : " over") << " (" << g(md_pct, 3) << " %, at "
                  << g(m_rows[at_md].h / m_u.L) << " " << L
                  << "): the slosh force's moment about the free surface is off by "
                  << quantity(std::abs(worst_md) / (m_u.M * arm) * g0, moment)
                  << " per g of lateral acceleration.";
        }
        s << "</li>\n";
    }
    s << "</ul>\n<p><b>What the error bars cover.</b> The FEM values carry their "
         "discretisation error only, at most "
      << g(100 * max_relative_error(), 2) << " % of lambda here (" << m_sec.ref("convergence")
      << "). " << escape(hierarchy_estimate_sentence()) << " ";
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
          << g(xcg, 2) << " % at the " << m_band.size() << " fills of the geometry band ("
          << m_sec.ref("sweeps") << "; rows set aside excluded).";
    } else {
        s << "Geometry band " << escape(m_band_note) << ".";
    }
    s << "</p>\n";
    return s.str();
}

double Report::max_relative_error() const {
    double worst = 0;
    for (const auto& r : m_rows)
        worst = std::max(worst, r.fem_error.lambda / r.fem.lambda);
    return worst;
}

// The volume finding: where the table's liquid and the meshed liquid differ, by how much, and
// what the table says about it.
std::string Report::volume_finding(const std::string& where) const {
    if (where == "none")
        return "nowhere: the table's liquid volume and the meshed volume agree within the "
               "volume its tolerances allow.";
    double worst_rel = 0, worst_abs = 0, at_rel = 0, at_abs = 0;
    for (const auto& r : m_rows) {
        const double d = r.table_row.volume - r.volume, p = percent(r.table_row.volume, r.volume);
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
                             count_of(m_findings.count("volume-contour"), "volume increment",
                                      "volume increments") +
                             " beyond 2 % and " + g(cubic_foot_m3 / m_u.V) + " " + m_u.v + ", " +
                             m_sec.ref("validation") + ")"
                       : std::string())
      << ". The table gives no reason; its only stated adjustment is the feedline volume "
         "subtracted below the adjustment "
         "station (NSTS 08209 section 3.3.1.2). "
      << "The slosh values compared at these rows belong in part to a different tank.";
    return s.str();
}

std::string Report::conclusions() const {
    slosh::mesh::TextStream s;
    const std::string L = m_u.l;
    double worst_fem = 0;
    for (const auto& r : m_rows)
        worst_fem = std::max(worst_fem, r.fem_error.lambda / r.fem.lambda);
    s << "<li>The FEM frequency factor of the first lateral mode carries an estimated "
         "discretisation error of at most "
      << g(100 * worst_fem, 2) << " % over the " << m_rows.size()
      << " fills (element-order hierarchy; the m = 1 mode's own error).</li>\n";
    const bool any_set_aside = std::any_of(m_assess.begin(), m_assess.end(),
                                           [](const RowAssessment& a) { return a.flagged(); });
    const char* qn[] = {"lambda", "slosh mass", "slosh XCG"};
    auto get = [](const Triple& t, int q) { return q == 0 ? t.lambda : q == 1 ? t.mass : t.xcg; };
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
            s << "<li>" << mn << ", " << qn[q] << ": largest difference " << g(worst, 3) << " %"
              << (any_set_aside ? " outside the rows set aside" : "")
              << " (at h = " << g(at / m_u.L) << " " << L
              << "); beyond 1 %: " << exceedance_ranges(m_rows, diff, 1, m_u.L, L)
              << "; beyond 5 %: " << exceedance_ranges(m_rows, diff, 5, m_u.L, L)
              << "; beyond 10 %: " << exceedance_ranges(m_rows, diff, 10, m_u.L, L) << ".</li>\n";
        }
    }
    if (m_check_done) {
        for (const auto& f : m_findings.findings)
            if (f.kind == "systematic")
                s << "<li>Table validation: " << escape(f.reason) << ".</li>\n";
        s << "<li>Table validation: "
          << count_of(m_findings.count("garbled"), "unreadable or suspect row",
                      "unreadable or suspect rows")
          << ", " << count_of(m_findings.count("out-of-tolerance"), "row", "rows")
          << " out of the table's tolerances, "
          << count_of(m_findings.count("volume-contour"), "volume increment", "volume increments")
          << " inconsistent with the radius column.</li>\n";
    }
    return s.str();
}

// The findings column by column and the legacy methods against the FEM: their own section
// after the sign-off where the case has a table; without one, the legacy methods are the
// summary's whole content (section 1).
void Report::write_verdict(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md) const {
    if (m_sec.has("findings")) {
        heading(h, md, "findings");
        h << verdict();
        md << html_to_markdown(verdict());
    }
    h << "<h3>Legacy methods against the FEM</h3>\n<ul>\n" << conclusions() << "</ul>\n";
    md << "### Legacy methods against the FEM\n\n" << html_items_to_markdown(conclusions()) << "\n";
}

} // namespace slosh::verify::report_sections
