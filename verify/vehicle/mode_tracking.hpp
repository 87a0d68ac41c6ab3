#pragma once
// Following a vehicle's modes through a flight: from one time to the next the modes are matched
// by the similarity of their shapes (the modal assurance criterion), not by their rank, so that
// a slosh mode whose frequency rises past a bending mode stays on its own track.
#include <Eigen/Dense>
#include <vector>

namespace slosh::verify {

/// Modal assurance criterion of two shapes over the same coordinates: (a . b)^2 / (a . a)(b . b),
/// 1 for shapes that differ only in scale, 0 for orthogonal ones (0 when either is zero).
double modal_assurance(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// A mode continues a track when its shape and the track's last shape have at least this MAC
/// (the cosine of the angle between them is then at least 1/sqrt(2)): below it the mode is more
/// unlike the track's mode than like it, and starts a track of its own.
inline constexpr double least_track_mac = 0.5;

/// The tracks of modes through a sequence of times: `shapes[t][k]` is the shape of mode k at
/// time t (every shape over the same coordinates). Returns `track[t][k]`, the track of that mode:
/// the modes of the first time start tracks 0, 1, ...; at each later time the pairs of a mode
/// and a track that was continued at the time before are matched in order of decreasing MAC
/// (each mode and each track once) where the MAC reaches least_track_mac, and every mode left
/// over starts a new track.
std::vector<std::vector<int>> track_modes(const std::vector<std::vector<Eigen::VectorXd>>& shapes);

} // namespace slosh::verify
