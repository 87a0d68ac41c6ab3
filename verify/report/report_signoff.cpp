// Section 1 of the report: the sign-off table. One row per compared column of the table under
// review (and the damping where the case has a damping table): how many rows hold, the largest
// deviation and what it means for the vehicle, and a finding by the rule the section states; then
// the overall finding and the short list of what the reviewer must look at. The counts are those
// of data/table_rows.csv (data/damping.csv), so that a reader can recompute them.
#include "verify/report/report_document.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

namespace {

// "Consistent except named regions" needs at least this share of all compared rows to hold.
constexpr double except_share = 0.5;
constexpr double percent_per_unit = 100.0;

constexpr const char* consistent = "consistent";
constexpr const char* not_consistent = "not consistent";
constexpr const char* except_prefix = "consistent except ";

const TankRegion all_regions[] = {TankRegion::aft_dome, TankRegion::barrel, TankRegion::ogive,
                                  TankRegion::forward_dome, TankRegion::nose};

std::string joined(const std::vector<std::string>& items, const std::string& last = " and ") {
    std::string s;
    for (std::size_t k = 0; k < items.size(); ++k)
        s += (k == 0 ? "" : k + 1 == items.size() ? last : ", ") + items[k];
    return s;
}

// The rule every finding follows, stated in the report beside the table.
std::string rule_text() {
    return "<b>Finding</b>: <i>consistent</i> when every compared row is within the tolerance "
           "plus the FEM's error; <i>consistent except</i> the named regions when every row "
           "outside them is, every row of at least one region is, and at least half of all "
           "rows are; <i>not consistent</i> otherwise.";
}

} // namespace

// What the largest deviation means for the vehicle, at its row: a frequency shift, a lateral
// slosh force per g, or the moment of the slosh force about the free surface per g.
std::string Report::consequence(const TableColumnSpec& c, const ComparisonRow& r) const {
    const double d = c.table(r) - c.fem(r); // SI
    if (c.key.starts_with("lambda")) {
        // lambda = omega / sqrt(a_x / a), a the surface radius: f = lambda sqrt(a_x / a) / 2 pi.
        const double per_lambda =
            std::sqrt(m_tank.axial_acceleration / r.radius) / (2 * std::numbers::pi);
        return "frequency " + quantity(d * per_lambda, "Hz", 3) + " (FEM " +
               quantity(c.fem(r) * per_lambda, "Hz") + " at " + acceleration_text() + ")";
    }
    if (c.key == "slosh_mass")
        return "slosh force " + quantity(d / m_u.M * m_u.g0, m_u.force) +
               " per g of lateral acceleration";
    return "moment of the slosh force about the surface " +
           quantity(r.fem.mass / m_u.M * d / m_u.L * m_u.g0, m_u.moment) +
           " per g (FEM slosh mass times the depth's deviation)";
}

