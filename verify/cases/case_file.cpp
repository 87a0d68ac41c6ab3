#include <toml++/toml.h>

#include <cmath>
#include <filesystem>

#include "verify/cases/tank_case.hpp"
#include "verify/cases/toml_fields.hpp"

namespace slosh::verify {

namespace {

using namespace toml_fields;


mesh::Point point(const toml::table& t, const char* key, const std::string& path,
                  const std::string& what, double unit) {
    const toml::node* n = t.get(key);
    if (!n) throw InputError(at(path, t) + ": " + what + ": missing field '" + key + "'");
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2)
        throw InputError(at(path, *n) + ": " + what + ": '" + key + "' must be [r, z]");
    return {number(*a->get(0), at(path, *n) + ": " + what + ": " + key + "[0]") * unit,
            number(*a->get(1), at(path, *n) + ": " + what + ": " + key + "[1]") * unit};
}

bool ccw_of(const toml::table& t, const std::string& path, const std::string& what) {
    const std::string d = text(t, "direction", path, "ccw");
    if (d == "ccw") return true;
    if (d == "cw") return false;
    throw InputError(at(path, *t.get("direction")) + ": " + what + ": direction must be \"ccw\" or \"cw\"");
}

} // namespace

TankCase load_case(const std::string& path) {
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        const auto& s = e.source();
        if (s.begin.line == 0) throw InputError(path + ": " + std::string(e.description()));
        throw InputError(path + ":" + std::to_string(s.begin.line) + ": " + std::string(e.description()));
    }
    TankCase c;
    c.path = path;
    c.name = text(root, "name", path, "", true);
    c.description = text(root, "description", path, "");
    c.length_unit_name = text(root, "length_unit", path, "", true);
    c.length_unit = length_unit(c.length_unit_name, path + ": length_unit");
    const double u = c.length_unit;
    if (const toml::table* liquid = root["liquid"].as_table()) {
        c.liquid = text(*liquid, "name", path, c.liquid);
        if (liquid->get("density"))
            c.density = parse_density(text(*liquid, "density", path, ""), at(path, *liquid->get("density")) + ": liquid.density");
        if (liquid->get("kinematic_viscosity"))
            c.kinematic_viscosity = parse_kinematic_viscosity(
                text(*liquid, "kinematic_viscosity", path, ""),
                at(path, *liquid->get("kinematic_viscosity")) + ": liquid.kinematic_viscosity");
    }
    if (root.get("axial_acceleration"))
        c.axial_acceleration = parse_acceleration(text(root, "axial_acceleration", path, ""),
                                                  at(path, *root.get("axial_acceleration")) + ": axial_acceleration");
    if (const toml::table* fill = root["fill"].as_table()) {
        if (fill->get("heights")) c.fills = numbers(*fill, "heights", path, "fill", u);
    }
    c.table = text(root, "table", path, "");
    c.damping_table = text(root, "damping_table", path, "");
    if (const toml::node* nb = root.get("baffle")) {
        const toml::array* baffles = nb->as_array();
        if (!baffles)
            throw InputError(at(path, *nb) + ": 'baffle' must be an array of tables ([[baffle]])");
        for (std::size_t i = 0; i < baffles->size(); ++i) {
            const toml::table* b = baffles->get(i)->as_table();
            const std::string what = "baffle " + std::to_string(i + 1);
            if (!b)
                throw InputError(at(path, *baffles->get(i)) + ": " + what + " must be a table");
            const std::string where = at(path, *b) + ": " + what;
            BaffleSpec spec;
            spec.line = static_cast<int>(b->source().begin.line);
            spec.label = text(*b, "label", where, "");
            const toml::node* height = b->get("height");
            if (!height)
                throw InputError(where + ": missing field 'height'");
            spec.height = number(*height, where + ": height") * u;
            const toml::node* width = b->get("width");
            const toml::node* inner = b->get("inner_radius");
            if (!width == !inner)
                throw InputError(where + ": give exactly one of 'width' and 'inner_radius'");
            if (width)
                spec.width = number(*width, where + ": width") * u;
            if (inner)
                spec.inner_radius = number(*inner, where + ": inner_radius") * u;
            if (width && !(spec.width > 0))
                throw InputError(where + ": width must be positive");
            if (inner && !(spec.inner_radius >= 0))
                throw InputError(where + ": inner_radius must not be negative");
            c.baffles.push_back(spec);
        }
    }

    const toml::array* segs = root["segment"].as_array();
    if (!segs || segs->empty()) throw InputError(path + ": no [[segment]] tables: the contour is empty");
    mesh::Point cursor{};
    for (std::size_t i = 0; i < segs->size(); ++i) {
        const toml::table* s = segs->get(i)->as_table();
        const std::string what = "segment " + std::to_string(i + 1);
        if (!s) throw InputError(at(path, *segs->get(i)) + ": " + what + " must be a table");
        const std::string where = at(path, *s) + ": " + what;
        const std::string type = text(*s, "type", where, "", true);
        const std::string label = text(*s, "label", where, "");
        mesh::Point from = cursor;
        if (s->get("from")) from = point(*s, "from", path, what, u);
        else if (i == 0 && type != "table") throw InputError(where + ": the first segment needs 'from'");
        try {
            mesh::CurvePtr curve;
            if (type == "line") {
                curve = std::make_shared<mesh::LineSegment>(from, point(*s, "to", path, what, u));
            } else if (type == "arc" || type == "ellipse") {
                const mesh::Point centre = point(*s, "center", path, what, u);
                const mesh::Point to = point(*s, "to", path, what, u);
                double a = distance(from, centre), b = a;
                if (type == "ellipse") {
                    const auto ax = numbers(*s, "semi_axes", path, what, u);
                    if (ax.size() != 2) throw InputError(where + ": 'semi_axes' must be [a_r, a_z]");
                    a = ax[0];
                    b = ax[1];
                } else if (std::abs(distance(to, centre) - a) > 1e-6 * std::max(a, 1e-300)) {
                    throw InputError(where + ": 'to' is not on the circle through 'from' about 'center'");
                }
                curve = mesh::EllipticalArc::through(centre, a, b, from, to, ccw_of(*s, path, what));
            } else if (type == "table" && s->get("file")) {
                // Rows of a tanking table (tables/*.csv), checked as they are read.
                const std::string file = text(*s, "file", where, "");
                const auto resolved = (std::filesystem::path(path).parent_path() / file).lexically_normal().string();
                TableColumns cols;
                cols.z = text(*s, "z_column", where, cols.z);
                cols.r = text(*s, "r_column", where, cols.r);
                cols.volume = text(*s, "volume_column", where, cols.volume);
                cols.length_unit = u;
                cols.volume_unit = volume_unit(text(*s, "volume_unit", where, "ft^3"), where + ": volume_unit");
                const std::string fixes = text(*s, "corrections", where, "");
                if (!fixes.empty())
                    cols.corrections = (std::filesystem::path(path).parent_path() / fixes).lexically_normal().string();
                TableContour tc = contour_from_table(read_csv(resolved), cols);
                curve = tc.wall;
                c.table_walls.push_back(std::move(tc));
                c.table_files.push_back(resolved);
            } else if (type == "table") {
                curve = std::make_shared<mesh::TabulatedCurve>(numbers(*s, "z", path, what, u),
                                                               numbers(*s, "r", path, what, u));
            } else {
                throw InputError(where + ": unknown segment type '" + type + "' (line, arc, ellipse, table)");
            }
            c.contour.add(curve, label);
            cursor = curve->end();
        } catch (const std::invalid_argument& e) {
            throw InputError(where + ": " + e.what());
        }
    }
    return c;
}

} // namespace slosh::verify
