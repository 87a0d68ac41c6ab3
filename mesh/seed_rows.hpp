#pragma once
// Row queries of the interior seeding (mesher.cpp): where a row z = const crosses the boundary,
// and which parts of it lie in the discs where a graded point makes the size smaller than a
// bound. Each has the plain scan beside it, which the indexed query equals exactly (tested).
#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/size_field.hpp"

namespace slosh::mesh {

using Span = std::pair<double, double>; // an interval of r on one row

/// A boundary chord, by its ends.
struct Segment {
    Point a, b;
};

/// The row's intervals inside the section, between its crossings with the boundary (half-open in
/// z, so a station on the row counts once), by a scan of every segment.
std::vector<Span> row_spans_by_scan(const std::vector<Segment>& segments, double z);

/// The parts of `spans` (row z) inside the discs where a graded point makes the size smaller
/// than `below`, by a scan of every point: outside them no point's size is, and a finer level of
/// seeds has nothing to take.
std::vector<Span> graded_parts_by_scan(const std::vector<Span>& spans,
                                       const std::vector<ContactPoint>& graded,
                                       const SizeField& size, double z, double below);

/// row_spans_by_scan from the segments bucketed by z: a row tests the segments of its bucket,
/// not every one (a zigzag wall of 8e4 points has 6e4 chords and each row crosses two).
class RowCrossings {
  public:
    explicit RowCrossings(const std::vector<Segment>& segments);
    std::vector<Span> spans(double z) const;

  private:
    std::size_t bucket(double z) const;
    std::vector<Segment> m_segments; // the non-horizontal ones (the others cross no row)
    double m_lo = 0.0, m_cell = 1.0;
    std::size_t m_buckets = 0;
    std::vector<std::size_t> m_start, m_items; // bucket k's segments: m_items[m_start[k] ...]
};

/// graded_parts_by_scan from the points sorted by z: a row asks only the points within the
/// largest reach of it, and skips by a bound without pow those whose disc cannot reach it.
class GradedDiscs {
  public:
    GradedDiscs(const std::vector<ContactPoint>& graded, const SizeField& size);
    std::vector<Span> parts(const std::vector<Span>& spans, double z, double below) const;

  private:
    std::vector<ContactPoint> m_points; // by z
    std::vector<double> m_z;
    double m_reach_max = 0.0;
    const SizeField* m_size;
};

} // namespace slosh::mesh