std::vector<SignoffRow> Report::signoff_rows(const DampingSection& damping) const {
    std::vector<SignoffRow> out;
    for (const auto& c : table_columns()) {
        SignoffRow s;
        s.key = c.key, s.label = c.label, s.unit = c.unit, s.tolerance = c.tolerance;
        s.decimals = table_decimals(c);
        std::map<TankRegion, std::pair<int, int>> by_region; // compared, holding
        std::size_t worst = m_rows.size();
        for (std::size_t k = 0; k < m_rows.size(); ++k) {
            const auto& r = m_rows[k];
            if (!std::isfinite(c.table(r)))
                continue; // no value: an empty field of data/table_rows.csv, not compared
            const double d = (c.table(r) - c.fem(r)) / c.scale;
            const bool holds = passes(c, r);
            ++s.compared;
            s.within += std::abs(d) <= c.tolerance;
            s.within_error += holds;
            auto& reg = by_region[m_assess[k].region];
            ++reg.first, reg.second += holds;
            // The largest deviation leaves out the rows set aside as geometry artefacts (the
            // FEM value there is the interpolation's); the look-at list names them.
            if (!m_assess[k].flagged() &&
                (worst == m_rows.size() || std::abs(d) > std::abs(s.worst)))
                worst = k, s.worst = d;
        }
        if (worst == m_rows.size())
            continue; // no value, or every row set aside: nothing to sign
        const auto& r = m_rows[worst];
        s.worst_percent = percent(c.table(r), c.fem(r));
        s.worst_h = r.h;
        s.worst_region = region_name(m_assess[worst].region);
        s.worst_flag = m_assess[worst].volume_differs ? "flag V" : "";
        s.worst_row = r.table_row.row, s.worst_line = r.table_row.source_line;
        s.consequence = consequence(c, r);
        bool a_region_holds = false;
        for (TankRegion reg : all_regions)
            if (const auto it = by_region.find(reg); it != by_region.end()) {
                if (it->second.second < it->second.first)
                    s.failing_regions.push_back(region_name(reg));
                else
                    a_region_holds = true;
            }
        if (s.within_error == s.compared)
            s.finding = consistent;
        else if (a_region_holds && s.within_error >= except_share * s.compared)
            s.finding = except_prefix + joined(s.failing_regions);
        else
            s.finding = not_consistent;
        out.push_back(std::move(s));
    }
    if (!damping.rows.empty()) {
        SignoffRow s;
        s.key = "damping", s.label = "damping ratio", s.unit = "% of critical";
        s.has_tolerance = false;
        s.compared = static_cast<int>(damping.rows.size());
        const DampingComparison* worst = &damping.rows.front();
        for (const auto& d : damping.rows)
            if (std::abs(d.table_percent - d.slosh_percent) >
                std::abs(worst->table_percent - worst->slosh_percent))
                worst = &d;
        s.worst = worst->table_percent - worst->slosh_percent;
        s.worst_percent = percent(worst->table_percent, worst->slosh_percent);
        s.worst_h = worst->height;
        s.worst_region = region_name(m_regions->at(worst->height));
        // At resonance the response is 1 / (2 zeta) times the static one.
        auto amplification = [](double pct) {
            return prose_number(percent_per_unit / (2 * pct), 3);
        };
        for (const auto& d : damping.rows)
            s.decimals = std::max(s.decimals, published_decimals(d.table_percent));
        s.consequence = "resonant amplification 1/(2 zeta): table factor " +
                        amplification(worst->table_percent) + ", slosh factor " +
                        amplification(worst->slosh_percent);
        s.finding = "not assessed: no tolerance is published, and the baffles are inferred from "
                    "this table";
        out.push_back(std::move(s));
    }
    return out;
}

