#include <sstream>

#include "verify/cases/input_file.hpp"
#include "verify/cases/tank_case.hpp"

namespace slosh::verify {

TankCase load_contour_file(const std::string& path) {
    std::istringstream in(read_input_file(path));
    TankCase c;
    c.path = path;
    c.name = path;
    c.description = "plain contour file";
    std::vector<mesh::Point> pts;
    std::string line;
    int lineno = 0;
    bool have_unit = false;
    while (std::getline(in, line)) {
        ++lineno;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream ls(line);
        std::string first;
        if (!(ls >> first)) continue;
        const std::string where = path + ":" + std::to_string(lineno);
        if (first == "unit") {
            std::string u, extra;
            if (!(ls >> u) || (ls >> extra)) throw InputError(where + ": expected 'unit <m|cm|mm|in|ft>'");
            c.length_unit = length_unit(u, where);
            c.length_unit_name = u;
            have_unit = true;
            continue;
        }
        if (!have_unit) throw InputError(where + ": the file must declare its 'unit' before the points");
        std::string second, extra;
        if (!(ls >> second) || (ls >> extra))
            throw InputError(where + ": expected two numbers 'r z'");
        const double r = parse_number(first, where + ": r"), z = parse_number(second, where + ": z");
        pts.push_back({r * c.length_unit, z * c.length_unit});
    }
    if (pts.size() < 2) throw InputError(path + ": a contour needs at least two points");
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        c.contour.add(std::make_shared<mesh::LineSegment>(pts[i], pts[i + 1]),
                      "points " + std::to_string(i + 1) + "-" + std::to_string(i + 2));
    return c;
}

} // namespace slosh::verify
