#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "mesh/text_stream.hpp"
#include "verify/cases/fill_level.hpp"
#include "verify/cases/nearest_name.hpp"
#include "verify/cases/surface_tension.hpp"
#include "verify/cases/tank_case.hpp"
#include "verify/cases/tank_spec.hpp"
#include "verify/cases/toml_fields.hpp"
#include "verify/cases/toml_file.hpp"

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

// Every key a case file may hold, per table (docs/case-format.md); anything else is a
// misspelling that would otherwise be ignored silently (a misspelt axial_acceleration runs at 1
// g0).
const std::vector<std::string> root_keys = {
    "name",  "description", "length_unit", "axial_acceleration", "table",
    "damping_table", "liquid", "fill", "segment", "baffle", "station"};
const std::vector<std::string> station_keys = {"origin", "direction"};
const std::vector<std::string> liquid_keys = {
    "name", "density", "kinematic_viscosity", "surface_tension", "contact_angle", "contact_line"};
const std::vector<std::string> baffle_keys = {"height", "width", "inner_radius", "label"};
const std::vector<std::string> fill_keys = {"heights", "levels"};
std::vector<std::string> segment_keys(const std::string& type, bool from_file) {
    std::vector<std::string> k = {"type", "from", "label"};
    auto add = [&k](std::initializer_list<const char*> more) {
        k.insert(k.end(), more.begin(), more.end());
    };
    if (type == "line")
        add({"to"});
    if (type == "arc")
        add({"center", "to", "direction"});
    if (type == "ellipse")
        add({"center", "semi_axes", "to", "direction"});
    if (type == "table" && from_file)
        add({"file", "z_column", "r_column", "volume_column", "volume_unit", "corrections"});
    if (type == "table" && !from_file)
        add({"z", "r"});
    return k;
}

// "a string", "an integer": the TOML type of a node with its article, for messages.
std::string type_name(const toml::node& n) {
    slosh::mesh::TextStream os;
    os << n.type();
    const std::string t = os.str();
    return (std::string("aeiou").find(t.empty() ? 'x' : t[0]) != std::string::npos ? "an " : "a ") +
           t;
}

// The sub-table `key` of `t`, or null when absent; any other type is an error.
const toml::table* sub_table(const toml::table& t, const char* key, const std::string& path) {
    const toml::node* n = t.get(key);
    if (!n)
        return nullptr;
    if (const toml::table* s = n->as_table())
        return s;
    throw InputError(at(path, *n) + ": '" + key + "' must be a table [" + key + "], not " +
                     type_name(*n));
}

bool ccw_of(const toml::table& t, const std::string& path, const std::string& what) {
    const std::string d = text(t, "direction", path, "ccw");
    if (d == "ccw") return true;
    if (d == "cw") return false;
    throw InputError(at(path, *t.get("direction")) + ": " + what + ": direction must be \"ccw\" or \"cw\"");
}

// [fill] levels = ["50 %", "10000 ft^3", "2e5 lb", "300 in"]: each solved for its height.
void add_fill_levels(TankCase& c, const toml::node& n, const std::string& path) {
    const toml::array* a = n.as_array();
    if (!a || a->empty())
        throw InputError(at(path, n) + ": fill: 'levels' must be a non-empty array of strings");
    const mesh::BoundaryLoop loop = c.contour.close();
    c.fill_given.resize(c.fills.size());
    for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string where = at(path, *a->get(i)) + ": fill.levels[" + std::to_string(i) + "]";
        const auto s = a->get(i)->value<std::string>();
        if (!s)
            throw InputError(where + ": expected a string with a unit, e.g. \"50 %\"");
        add_fill_level(c, loop, *s, where);
    }
}

// [station] origin = "963.44179 in" (the station of z = 0), direction = "up" | "down" (where
// stations increase along the tank axis).
void read_station(TankCase& c, const toml::table& t, const std::string& path) {
    const toml::node* origin = t.get("origin");
    if (!origin)
        throw InputError(at(path, t) + ": station: missing field 'origin' (the station of z = 0)");
    c.station_origin =
        parse_length(text(t, "origin", path, ""), at(path, *origin) + ": station.origin");
    const std::string d = text(t, "direction", path, "up");
    if (d != "up" && d != "down")
        throw InputError(at(path, *t.get("direction")) +
                         ": station.direction must be \"up\" or \"down\"");
    c.station_sign = d == "up" ? 1.0 : -1.0;
    c.has_station = true;
}

