#pragma once
// A vertical wall of r = 1 m from z = 0 to `height` broken into `points` straight pieces, each
// corner pushed outwards by offset(k) (m): the hostile contour of many graded corners that the
// size-field and seed-row tests and bench_mesher's zigzag_wall share.
#include <functional>
#include <memory>

#include "mesh/contour.hpp"

namespace slosh::test {

inline mesh::Contour zigzag_wall(long points, double height,
                                 const std::function<double(long)>& offset) {
    const double dz = height / static_cast<double>(points);
    mesh::Contour c;
    mesh::Point prev{0, 0};
    auto to = [&](mesh::Point p) {
        c.add(std::make_shared<mesh::LineSegment>(prev, p));
        prev = p;
    };
    to({1, 0});
    for (long k = 1; k <= points; ++k)
        to({1.0 + offset(k), static_cast<double>(k) * dz});
    to({0, height});
    return c;
}

} // namespace slosh::test
