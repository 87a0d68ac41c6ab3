#include "verify/analysis/row_assessment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verify/cases/unit_system.hpp"

namespace slosh::verify {

namespace {
constexpr double degrees = 180.0 / M_PI;

// Turn of the tabulated wall at kept row i (degrees), between the intervals below and above.
double turn_at(const TableContour& w, std::size_t i) {
    if (i == 0 || i + 1 >= w.z.size())
        return 0;
    const double below = std::atan((w.r[i] - w.r[i - 1]) / (w.z[i] - w.z[i - 1]));
    const double above = std::atan((w.r[i + 1] - w.r[i]) / (w.z[i + 1] - w.z[i]));
    return (above - below) * degrees;
}

std::string describe_turn(const TableContour& w, std::size_t i, double length_unit,
                          const std::string& unit) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "the tabulated wall turns by %.1f degrees at %.4g %s (slopes dr/dz %.3g and %.3g "
                  "%s/%s of the "
                  "intervals below and above): the contact-line slope, which sets the first mode "
                  "there, is the "
                  "interpolation's, not the table's",
                  std::abs(turn_at(w, i)), w.z[i] / length_unit, unit.c_str(),
                  (w.r[i] - w.r[i - 1]) / (w.z[i] - w.z[i - 1]),
                  (w.r[i + 1] - w.r[i]) / (w.z[i + 1] - w.z[i]), unit.c_str(), unit.c_str());
    return b;
}
} // namespace

std::vector<RowAssessment> assess_rows(const TankCase& tank, const TankRegions& regions,
                                       const std::vector<ComparisonRow>& rows) {
    std::vector<RowAssessment> out;
    const TableContour* wall = tank.table_walls.empty() ? nullptr : &tank.table_walls.front();
    for (const auto& r : rows) {
        RowAssessment a;
        a.region = regions.at(r.h);
        a.volume_differs = std::abs(r.table_row.volume - r.volume) > r.table_row.volume_tolerance;
        if (wall && wall->z.size() >= 3) {
            // The rows whose turn shapes the wall at h: the row at h, or both ends of its interval.
            const auto it = std::lower_bound(wall->z.begin(), wall->z.end(), r.h);
            const std::size_t k = static_cast<std::size_t>(it - wall->z.begin());
            constexpr double same_height = 1e-9;
            const bool on_row = k < wall->z.size() &&
                                std::abs(wall->z[k] - r.h) <= same_height * std::max(1.0, r.h);
            std::vector<std::size_t> near;
            if (on_row)
                near = {k};
            else if (k > 0 && k < wall->z.size())
                near = {k - 1, k};
            for (std::size_t i : near)
                if (std::abs(turn_at(*wall, i)) > wall_turn_limit_deg) {
                    // In the report's length unit (its --units), as every height it prints.
                    const DisplayUnit L = unit_system("", tank, "--units").length;
                    a.geometry_artefact = describe_turn(*wall, i, L.si, L.symbol);
                    break;
                }
        }
        out.push_back(a);
    }
    return out;
}

} // namespace slosh::verify
