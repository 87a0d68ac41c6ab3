// Modes followed through a flight by their shapes: two modes that swap their frequency order
// between two times keep their tracks (by rank they would swap), a shape unlike every mode
// before starts a track of its own.
#include <gtest/gtest.h>

#include "verify/vehicle/mode_tracking.hpp"

using slosh::verify::modal_assurance;
using slosh::verify::track_modes;

namespace {
Eigen::VectorXd v(double a, double b, double c) {
    Eigen::VectorXd x(3);
    x << a, b, c;
    return x;
}
} // namespace

TEST(ModeTracking, ModalAssurance) {
    EXPECT_DOUBLE_EQ(modal_assurance(v(1, 2, 3), v(-2, -4, -6)), 1.0); // scale and sign
    EXPECT_DOUBLE_EQ(modal_assurance(v(1, 0, 0), v(0, 1, 0)), 0.0);
    EXPECT_DOUBLE_EQ(modal_assurance(v(1, 1, 0), v(1, 0, 0)), 0.5);
    EXPECT_DOUBLE_EQ(modal_assurance(v(0, 0, 0), v(1, 0, 0)), 0.0);
}

TEST(ModeTracking, FollowsShapesNotRanks) {
    // Time 0: a slosh-like shape below a bending-like one; time 1: their frequencies crossed,
    // the modes listed in the other order and slightly changed; time 2: a third shape enters
    // below them.
    const std::vector<std::vector<Eigen::VectorXd>> shapes = {
        {v(1, 0.1, 0), v(0.1, 1, 0)},
        {v(0.2, 1, 0.1), v(1, 0.2, 0)},
        {v(0, 0.1, 1), v(1, 0.3, 0.1), v(0.3, 1, 0)}};
    const auto t = track_modes(shapes);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0], (std::vector<int>{0, 1}));
    EXPECT_EQ(t[1], (std::vector<int>{1, 0})); // by rank it would be {0, 1}
    EXPECT_EQ(t[2], (std::vector<int>{2, 0, 1}));
}

TEST(ModeTracking, AShapeUnlikeEveryTrackStartsItsOwn) {
    // MAC 0.25 with the only mode before (below least_track_mac): a new track, and the old
    // track ends.
    const auto t = track_modes({{v(1, 0, 0)}, {v(1, std::sqrt(3.0), 0)}});
    EXPECT_EQ(t[1], (std::vector<int>{1}));
    // Two modes wanting one track: the closer keeps it.
    const auto u = track_modes({{v(1, 0, 0)}, {v(1, 0.5, 0), v(1, 0.1, 0)}});
    EXPECT_EQ(u[1], (std::vector<int>{1, 0}));
}