// The short list of what the reviewer must look at, each with where it is shown.
std::vector<std::string> Report::look_at(const std::vector<SignoffRow>& rows) const {
    std::vector<std::string> items;
    const std::string L = m_u.l;
    // The rows of the largest deviations, one item per row.
    std::map<double, std::vector<std::string>> worst_at;
    std::map<double, const SignoffRow*> first_at;
    for (const auto& s : rows)
        if (s.has_tolerance && s.finding != consistent) {
            worst_at[s.worst_h].push_back(s.label);
            first_at.emplace(s.worst_h, &s);
        }
    for (const auto& [h, labels] : worst_at) {
        const SignoffRow& s = *first_at.at(h);
        items.push_back("The largest deviation of " + escape(joined(labels)) +
                        " is at h = " + g(h / m_u.L) + " " + L + " (" + s.worst_region +
                        (s.worst_row ? ", table row " + std::to_string(s.worst_row) +
                                           ", source line " + std::to_string(s.worst_line)
                                     : std::string()) +
                        (s.worst_flag.empty() ? "" : ", " + s.worst_flag) + "; " +
                        m_sec.ref("values") + ").");
    }
    std::size_t volume = 0, artefact = 0, undecided = 0;
    const auto cols = table_columns();
    for (std::size_t k = 0; k < m_rows.size(); ++k) {
        volume += m_assess[k].volume_differs;
        artefact += m_assess[k].flagged();
        bool fem_too_coarse = false;
        for (const auto& c : cols)
            fem_too_coarse |=
                std::isfinite(c.table(m_rows[k])) && c.error(m_rows[k]) / c.scale > c.tolerance;
        undecided += fem_too_coarse;
    }
    if (volume > 0)
        items.push_back(
            count_of(volume, "row", "rows") +
            " where the table's liquid volume is not the meshed contour's beyond its tolerances "
            "(flag V): " +
            ranges_with_regions([&](std::size_t k) { return m_assess[k].volume_differs; }) +
            "; the slosh values there belong in part to a different tank (" +
            m_sec.ref("findings") + ").");
    if (artefact > 0)
        items.push_back(count_of(artefact, "row", "rows") +
                        " where the tabulated wall turns sharply (flag G, geometry artefacts): " +
                        ranges_with_regions([&](std::size_t k) { return m_assess[k].flagged(); }) +
                        "; the FEM value there is the interpolation's (" + m_sec.ref("findings") +
                        ").");
    if (undecided > 0)
        items.push_back(count_of(undecided, "row", "rows") +
                        " where the FEM's error exceeds a tolerance: there the FEM cannot decide "
                        "(" +
                        m_sec.ref("values") + "; a finer --preset or --tol).");
    if (m_check_done)
        items.push_back(
            "The table against itself (slosh check-table): " +
            std::to_string(m_findings.count("out-of-tolerance")) + " of its " +
            count_of(m_findings.checked, "row", "rows") +
            " beyond its tolerances from the equivalent cylinder, " +
            count_of(m_findings.count("garbled"), "unreadable or suspect row",
                     "unreadable or suspect rows") +
            ", " +
            count_of(m_findings.count("volume-contour"), "volume increment", "volume increments") +
            " inconsistent with its radius column (" + m_sec.ref("validation") + ").");
    if (m_sec.has("damping"))
        items.push_back("Damping: the baffles are inferred from the damping table itself (the "
                        "document gives no baffle geometry), so the comparison checks the table's "
                        "consistency with a baffle model, not the table (" +
                        m_sec.ref("damping") + ").");
    return items;
}

