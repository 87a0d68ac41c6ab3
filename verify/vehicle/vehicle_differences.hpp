#pragma once
// How the liquid representations of one vehicle differ: each representation's modes against the
// first one's (fem when all are solved), matched as the table output matches them.
#include <cstddef>
#include <string>
#include <vector>

#include "verify/vehicle/vehicle_model.hpp"

namespace slosh::verify {

/// Above this share of the mode's energy in the structure a mode is a bending mode (for matching
/// the modes of a liquid without slosh coordinates, frozen, with the others').
inline constexpr double bending_share = 0.5;

struct ModeDifference {
    std::size_t mode = 0, reference_mode = 0; // 0-based
    double reference_hz = 0, hz = 0;
    double relative = 0; // (hz - reference_hz) / reference_hz
};

struct RepresentationDifference {
    LiquidKind kind = LiquidKind::fem, reference = LiquidKind::fem;
    /// No slosh coordinates: its k-th mode is compared with the reference's k-th bending mode.
    bool against_bending = false;
    std::vector<ModeDifference> rows;
};

/// Whether a run has slosh coordinates (coordinates without a beam height).
bool has_slosh(const VehicleRun& r);

/// Every run after the first against the first: a representation with slosh coordinates mode by
/// mode (the k-th against the k-th: the same slosh coordinates), one without against the first's
/// bending modes (structure share above bending_share); at most `listed` rows each.
std::vector<RepresentationDifference>
representation_differences(const std::vector<VehicleRun>& runs, std::size_t listed);

/// Why the representations differ (one paragraph, every output that prints the differences).
std::string vehicle_differences_note();

} // namespace slosh::verify
