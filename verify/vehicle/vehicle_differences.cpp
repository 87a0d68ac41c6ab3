#include "verify/vehicle/vehicle_differences.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::verify {

bool has_slosh(const VehicleRun& r) {
    return std::any_of(r.coordinate_z.begin(), r.coordinate_z.end(),
                       [](double z) { return std::isnan(z); });
}

std::vector<RepresentationDifference>
representation_differences(const std::vector<VehicleRun>& runs, std::size_t listed) {
    std::vector<RepresentationDifference> out;
    if (runs.size() < 2)
        return out;
    const VehicleRun& f = runs.front();
    std::vector<std::size_t> bending;
    for (std::size_t m = 0; m < f.modes.size(); ++m)
        if (f.modes[m].structure_share > bending_share)
            bending.push_back(m);
    for (std::size_t k = 1; k < runs.size(); ++k) {
        const VehicleRun& r = runs[k];
        RepresentationDifference d;
        d.kind = r.kind;
        d.reference = f.kind;
        d.against_bending = !has_slosh(r) && has_slosh(f);
        const std::size_t matched = d.against_bending ? bending.size() : f.modes.size();
        for (std::size_t m = 0; m < std::min({listed, matched, r.modes.size()}); ++m) {
            ModeDifference row;
            row.mode = m;
            row.reference_mode = d.against_bending ? bending[m] : m;
            row.reference_hz = f.modes[row.reference_mode].frequency;
            row.hz = r.modes[m].frequency;
            row.relative = (row.hz - row.reference_hz) / row.reference_hz;
            d.rows.push_back(row);
        }
        out.push_back(std::move(d));
    }
    return out;
}

std::string vehicle_differences_note() {
    return "Why they differ (docs/theory.md, \"Coupled vehicle modes\"): fem and analog are one "
           "model up to the analog's truncation (its m_0, z_0 and I_0 count every slosh mode; the "
           "fem keeps the tank's slosh modes and carries the rest with a rigid lid) where the "
           "tank moves as a rigid body, in either frame; along a bending span the analog's point "
           "masses and springs replace the liquid spread over it. The lagrangian liquid moves "
           "every layer with the beam section like a solid (the rotational inertia of a solid, "
           "which the irrotational liquid lacks) and its ten-function Ritz modes are a little "
           "stiff. Frozen liquid has no slosh modes; all of its mass moves with the wall and it "
           "carries the pitch inertia of a solid, so its bending modes are lower.";
}

} // namespace slosh::verify
