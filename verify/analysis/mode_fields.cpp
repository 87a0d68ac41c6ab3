#include "verify/analysis/mode_fields.hpp"

#include <cmath>
#include <numbers>

namespace slosh::verify {

ModeFields mode_fields(const fem::SloshProblem& p, double axial_acceleration,
                       const DisplayUnit& length, int nodes) {
    const auto n = static_cast<std::size_t>(nodes);
    std::vector<bool> on_surface(n, false);
    for (int i : p.space().surface_dofs())
        if (i < nodes)
            on_surface[static_cast<std::size_t>(i)] = true;
    const double L = length.si; // metres per output unit
    const std::string per = "_per_" + length.symbol;
    const double a = p.region().surface_radius();
    ModeFields f;
    for (const auto& md : p.modes()) {
        const std::string tag = "_m" + std::to_string(md.m) + "_n" + std::to_string(md.n);
        ModeField phi{"phi" + tag + per, md.m, std::vector<double>(n)};
        ModeField eta{"eta" + tag + per + "2", md.m, std::vector<double>(n, 0.0)};
        for (std::size_t i = 0; i < n; ++i) {
            phi.values[i] = md.psi[static_cast<Eigen::Index>(i)] * L;
            if (on_surface[i])
                eta.values[i] = md.kappa * md.psi[static_cast<Eigen::Index>(i)] * L * L;
        }
        f.point.push_back(std::move(phi));
        f.point.push_back(std::move(eta));
        // lambda = sqrt(kappa a), omega = sqrt(kappa a_x) (docs/theory.md, "Outputs").
        f.field.push_back({"kappa" + tag + per, {md.kappa * L}});
        f.field.push_back({"lambda" + tag, {std::sqrt(md.kappa * a)}});
        f.field.push_back({"f" + tag + "_hz",
                           {std::sqrt(md.kappa * axial_acceleration) / (2.0 * std::numbers::pi)}});
    }
    return f;
}

} // namespace slosh::verify
