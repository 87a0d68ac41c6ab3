#include "verify/cases/shapes_file.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "verify/cases/toml_fields.hpp"

namespace slosh::verify {

using namespace toml_fields;

namespace {

double length(const toml::table& t, const char* key, const std::string& path,
              const std::string& what, double u) {
    const toml::node* n = t.get(key);
    if (!n)
        throw InputError(at(path, t) + ": " + what + ": missing field '" + key + "'");
    return number(*n, at(path, *n) + ": " + what + ": " + key) * u;
}

} // namespace

ShapeSet load_shapes(const std::string& path) {
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        const auto& s = e.source();
        if (s.begin.line == 0)
            throw InputError(path + ": " + std::string(e.description()));
        throw InputError(path + ":" + std::to_string(s.begin.line) + ": " +
                         std::string(e.description()));
    }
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
        try {
            if (type == "translation") {
                add(fem::rigid_translation(text(*t, "name", where, "translation")), where);
            } else if (type == "rotation") {
                add(fem::rigid_rotation(length(*t, "about", path, what, u),
                                        text(*t, "name", where, "rotation")),
                    where);
            } else if (type == "beam") {
                const double lower = length(*t, "lower", path, what, u),
                             L = length(*t, "length", path, what, u);
                const std::string prefix = text(*t, "name", where, "beam");
                add(fem::beam_end(false, lower, L, prefix + "_u_l"), where);
                add(fem::beam_end(true, lower, L, prefix + "_u_r"), where);
            } else if (type == "hermite") {
                const double z1 = length(*t, "z1", path, what, u),
                             z2 = length(*t, "z2", path, what, u);
                for (auto& s :
                     fem::hermite_element(z1, z2, text(*t, "name", where, "element") + "_"))
                    add(s, where);
            } else if (type == "tabulated") {
                const std::string name = text(*t, "name", where, "", true);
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
