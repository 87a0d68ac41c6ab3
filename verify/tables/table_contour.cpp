#include "mesh/text_stream.hpp"
#include "verify/tables/table_contour.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {
std::string num(double v) {
    slosh::mesh::TextStream os;
    os.precision(8);
    os << v;
    return os.str();
}
} // namespace

TableContour contour_from_table(const CsvTable& t, const TableColumns& c) {
    const std::size_t iz = t.column(c.z), ir = t.column(c.r);
    const bool with_volume = !c.volume.empty();
    const std::size_t iv = with_volume ? t.column(c.volume) : 0;
    std::size_t istatus = t.header.size(), inote = t.header.size();
    for (std::size_t k = 0; k < t.header.size(); ++k) {
        if (t.header[k] == "status") istatus = k;
        if (t.header[k] == "note") inote = k;
    }
    TableContour out;
    // Proposed corrections for this table: row -> the full list of fields "a | b | ...".
    std::map<int, std::pair<std::vector<std::string>, std::string>> fixes;
    if (!c.corrections.empty()) {
        const CsvTable k = read_csv(c.corrections);
        const std::string stem = std::filesystem::path(t.path).stem().string();
        const std::size_t kt = k.column("table"), kr = k.column("row"), kp = k.column("proposed"),
                          ke = k.column("evidence");
        for (std::size_t j = 0; j < k.rows.size(); ++j) {
            const auto& f = k.rows[j];
            if (f[kt] != stem) continue;
            const double row = k.number(j, kr);
            if (row < 1 || row != std::floor(row) || row > static_cast<double>(t.rows.size()))
                throw InputError(k.path + ":" + std::to_string(k.lines[j]) + ": column 'row': '" +
                                 f[kr] + "' is not a row number of " + t.path + " (1.." +
                                 std::to_string(t.rows.size()) + ")");
            std::vector<std::string> fields;
            std::string cur;
            for (std::size_t q = 0; q <= f[kp].size(); ++q) {
                if (q == f[kp].size() || f[kp][q] == '|') {
                    const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
                    fields.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
                    cur.clear();
                } else cur += f[kp][q];
            }
            fixes[static_cast<int>(row)] = {fields, f[ke]};
        }
    }
    struct Row {
        int row, line;
        double z, r, v;
    };
    std::vector<Row> rows;
    // The data columns are those between "source_line" and "status" in the transcription.
    std::size_t first_data = 0;
    for (std::size_t k = 0; k < t.header.size(); ++k)
        if (t.header[k] == "source_line") first_data = k + 1;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        auto f = t.rows[i];
        const int row = static_cast<int>(i) + 1;
        if (auto fx = fixes.find(row); fx != fixes.end() && istatus < f.size() && first_data > 0 &&
                                       first_data + fx->second.first.size() <= istatus) {
            for (std::size_t q = 0; q < fx->second.first.size(); ++q) f[first_data + q] = fx->second.first[q];
            f[istatus] = "ok";
            out.corrected.push_back({row, t.lines[i], fx->second.second});
        }
        auto exclude = [&](const std::string& why) { out.excluded.push_back({row, t.lines[i], why}); };
        if (istatus < f.size() && f[istatus] != "ok") {
            exclude("transcription status '" + f[istatus] + "'" +
                    (inote < f.size() && !f[inote].empty() ? ": " + f[inote] : ""));
            continue;
        }
        double z = 0, r = 0, v = 0;
        std::string why;
        bool readable = true;
        for (const auto& [col, value] : {std::pair{iz, &z}, std::pair{ir, &r}, std::pair{iv, &v}}) {
            if (col == iv && !with_volume)
                continue;
            const NumberStatus st = read_number(f[col], *value);
            if (st != NumberStatus::ok) {
                why = "column '" + t.header[col] + "': '" + f[col] + "' " + describe(st);
                readable = false;
                break;
            }
        }
        if (!readable) {
            exclude(why);
            continue;
        }
        if (!(r > 0)) {
            exclude("radius " + num(r) + " is not positive");
            continue;
        }
        if (!rows.empty() && !(z > rows.back().z)) {
            exclude("height " + num(z) + " not above the previous kept row (" + num(rows.back().z) + ")");
            continue;
        }
        if (with_volume && !rows.empty() && !(v > rows.back().v)) {
            exclude("volume " + num(v) + " not above the previous kept row (" + num(rows.back().v) + ")");
            continue;
        }
        rows.push_back({row, t.lines[i], z, r, v});
    }
    // Radius jumps: leave-one-out against the neighbours on both sides.
    const double jump = radius_jump_tolerance / c.length_unit;
    std::vector<Row> kept;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        auto line_at = [&](std::size_t a, std::size_t b, double z) {
            return rows[a].r + (rows[b].r - rows[a].r) * (z - rows[a].z) / (rows[b].z - rows[a].z);
        };
        bool is_jump = false;
        if (i >= 1 && i + 1 < rows.size()) {
            const double zi = rows[i].z, ri = rows[i].r;
            const bool off_mid = std::abs(ri - line_at(i - 1, i + 1, zi)) > jump;
            const bool off_left = i < 2 || std::abs(ri - line_at(i - 2, i - 1, zi)) > jump;
            const bool off_right = i + 2 >= rows.size() || std::abs(ri - line_at(i + 1, i + 2, zi)) > jump;
            is_jump = off_mid && off_left && off_right;
        }
        if (is_jump) {
            out.excluded.push_back({rows[i].row, rows[i].line,
                                    "radius " + num(rows[i].r) + " jumps away from its neighbours"});
            continue;
        }
        kept.push_back(rows[i]);
    }
    if (kept.size() < 2) throw InputError(t.path + ": fewer than two usable rows for a contour");
    for (std::size_t i = 1; i < kept.size(); ++i)
        if (kept[i].row - kept[i - 1].row > 1)
            out.gaps.push_back("rows " + std::to_string(kept[i - 1].row + 1) + "-" + std::to_string(kept[i].row - 1) +
                               " left out: the wall from " + num(kept[i - 1].z) + " to " + num(kept[i].z) +
                               " (table units) is interpolated across them");
    for (const auto& k : kept) {
        out.z.push_back(k.z * c.length_unit);
        out.r.push_back(k.r * c.length_unit);
        if (with_volume) out.volume.push_back(k.v * c.volume_unit);
    }
    out.wall = std::make_shared<mesh::TabulatedCurve>(out.z, out.r);
    if (with_volume) {
        // Volume increments against int pi r(z)^2 dz of the interpolated wall (Gauss, 8 points).
        constexpr double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
        constexpr double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
        const mesh::TabulatedCurve& wall = static_cast<const mesh::TabulatedCurve&>(*out.wall);
        const double z0 = out.z.front(), z1 = out.z.back();
        for (std::size_t i = 1; i < kept.size(); ++i) {
            const double a = out.z[i - 1], b = out.z[i];
            double dv = 0;
            for (int q = 0; q < 4; ++q)
                for (double sg : {-1.0, 1.0}) {
                    const double zz = 0.5 * (a + b) + 0.5 * (b - a) * sg * gx[q];
                    const double rr = wall.point((zz - z0) / (z1 - z0)).r;
                    dv += 0.5 * (b - a) * gw[q] * M_PI * rr * rr;
                }
            const double dt = out.volume[i] - out.volume[i - 1];
            if (std::abs(dt - dv) > volume_relative_tolerance * dt && std::abs(dt - dv) > volume_absolute_tolerance)
                out.volume_mismatch.push_back(
                    {kept[i].row, kept[i].line,
                     "volume increment " + num(dt / c.volume_unit) + " " + c.volume_unit_name +
                         " differs from the contour's " + num(dv / c.volume_unit) + " " + c.volume_unit_name +
                         " (" + num(100 * (dt - dv) / dv) + " %)"});
        }
    }
    return out;
}

} // namespace slosh::verify
