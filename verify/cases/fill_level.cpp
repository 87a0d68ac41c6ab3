#include "verify/cases/fill_level.hpp"

#include <cstdio>

#include "mesh/fill_volume.hpp"
#include "verify/cases/unit_system.hpp"

namespace slosh::verify {

namespace {
constexpr double percent = 100.0;

std::string with_unit(double v, const DisplayUnit& u) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g %s", u.from_si(v), u.symbol.c_str());
    return buf;
}
} // namespace

double fill_height(const TankCase& tank, const mesh::BoundaryLoop& loop, const FillLevel& fill,
                   const std::string& field) {
    if (fill.quantity == FillQuantity::height)
        return fill.value;
    const double capacity = mesh::tank_capacity(loop);
    double volume = fill.value;
    if (fill.quantity == FillQuantity::mass)
        volume = fill.value / tank.density;
    if (fill.quantity == FillQuantity::percent)
        volume = fill.value / percent * capacity;
    if (!(volume < capacity)) {
        const UnitSystem u = unit_system("", tank, field);
        throw InputError(field + ": '" + fill.text + "' fills the tank or more (capacity " +
                         with_unit(capacity, u.volume) + ", " +
                         with_unit(capacity * tank.density, u.mass) + " of " + tank.liquid + ")");
    }
    return mesh::height_for_volume(loop, volume);
}

} // namespace slosh::verify
