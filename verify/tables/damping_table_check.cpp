#include "mesh/text_stream.hpp"
#include "verify/tables/damping_table_check.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {

// The tables print the damping to 0.01 %: a rise by more than one unit of that digit between
// neighbouring rows is not rounding.
constexpr double rise_threshold_percent = 0.015;
// Miles's ring-baffle decay exponent, exp(-4.6 d/R) (NASA SP-106, chapter 4).
constexpr double miles_decay = 4.6;
constexpr double percent = 100.0;

std::string fmt(double v) {
    slosh::mesh::TextStream os;
    os.precision(6);
    os << v;
    return os.str();
}

toml::table read_meta(const std::string& csv_path) {
    const auto meta_path = std::filesystem::path(csv_path).replace_extension(".meta.toml");
    try {
        return toml::parse_file(meta_path.string());
    } catch (const std::exception& e) {
        throw InputError(meta_path.string() + ": cannot read the table's metadata (" + e.what() +
                         ")");
    }
}

// The slosh table of the same tank, beside the damping table.
std::string paired_radius_table(const std::string& csv_path) {
    namespace fs = std::filesystem;
    const std::string stem = fs::path(csv_path).stem().string();
    const fs::path dir = fs::path(csv_path).parent_path();
    std::string name;
    if (stem.find("lo2") != std::string::npos)
        name = "lwt-lo2-slosh.csv";
    else if (stem.find("slwt-lh2") != std::string::npos)
        name = "slwt-lh2-slosh.csv";
    else if (stem.find("lh2") != std::string::npos)
        name = "lwt-lh2-slosh.csv";
    else
        throw InputError(csv_path +
                         ": cannot tell the tank (LO2 or LH2) from the name: give --radius-table");
    return (dir / name).string();
}

// Radius against height from a slosh table's readable rows of increasing height.
struct RadiusCurve {
    std::vector<double> h, r;
    std::vector<bool> gap_before; // unreadable rows left out between row i - 1 and row i
    // The bracketing heights when z falls in a gap of left-out rows, else nothing.
    std::optional<std::pair<double, double>> gap_at(double z) const {
        if (h.empty() || z <= h.front() || z >= h.back())
            return std::nullopt;
        const std::size_t i =
            static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), z) - h.begin());
        if (!gap_before[i])
            return std::nullopt;
        return std::make_pair(h[i - 1], h[i]);
    }
    double at(double z) const {
        if (h.empty())
            return 0;
        if (z <= h.front())
            return r.front();
        if (z >= h.back())
            return r.back();
        const auto it = std::upper_bound(h.begin(), h.end(), z);
        const std::size_t i = static_cast<std::size_t>(it - h.begin());
        const double t = (z - h[i - 1]) / (h[i] - h[i - 1]);
        return r[i - 1] + t * (r[i] - r[i - 1]);
    }
};

RadiusCurve radius_curve(const std::string& path) {
    const CsvTable t = read_csv(path);
    const std::size_t ih = t.column("surface_height_in"), ir = t.column("surface_radius_in"),
                      is = t.column("status");
    RadiusCurve c;
    bool skipped = false;
    for (const auto& f : t.rows) {
        if (f[is] != "ok") {
            skipped = true;
            continue;
        }
        const double h = std::stod(f[ih]), r = std::stod(f[ir]);
        if (!c.h.empty() && !(h > c.h.back())) {
            skipped = true;
            continue;
        }
        c.h.push_back(h), c.r.push_back(r), c.gap_before.push_back(skipped);
        skipped = false;
    }
    return c;
}

} // namespace

bool is_damping_table(const std::string& csv_path) {
    // By its columns: the CSV's own errors come first, before any metadata is read.
    const CsvTable t = read_csv(csv_path);
    return std::find(t.header.begin(), t.header.end(), "damping_percent") != t.header.end();
}

double DampingTableCheck::damping_ratio_at(double h) const {
    if (height_in.empty())
        throw std::logic_error("damping table has no readable rows");
    if (h <= height_in.front())
        return damping_percent.front() / percent;
    if (h >= height_in.back())
        return damping_percent.back() / percent;
    const auto it = std::upper_bound(height_in.begin(), height_in.end(), h);
    const std::size_t i = static_cast<std::size_t>(it - height_in.begin());
    const double t = (h - height_in[i - 1]) / (height_in[i] - height_in[i - 1]);
    return (damping_percent[i - 1] + t * (damping_percent[i] - damping_percent[i - 1])) / percent;
}

