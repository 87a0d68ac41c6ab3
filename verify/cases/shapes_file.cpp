#include "verify/cases/shapes_file.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "verify/cases/toml_fields.hpp"
#include "verify/cases/toml_file.hpp"

namespace slosh::verify {

using namespace toml_fields;

namespace {

double length(const toml::table& t, const char* key, const std::string& path,
              const std::string& what, double u) {
    const toml::node* n = t.get(key);
    if (!n)
        throw InputError(at(path, t) + ": " + what + ": missing field '" + key + "'");
    const std::string where = at(path, *n) + ": " + what + ": " + key;
    return coordinate_in_range(number(*n, where) * u, where);
}

// Every key a shapes file may hold (docs/case-format.md, "Shapes files"): a misspelt
// weight_reference would otherwise be ignored silently.
const std::vector<std::string> root_keys = {"length_unit", "weight_reference", "shape"};

// A shape's keys by type; empty for an unknown type (refused below with the list of types).
std::vector<std::string> shape_keys(const std::string& type) {
    static const std::map<std::string, std::vector<std::string>> keys = {
        {"translation", {"type", "name"}},
        {"rotation", {"type", "name", "about"}},
        {"beam", {"type", "name", "lower", "length"}},
        {"hermite", {"type", "name", "z1", "z2"}},
        {"tabulated", {"type", "name", "z", "Y", "dY"}}};
    const auto it = keys.find(type);
    return it == keys.end() ? std::vector<std::string>{} : it->second;
}

} // namespace

ShapeSet load_shapes(const std::string& path) {
    // The guards of every input file: a regular file, the size limit, the nesting limit.
    const toml::table root = parse_toml_file(path);
    check_keys(root, root_keys, path, "the shapes file");
    ShapeSet set;
    set.path = path;
    set.length_unit_name = text(root, "length_unit", path, "", true);
    set.length_unit = length_unit(set.length_unit_name, path + ": length_unit");
    const double u = set.length_unit;
    set.weight_reference_z = std::numeric_limits<double>::quiet_NaN();
    if (root.get("weight_reference"))
        set.weight_reference_z =
            number(*root.get("weight_reference"),
                   at(path, *root.get("weight_reference")) + ": weight_reference") *
            u;
    const toml::array* list = root["shape"].as_array();
    if (!list || list->empty())
        throw InputError(path + ": no [[shape]] tables: no coordinates");
    std::set<std::string> names;
    auto add = [&](fem::DeflectionShape s, const std::string& where) {
        if (!names.insert(s.name).second)
            throw InputError(where + ": coordinate name '" + s.name + "' used twice");
        set.shapes.push_back(std::move(s));
    };
    for (std::size_t i = 0; i < list->size(); ++i) {
        const toml::table* t = list->get(i)->as_table();
        const std::string what = "shape " + std::to_string(i + 1);
        if (!t)
            throw InputError(at(path, *list->get(i)) + ": " + what + " must be a table");
        const std::string where = at(path, *t) + ": " + what;
        const std::string type = text(*t, "type", where, "", true);
        if (const auto keys = shape_keys(type); !keys.empty())
            check_keys(*t, keys, path, what + " (" + type + ")");
        // The name's own line in its messages ("file:line: 'name' ...").
        auto name_of = [&](const char* fallback) { return text(*t, "name", path, fallback); };
        try {
            if (type == "translation") {
                add(fem::rigid_translation(name_of("translation")), where);
            } else if (type == "rotation") {
                add(fem::rigid_rotation(length(*t, "about", path, what, u),
                                        name_of("rotation")),
                    where);
            } else if (type == "beam") {
                const double lower = length(*t, "lower", path, what, u),
                             L = length(*t, "length", path, what, u);
                const std::string prefix = name_of("beam");
                add(fem::beam_end(false, lower, L, prefix + "_u_l"), where);
                add(fem::beam_end(true, lower, L, prefix + "_u_r"), where);
            } else if (type == "hermite") {
                const double z1 = length(*t, "z1", path, what, u),
                             z2 = length(*t, "z2", path, what, u);
                for (auto& s :
                     fem::hermite_element(z1, z2, name_of("element") + "_"))
                    add(s, where);
            } else if (type == "tabulated") {
                if (!t->get("name"))
                    throw InputError(where + ": missing field 'name'");
                const std::string name = name_of("");
                const auto z = numbers(*t, "z", path, what, u);
                const auto Y = numbers(*t, "Y", path, what, 1.0);
                // Slopes per length unit in the file, per metre inside.
                std::vector<double> dY;
                if (t->get("dY"))
                    dY = numbers(*t, "dY", path, what, 1.0 / u);
                add(fem::tabulated_shape(name, z, Y, dY), where);
                set.tabulated.push_back({name, z.front(), z.back()});
            } else {
                throw InputError(where + ": unknown shape type '" + type +
                                 "' (translation, rotation, beam, hermite, tabulated)");
            }
        } catch (const std::invalid_argument& e) {
            throw InputError(where + ": " + e.what());
        }
    }
    return set;
}

} // namespace slosh::verify
