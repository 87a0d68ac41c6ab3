#include "verify/commands/fill_selection.hpp"

#include <cmath>
#include <sstream>

namespace slosh::verify {

std::vector<double> select_fills(const TankCase& tank, const FillChoice& c) {
    const int given = !c.fills.empty() + !c.range.empty() + c.table_rows;
    if (given > 1 || (given == 0 && !c.case_default))
        throw InputError("give exactly one of --fills, --range or --table-rows");
    std::vector<double> fills;
    if (!c.fills.empty()) {
        std::stringstream ss(c.fills);
        for (std::string item; std::getline(ss, item, ',');) fills.push_back(parse_length(item, "--fills"));
    }
    if (!c.range.empty()) {
        std::vector<std::string> parts;
        std::stringstream ss(c.range);
        for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
        if (parts.size() != 3) throw InputError("--range: expected \"<from> <unit>:<to> <unit>:<step> <unit>\"");
        const double a = parse_length(parts[0], "--range from"), b = parse_length(parts[1], "--range to"),
                     d = parse_length(parts[2], "--range step");
        if (!(d > 0)) throw InputError("--range: step must be positive");
        if (!(b >= a)) throw InputError("--range: empty range (to < from)");
        const auto count = static_cast<long>(std::floor((b - a) / d + 1e-9)) + 1;
        constexpr long max_fills = 100000;
        if (count > max_fills) throw InputError("--range: more than 100000 fill levels");
        for (long k = 0; k < count; ++k) fills.push_back(a + static_cast<double>(k) * d);
    }
    if (c.table_rows) {
        if (tank.table_walls.empty()) throw InputError(tank.path + ": --table-rows needs a wall read from a table");
        const auto loop = tank.contour.close();
        for (double z : tank.table_walls[0].z)
            if (z > loop.z_min + 1e-9 * loop.length_scale && z < loop.z_max - 1e-9 * loop.length_scale) fills.push_back(z);
    }
    if (given == 0) fills = tank.fills;
    if (fills.empty()) throw InputError("empty list of fill levels");
    return fills;
}

} // namespace slosh::verify
