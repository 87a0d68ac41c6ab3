#pragma once
// Segments bucketed on a uniform grid in compressed rows, for the questions "which segments are
// near this point" and "which may cross this box": cells of the segments' mean length, but at
// most a given number a side (a contact line graded to 1e-4 of the radius makes many short
// segments, and the cells would outnumber them).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "mesh/curve.hpp"
#include "mesh/seed_rows.hpp"

namespace slosh::mesh {

class SegmentGrid {
  public:
    SegmentGrid(const std::vector<Segment>& segments, double max_cells_a_side) {
        m_lo = m_hi = segments.front().a;
        double mean = 0;
        for (const auto& s : segments) {
            mean += distance(s.a, s.b);
            for (const Point q : {s.a, s.b}) {
                m_lo = {std::min(m_lo.r, q.r), std::min(m_lo.z, q.z)};
                m_hi = {std::max(m_hi.r, q.r), std::max(m_hi.z, q.z)};
            }
        }
        mean /= static_cast<double>(segments.size());
        m_cell = std::max(mean, std::max(m_hi.r - m_lo.r, m_hi.z - m_lo.z) / max_cells_a_side);
        m_nr = index(m_hi.r - m_lo.r) + 1;
        m_nz = index(m_hi.z - m_lo.z) + 1;
        std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(m_nr * m_nz));
        for (std::size_t i = 0; i < segments.size(); ++i) {
            const auto& s = segments[i];
            for (long r = index(std::min(s.a.r, s.b.r) - m_lo.r);
                 r <= index(std::max(s.a.r, s.b.r) - m_lo.r); ++r)
                for (long z = index(std::min(s.a.z, s.b.z) - m_lo.z);
                     z <= index(std::max(s.a.z, s.b.z) - m_lo.z); ++z)
                    cells[static_cast<std::size_t>(z * m_nr + r)].push_back(i);
        }
        m_start.push_back(0);
        for (const auto& c : cells) {
            m_items.insert(m_items.end(), c.begin(), c.end());
            m_start.push_back(m_items.size());
        }
    }

    /// Calls f(i) for every segment i bucketed in a cell the box [lo, hi] touches (a segment in
    /// several such cells more than once); f returns true to stop. Returns whether it stopped.
    template <class F> bool any_in_box(Point lo, Point hi, F f) const {
        if (hi.r < m_lo.r || lo.r > m_hi.r || hi.z < m_lo.z || lo.z > m_hi.z)
            return false;
        const long r0 = std::max(0L, index(lo.r - m_lo.r)),
                   r1 = std::min(m_nr - 1, index(hi.r - m_lo.r));
        const long z0 = std::max(0L, index(lo.z - m_lo.z)),
                   z1 = std::min(m_nz - 1, index(hi.z - m_lo.z));
        for (long z = z0; z <= z1; ++z)
            for (long r = r0; r <= r1; ++r) {
                const auto k = static_cast<std::size_t>(z * m_nr + r);
                for (std::size_t j = m_start[k]; j < m_start[k + 1]; ++j)
                    if (f(m_items[j]))
                        return true;
            }
        return false;
    }

    /// The corners of the segments' bounding box.
    Point lo() const { return m_lo; }
    Point hi() const { return m_hi; }

  private:
    long index(double x) const { return static_cast<long>(std::floor(x / m_cell)); }
    double m_cell = 1;
    Point m_lo{}, m_hi{};
    long m_nr = 0, m_nz = 0;
    std::vector<std::size_t> m_start, m_items;
};

} // namespace slosh::mesh
