#include "verify/report/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "verify/tables/csv_table.hpp"
#include "verify/legacy/equivalent_cylinder.hpp"

namespace slosh::verify {

namespace {

constexpr double in = 0.0254, ft3 = 0.028316846592, slug = 14.593902937206364, lb_per_ft3 = 16.018463373960138;

// The published table, interpolated linearly in surface height over its readable rows.
class PublishedTable {
public:
    explicit PublishedTable(const std::string& path) {
        const CsvTable t = read_csv(path);
        const std::size_t ih = t.column("surface_height_in"), im = t.column("slosh_mass_slug"),
                          ix = t.column("slosh_xcg_from_surface_in"), il = t.column("lambda_fcs"),
                          ig = t.column("lambda_gnc"), is = t.column("status");
        // Rows check-table reports as unreadable are left out here too.
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            if (t.rows[i][is] != "ok")
                continue;
            double h = 0, mass = 0, xcg = 0, fcs = 0, gnc = 0;
            std::string why;
            if (!t.number(i, ih, h, why) || !t.number(i, im, mass, why) ||
                !t.number(i, ix, xcg, why) || !t.number(i, il, fcs, why) ||
                !t.number(i, ig, gnc, why))
                continue;
            h *= in;
            if (!m_h.empty() && !(h > m_h.back())) continue;
            m_h.push_back(h);
            m_mass.push_back(mass * slug);
            m_xcg.push_back(xcg * in);
            m_fcs.push_back(fcs);
            m_gnc.push_back(gnc);
        }
    }
    Triple at(double h, double* gnc) const {
        if (m_h.size() < 2 || h < m_h.front() || h > m_h.back()) return {};
        const auto it = std::upper_bound(m_h.begin(), m_h.end(), h);
        const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(it - m_h.begin()), m_h.size() - 1);
        const std::size_t a = k - 1;
        const double s = (h - m_h[a]) / (m_h[k] - m_h[a]);
        auto lerp = [&](const std::vector<double>& v) { return v[a] + s * (v[k] - v[a]); };
        *gnc = lerp(m_gnc);
        return {lerp(m_fcs), lerp(m_mass), lerp(m_xcg)};
    }

private:
    std::vector<double> m_h, m_mass, m_xcg, m_fcs, m_gnc;
};

} // namespace

double percent(double legacy, double fem) { return 100.0 * (legacy - fem) / fem; }

std::string short_number(double v, int digits) {
    if (!std::isfinite(v)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string exceedance_ranges(const std::vector<ComparisonRow>& rows,
                              const std::function<double(const ComparisonRow&)>& diff, double threshold, double L,
                              const std::string& lu) {
    std::string out;
    std::size_t i = 0;
    while (i < rows.size()) {
        if (!(std::abs(diff(rows[i])) > threshold)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < rows.size() && std::abs(diff(rows[j + 1])) > threshold) ++j;
        if (!out.empty()) out += ", ";
        out += short_number(rows[i].h / L, 5);
        if (j > i) {
            out += '-';
            out += short_number(rows[j].h / L, 5);
        }
        out += ' ';
        out += lu;
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}


std::vector<ComparisonRow> compare_fills(const TankCase& tank, const std::vector<FillResult>& results) {
    std::unique_ptr<PublishedTable> table;
    if (!tank.table.empty())
        table = std::make_unique<PublishedTable>(
            (std::filesystem::path(tank.path).parent_path() / tank.table).lexically_normal().string());
    std::vector<ComparisonRow> rows;
    for (const auto& r : results) {
        ComparisonRow w{};
        w.h = r.fill_height;
        w.volume = r.volume;
        w.radius = r.surface_radius;
        const auto& m1 = r.analog.modes.at(0);
        w.fem = {std::sqrt(m1.kappa * w.radius), m1.mass, m1.depth};
        w.fem_error = {0.5 * std::sqrt(w.radius / m1.kappa) * r.kappa.at(0).error, r.slosh_mass.at(0).error,
                       r.slosh_depth.at(0).error};
        const auto ec = equivalent_cylinder(w.volume / ft3, w.radius / in, tank.density / lb_per_ft3);
        w.cylinder = {ec.lambda, ec.slosh_mass * slug, ec.xcg * in};
        if (table) w.table = table->at(w.h, &w.table_gnc);
        if (!r.bessel.empty()) w.ritz = {std::sqrt(r.bessel[0].kappa * w.radius), r.bessel[0].mass, r.bessel[0].depth};
        rows.push_back(w);
    }
    return rows;
}

} // namespace slosh::verify
