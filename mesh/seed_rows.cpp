#include "mesh/seed_rows.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::mesh {

namespace {

// The crossing test and abscissa of the scan, shared so the indexed query computes the same bits.
bool crosses(const Segment& c, double z) {
    return (c.a.z > z) != (c.b.z > z);
}
double crossing(const Segment& c, double z) {
    return c.a.r + (z - c.a.z) * (c.b.r - c.a.r) / (c.b.z - c.a.z);
}

std::vector<Span> pair_up(std::vector<double>& cross) {
    std::sort(cross.begin(), cross.end());
    std::vector<Span> spans;
    for (std::size_t k = 0; k + 1 < cross.size(); k += 2)
        spans.emplace_back(cross[k], cross[k + 1]);
    return spans;
}

// Point c's disc on row z where its grading is below `below`, if the row meets it.
void add_disc(const ContactPoint& c, const SizeField& size, double z, double below,
              std::vector<Span>& discs) {
    const double rho = size.graded_radius(c, below);
    if (std::abs(z - c.p.z) < rho) {
        const double w = std::sqrt(rho * rho - (z - c.p.z) * (z - c.p.z));
        discs.emplace_back(c.p.r - w, c.p.r + w);
    }
}

// The spans' parts inside the discs' union. The union of closed intervals does not depend on
// their order, so the same discs found in another order give the same parts.
std::vector<Span> inside_union(const std::vector<Span>& spans, std::vector<Span>& discs) {
    std::sort(discs.begin(), discs.end());
    std::vector<Span> merged;
    for (const auto& d : discs)
        if (!merged.empty() && d.first <= merged.back().second)
            merged.back().second = std::max(merged.back().second, d.second);
        else
            merged.push_back(d);
    std::vector<Span> inside;
    for (const auto& s : spans)
        for (const auto& d : merged)
            if (std::max(s.first, d.first) < std::min(s.second, d.second))
                inside.emplace_back(std::max(s.first, d.first), std::min(s.second, d.second));
    return inside;
}

} // namespace

std::vector<Span> row_spans_by_scan(const std::vector<Segment>& segments, double z) {
    std::vector<double> cross;
    for (const auto& c : segments)
        if (crosses(c, z))
            cross.push_back(crossing(c, z));
    return pair_up(cross);
}

std::vector<Span> graded_parts_by_scan(const std::vector<Span>& spans,
                                       const std::vector<ContactPoint>& graded,
                                       const SizeField& size, double z, double below) {
    std::vector<Span> discs;
    for (const auto& c : graded)
        add_disc(c, size, z, below, discs);
    return inside_union(spans, discs);
}

RowCrossings::RowCrossings(const std::vector<Segment>& segments) {
    for (const auto& s : segments)
        if (s.a.z != s.b.z)
            m_segments.push_back(s);
    if (m_segments.empty())
        return;
    double lo = HUGE_VAL, hi = -HUGE_VAL, spanned = 0.0;
    for (const auto& s : m_segments) {
        lo = std::min({lo, s.a.z, s.b.z});
        hi = std::max({hi, s.a.z, s.b.z});
        spanned += std::abs(s.b.z - s.a.z);
    }
    // About four segments a bucket, and entries (a segment in every bucket it spans) at most
    // about six a segment: segments that each span the whole height get few buckets.
    const double n = static_cast<double>(m_segments.size());
    m_lo = lo;
    m_cell = std::max({(hi - lo) / std::max(1.0, n / 4.0), spanned / (4.0 * n), 1e-300});
    m_buckets = static_cast<std::size_t>(std::min((hi - lo) / m_cell, n)) + 1;
    std::vector<std::size_t> count(m_buckets + 1, 0);
    for (const auto& s : m_segments)
        for (std::size_t k = bucket(std::min(s.a.z, s.b.z)); k <= bucket(std::max(s.a.z, s.b.z));
             ++k)
            ++count[k + 1];
    m_start.assign(m_buckets + 1, 0);
    for (std::size_t k = 0; k < m_buckets; ++k)
        m_start[k + 1] = m_start[k] + count[k + 1];
    m_items.resize(m_start.back());
    std::vector<std::size_t> fill(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        const auto& s = m_segments[i];
        for (std::size_t k = bucket(std::min(s.a.z, s.b.z)); k <= bucket(std::max(s.a.z, s.b.z));
             ++k)
            m_items[fill[k]++] = i;
    }
}

// Monotone in z (a floor of a monotone expression, clamped): a segment with min z <= z < max z,
// the only ones that cross row z, is listed in z's bucket.
std::size_t RowCrossings::bucket(double z) const {
    const double k = std::floor((z - m_lo) / m_cell);
    if (!(k > 0.0))
        return 0;
    return std::min(m_buckets - 1, static_cast<std::size_t>(std::min(k, 1e18)));
}

std::vector<Span> RowCrossings::spans(double z) const {
    std::vector<double> cross;
    if (m_buckets == 0)
        return {};
    const std::size_t k = bucket(z);
    for (std::size_t j = m_start[k]; j < m_start[k + 1]; ++j) {
        const Segment& s = m_segments[m_items[j]];
        if (crosses(s, z))
            cross.push_back(crossing(s, z));
    }
    return pair_up(cross);
}

GradedDiscs::GradedDiscs(const std::vector<ContactPoint>& graded, const SizeField& size)
    : m_points(graded), m_size(&size) {
    std::sort(m_points.begin(), m_points.end(),
              [](const ContactPoint& a, const ContactPoint& b) { return a.p.z < b.p.z; });
    for (const auto& c : m_points) {
        m_z.push_back(c.p.z);
        m_reach_max = std::max(m_reach_max, c.reach);
    }
}

std::vector<Span> GradedDiscs::parts(const std::vector<Span>& spans, double z, double below) const {
    if (spans.empty())
        return {}; // nothing to intersect: the scan's parts are empty too
    // graded_radius is at most the reach: a point farther than the largest reach in z has no
    // disc on the row (the window is widened by far more than |z - c.z|'s rounding).
    const double window = m_reach_max + 1e-9 * (m_reach_max + std::abs(z));
    const auto first = std::lower_bound(m_z.begin(), m_z.end(), z - window) - m_z.begin();
    const auto last = std::upper_bound(m_z.begin(), m_z.end(), z + window) - m_z.begin();
    std::vector<Span> discs;
    for (auto k = first; k < last; ++k) {
        const ContactPoint& c = m_points[static_cast<std::size_t>(k)];
        const double dz = std::abs(z - c.p.z);
        // Either bound at or below |z - c.z| means the scan's disc misses the row as well.
        if (!(dz < c.reach) || !(dz < m_size->graded_radius_bound(c, below)))
            continue;
        add_disc(c, *m_size, z, below, discs);
    }
    return inside_union(spans, discs);
}

} // namespace slosh::mesh