void Report::write_signoff(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md,
                           const DampingSection& damping) const {
    heading(h, md, "signoff", false);
    if (!has_table_values()) {
        const std::string text = "The case names no published table to sign off: this report "
                                 "compares the FEM with the legacy methods (below and in " +
                                 m_sec.ref("sweeps") + ").";
        h << "<p>" << text << "</p>\n";
        md << text << "\n\n";
        return;
    }
    const auto rows = signoff_rows(damping);
    const std::string L = m_u.l;
    h << "<table id='signoff' class='signoff'>\n<thead><tr><th>column (tolerance)</th><th>rows "
         "within tolerance</th><th>within tolerance + FEM error</th><th>largest deviation, "
         "table - FEM</th><th>at</th><th>consequence at that row</th><th>finding</th></tr>"
         "</thead>\n";
    md << "| column (tolerance) | rows within tolerance | within tolerance + FEM error | largest "
          "deviation, table - FEM | at | consequence at that row | finding |\n| --- | --- | --- "
          "| --- | --- | --- | --- |\n";
    for (const auto& s : rows) {
        const std::string tol =
            s.has_tolerance ? g(s.tolerance) + (s.unit.empty() ? "" : " " + s.unit) : "none";
        const std::string of = " of " + count_of(s.compared, "row", "rows");
        const std::string cells[] = {
            escape(s.label) + " (" + escape(tol) + ")",
            s.has_tolerance ? std::to_string(s.within) + of
                            : "no tolerance (" + count_of(s.compared, "row", "rows") + ")",
            s.has_tolerance ? std::to_string(s.within_error) + of : "-",
            // lambda is dimensionless: its number follows its name.
            (s.unit.empty() ? "lambda " + at_decimals(s.worst, s.decimals)
                            : at_decimals(s.worst, s.decimals) + " " + escape(s.unit)) +
                " (" + g(s.worst_percent, 3) + " %)",
            "h = " + g(s.worst_h / m_u.L, 5) + " " + L + ", " + s.worst_region +
                (s.worst_row ? ", row " + std::to_string(s.worst_row) : std::string()) +
                (s.worst_flag.empty() ? "" : " (" + s.worst_flag + ")"),
            escape(s.consequence), "<b>" + escape(s.finding) + "</b>"};
        h << "<tr data-column='" << s.key << "'>";
        md << "|";
        for (const auto& cell : cells) {
            h << "<td>" << cell << "</td>";
            // The Markdown cell: the same text without tags or references.
            std::string plain = html_to_markdown("<p>" + cell + "</p>");
            md << " " << plain.substr(0, plain.find_last_not_of('\n') + 1) << " |";
        }
        h << "</tr>\n";
        md << "\n";
    }
    h << "</table>\n";
    const std::string how =
        "<p class='rule'><b>Counts</b> over the rows of <code>data/table_rows.csv</code> where "
        "the table has a value: <i>within tolerance</i> where |&lt;column&gt;_diff| &lt;= "
        "&lt;column&gt;_tolerance, <i>within tolerance + FEM error</i> where &lt;column&gt;_pass "
        "is pass (|diff| &lt;= tolerance + the FEM's error). The largest deviation is the largest "
        "|table - FEM| in the column's unit outside the rows set aside as geometry artefacts "
        "(flag G); its consequence: for lambda the frequency f = lambda "
        "sqrt(a_x / a) / (2 pi) (a: the surface radius), for the slosh mass the lateral slosh "
        "force, for the slosh XCG the moment of the slosh force about the free surface, both per "
        "g of lateral acceleration." +
        std::string(m_sec.has("damping")
                        ? " Damping: the heights of <code>data/damping.csv</code>, table against "
                          "slosh's baffle damping."
                        : "") +
        " " + rule_text() + "</p>\n";
    h << how;
    md << "\n" << html_to_markdown(how);
    // The overall finding: the columns by finding.
    std::vector<std::string> bad, except, good;
    for (const auto& s : rows)
        if (s.has_tolerance)
            (s.finding == consistent       ? good
             : s.finding == not_consistent ? bad
                                           : except)
                .push_back(s.label + (s.finding == not_consistent || s.finding == consistent
                                          ? ""
                                          : " (" + s.finding + ")"));
    std::string overall;
    if (bad.empty() && except.empty())
        overall = "<b>Consistent</b>: every column agrees with the FEM within the table's own "
                  "tolerance plus the FEM's error at every compared row.";
    else
        overall = std::string(bad.empty() ? "<b>Consistent except named regions</b>"
                                          : "<b>Not consistent</b>") +
                  " with the FEM within the table's own tolerances" +
                  (bad.empty() ? "" : ": not consistent " + escape(joined(bad))) +
                  (except.empty() ? "" : "; " + escape(joined(except, "; "))) +
                  (good.empty() ? "" : "; consistent " + escape(joined(good))) + ".";
    h << "<p class='overall'><b>Overall finding:</b> " << overall << "</p>\n";
    md << "**Overall finding:** " << html_to_markdown("<p>" + overall + "</p>");
    const auto items = look_at(rows);
    if (!items.empty()) {
        h << "<p><b>For the reviewer to look at:</b></p>\n<ol class='look-at'>\n";
        md << "**For the reviewer to look at:**\n\n";
        for (const auto& item : items) {
            h << "<li>" << item << "</li>\n";
            md << html_to_markdown("<li>" + item + "</li>");
        }
        h << "</ol>\n";
        md << "\n";
    }
}

} // namespace slosh::verify::report_sections