// [liquid] surface_tension = "0.072 N/m", contact_angle = "90 deg", contact_line = "free".
void read_capillarity(TankCase& c, const toml::table& liquid, const std::string& path) {
    const toml::node* sigma = liquid.get("surface_tension");
    if (sigma)
        c.surface_tension = parse_surface_tension(text(liquid, "surface_tension", path, ""),
                                                  at(path, *sigma) + ": liquid.surface_tension");
    for (const char* key : {"contact_angle", "contact_line"})
        if (const toml::node* n = liquid.get(key); n && !sigma)
            throw InputError(at(path, *n) + ": " + needs_surface_tension(key));
    if (const toml::node* theta = liquid.get("contact_angle"))
        c.contact_angle = parse_contact_angle(text(liquid, "contact_angle", path, ""),
                                              at(path, *theta) + ": liquid.contact_angle");
    if (const toml::node* line = liquid.get("contact_line"))
        c.contact_line = parse_contact_line(text(liquid, "contact_line", path, ""),
                                            at(path, *line) + ": liquid.contact_line");
}

} // namespace

TankCase load_case(const std::string& path) {
    const toml::table root = parse_toml_file(path);
    check_keys(root, root_keys, path, "the case");
    TankCase c;
    c.path = path;
    c.name = text(root, "name", path, "", true);
    c.description = text(root, "description", path, "");
    c.length_unit_name = text(root, "length_unit", path, "", true);
    c.length_unit = length_unit(c.length_unit_name, path + ": length_unit");
    const double u = c.length_unit;
    if (const toml::table* liquid = sub_table(root, "liquid", path)) {
        check_keys(*liquid, liquid_keys, path, "[liquid]");
        c.liquid = text(*liquid, "name", path, c.liquid);
        if (liquid->get("density"))
            c.density = parse_density(text(*liquid, "density", path, ""), at(path, *liquid->get("density")) + ": liquid.density");
        if (liquid->get("kinematic_viscosity"))
            c.kinematic_viscosity = parse_kinematic_viscosity(
                text(*liquid, "kinematic_viscosity", path, ""),
                at(path, *liquid->get("kinematic_viscosity")) + ": liquid.kinematic_viscosity");
        read_capillarity(c, *liquid, path);
    }
    // Zero gravity only for a liquid with a surface tension: capillarity alone restores (the
    // [liquid] table is read above).
    if (const toml::node* ax = root.get("axial_acceleration")) {
        const std::string where = at(path, *ax) + ": axial_acceleration";
        const std::string given = text(root, "axial_acceleration", path, "");
        c.axial_acceleration = parse_acceleration_or_zero(given, where);
        if (!(c.axial_acceleration > 0) && !(c.surface_tension > 0))
            throw InputError(where + ": zero gravity needs [liquid] surface_tension (without one "
                                     "nothing restores the surface)");
    }
    const toml::table* fill = sub_table(root, "fill", path);
    if (fill) {
        check_keys(*fill, fill_keys, path, "[fill]");
        if (fill->get("heights")) c.fills = numbers(*fill, "heights", path, "fill", u);
    }
    c.table = text(root, "table", path, "");
    c.damping_table = text(root, "damping_table", path, "");
    if (const toml::table* station = sub_table(root, "station", path)) {
        check_keys(*station, station_keys, path, "[station]");
        read_station(c, *station, path);
    }
    if (const toml::node* nb = root.get("baffle")) {
        const toml::array* baffles = nb->as_array();
        if (!baffles)
            throw InputError(at(path, *nb) + ": 'baffle' must be an array of tables ([[baffle]])");
        for (std::size_t i = 0; i < baffles->size(); ++i) {
            const toml::table* b = baffles->get(i)->as_table();
            const std::string what = "baffle " + std::to_string(i + 1);
            if (!b)
                throw InputError(at(path, *baffles->get(i)) + ": " + what + " must be a table");
            check_keys(*b, baffle_keys, path, what);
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
    if (!c.table.empty()) {
        // Resolved as the report resolves it: relative to the case file.
        const auto resolved =
            (std::filesystem::path(path).parent_path() / c.table).lexically_normal();
        if (!std::filesystem::is_regular_file(resolved))
            throw InputError(at(path, *root.get("table")) + ": table '" + c.table +
                             "' not found (looked for " + resolved.string() +
                             ", relative to the case file)");
    }

    const toml::node* seg_node = root.get("segment");
    const toml::array* segs = seg_node ? seg_node->as_array() : nullptr;
    if (seg_node && !segs)
        throw InputError(at(path, *seg_node) +
                         ": 'segment' must be an array of tables [[segment]], not " +
                         type_name(*seg_node));
    if (!segs || segs->empty()) throw InputError(path + ": no [[segment]] tables: the contour is empty");
    mesh::Point cursor{};
    for (std::size_t i = 0; i < segs->size(); ++i) {
        const toml::table* s = segs->get(i)->as_table();
        const std::string what = "segment " + std::to_string(i + 1);
        if (!s) throw InputError(at(path, *segs->get(i)) + ": " + what + " must be a table");
        const std::string where = at(path, *s) + ": " + what;
        const std::string type = text(*s, "type", where, "", true);
        if (type == "line" || type == "arc" || type == "ellipse" || type == "table")
            check_keys(*s, segment_keys(type, s->get("file") != nullptr), path,
                       what + " (type '" + type + "')");
        const std::string label = text(*s, "label", where, "");
        mesh::Point from = cursor;
        if (s->get("from")) from = point(*s, "from", path, what, u);
        else if (i == 0 && type != "table") throw InputError(where + ": the first segment needs 'from'");
        try {
            mesh::CurvePtr curve;
            SegmentSpec spec;
            spec.type = type;
            if (type == "line") {
                spec.to = point(*s, "to", path, what, u);
                curve = make_segment(spec, from);
            } else if (type == "arc" || type == "ellipse") {
                spec.center = point(*s, "center", path, what, u);
                spec.to = point(*s, "to", path, what, u);
                if (type == "ellipse")
                    spec.semi_axes = numbers(*s, "semi_axes", path, what, u);
                spec.ccw = ccw_of(*s, path, what);
                curve = make_segment(spec, from);
            } else if (type == "table" && s->get("file")) {
                // Rows of a tanking table (tables/*.csv), checked as they are read.
                const std::string file = text(*s, "file", where, "");
                const auto resolved = (std::filesystem::path(path).parent_path() / file).lexically_normal().string();
                TableColumns cols;
                cols.z = text(*s, "z_column", where, cols.z);
                cols.r = text(*s, "r_column", where, cols.r);
                cols.volume = text(*s, "volume_column", where, cols.volume);
                cols.length_unit = u;
                cols.volume_unit_name = text(*s, "volume_unit", where, "ft^3");
                cols.volume_unit = volume_unit(cols.volume_unit_name, where + ": volume_unit");
                const std::string fixes = text(*s, "corrections", where, "");
                if (!fixes.empty())
                    cols.corrections = (std::filesystem::path(path).parent_path() / fixes).lexically_normal().string();
                TableContour tc = contour_from_table(read_csv(resolved), cols);
                curve = tc.wall;
                c.table_walls.push_back(std::move(tc));
                c.table_files.push_back(resolved);
            } else if (type == "table") {
                spec.z = numbers(*s, "z", path, what, u);
                spec.r = numbers(*s, "r", path, what, u);
                curve = make_segment(spec, from);
            } else {
                throw InputError(where + ": unknown segment type '" + type + "' (line, arc, ellipse, table)");
            }
            c.contour.add(curve, label);
            cursor = curve->end();
        } catch (const std::invalid_argument& e) {
            throw InputError(where + ": " + e.what());
        }
    }
    if (fill && fill->get("levels"))
        add_fill_levels(c, *fill->get("levels"), path);
    return c;
}

} // namespace slosh::verify
