#include "verify/commands/order_check.hpp"

#include <cstdio>
#include <string>

#include "verify/cases/units.hpp"

namespace slosh::verify {

void check_orders(const std::vector<int>& orders, const fem::ProblemSettings& settings,
                  const char* option) {
    const std::string o = option;
    if (orders.empty())
        throw InputError(o + ": give at least one azimuthal order");
    const int m_max = fem::max_resolved_order(settings);
    char size[32];
    std::snprintf(size, sizeof size, "%g", settings.mesh.surface_size);
    for (int m : orders) {
        if (m < 0)
            throw InputError(o + ": azimuthal orders must be >= 0");
        if (m > m_max)
            throw InputError(
                o + ": m = " + std::to_string(m) + " is above " + std::to_string(m_max) +
                ", the highest order this mesh resolves (a mode of order m lives within about "
                "a/m of the wall, the surface elements are " +
                std::string(size) + " a): use a finer --preset or --mesh-size");
    }
}

void check_ritz_modes(int modes, const char* option) {
    if (modes < 1 || modes > max_ritz_modes)
        throw InputError(std::string(option) + " must be 1.." + std::to_string(max_ritz_modes) +
                         " (the report's ten-function Ritz basis resolves " +
                         std::to_string(max_ritz_modes) + " slosh modes)");
}

} // namespace slosh::verify