DampingTableCheck check_damping_table(const std::string& csv_path,
                                      const std::string& radius_table) {
    const CsvTable t = read_csv(csv_path);
    const toml::table meta = read_meta(csv_path);
    DampingTableCheck out;
    out.table = csv_path;
    out.title = meta["title"].value_or(std::string{});
    out.radius_table = radius_table.empty() ? paired_radius_table(csv_path) : radius_table;
    const RadiusCurve radius = radius_curve(out.radius_table);

    const std::size_t ih = t.column("tank_height_in"), id = t.column("damping_percent"),
                      is = t.column("status"), in = t.column("note");
    std::vector<int> rows, lines;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const auto& f = t.rows[i];
        const int row = static_cast<int>(i) + 1;
        ++out.rows;
        if (f[is] != "ok") {
            out.findings.push_back(
                {"garbled", row, t.lines[i], "", 0, 0, 0, 0,
                 "transcription status '" + f[is] + "'" + (f[in].empty() ? "" : ": " + f[in])});
            continue;
        }
        const double h = std::stod(f[ih]), d = std::stod(f[id]);
        if (!out.height_in.empty() && !(h > out.height_in.back())) {
            out.findings.push_back({"non-monotone", row, t.lines[i], "tank_height_in", h, 0, 0, 0,
                                    "not above the previous readable row (height " +
                                        fmt(out.height_in.back()) + " in)"});
            continue;
        }
        if (!(d >= 0) || d > percent) {
            out.findings.push_back({"garbled", row, t.lines[i], "damping_percent", d, 0, 0, 0,
                                    "damping " + fmt(d) + " % is not in 0..100 %"});
            continue;
        }
        out.height_in.push_back(h);
        out.damping_percent.push_back(d);
        rows.push_back(row);
        lines.push_back(t.lines[i]);
    }
    out.kept = static_cast<int>(out.height_in.size());
    if (out.kept == 0)
        return out;
    out.floor_percent = *std::min_element(out.damping_percent.begin(), out.damping_percent.end());

    // Rises: the surface has passed a baffle between the two rows.
    std::vector<std::size_t> starts;
    for (std::size_t i = 1; i < out.height_in.size(); ++i) {
        if (out.damping_percent[i] - out.damping_percent[i - 1] <= rise_threshold_percent)
            continue;
        InferredBaffle b;
        b.below_in = out.height_in[i - 1], b.above_in = out.height_in[i];
        b.height_in = 0.5 * (b.below_in + b.above_in);
        b.radius_in = radius.at(b.height_in);
        b.row = rows[i], b.line = lines[i];
        std::string gap;
        if (const auto g = radius.gap_at(b.height_in)) {
            b.radius_gap = true;
            gap = "; the radius is interpolated across unreadable rows of the slosh table (" +
                  fmt(g->first) + " .. " + fmt(g->second) + " in) and is uncertain";
        }
        out.baffles.push_back(b);
        starts.push_back(i);
        out.findings.push_back(
            {"baffle", rows[i], lines[i], "damping_percent", out.damping_percent[i],
             out.damping_percent[i - 1], out.damping_percent[i] - out.damping_percent[i - 1],
             rise_threshold_percent,
             "damping rises from " + fmt(out.damping_percent[i - 1]) + " % at " + fmt(b.below_in) +
                 " in to " + fmt(out.damping_percent[i]) + " % at " + fmt(b.above_in) +
                 " in: a baffle at about " + fmt(b.height_in) + " in (tank radius " +
                 fmt(b.radius_in) + " in)" + gap});
    }
    // Decay between rises: least squares of ln(damping) against height over the rows from a
    // rise up to the next (rows of zero damping cannot enter a logarithm and are left out).
    for (std::size_t k = 0; k < starts.size(); ++k) {
        const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : out.height_in.size();
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (std::size_t i = starts[k]; i < end; ++i) {
            if (!(out.damping_percent[i] > 0))
                continue;
            const double x = out.height_in[i], y = std::log(out.damping_percent[i]);
            sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
        }
        if (n < 2)
            continue;
        const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        DecayFit f;
        f.baffle = static_cast<int>(k);
        f.rows = n;
        f.from_in = out.height_in[starts[k]];
        f.to_in = out.height_in[end - 1];
        f.decay_per_in = -slope;
        f.miles_per_in = miles_decay / out.baffles[k].radius_in;
        out.fits.push_back(f);
        out.findings.push_back({"decay", out.baffles[k].row, out.baffles[k].line, "damping_percent",
                                f.decay_per_in, f.miles_per_in, f.decay_per_in - f.miles_per_in, 0,
                                "from " + fmt(f.from_in) + " to " + fmt(f.to_in) + " in (" +
                                    std::to_string(n) + " rows) the damping decays like exp(-" +
                                    fmt(f.decay_per_in) +
                                    " h/in): " + fmt(f.decay_per_in / f.miles_per_in) +
                                    " times Miles's 4.6/R = " + fmt(f.miles_per_in) + " 1/in"});
    }
    out.findings.push_back(
        {"note", 0, 0, "damping_percent", out.floor_percent, 0, 0, 0,
         "floor " + fmt(out.floor_percent) +
             " %; NSTS 08209 3.3.1.3 says both ends of the data were added to complete the "
             "table; the smooth-wall comparison needs the liquid's viscosity, which the "
             "document does not give"});
    return out;
}

} // namespace slosh::verify
