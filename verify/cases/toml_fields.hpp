#pragma once
// Reading TOML input fields with their source line in every error (case and shapes files).
#include <toml++/toml.h>

#include <cmath>
#include <string>
#include <vector>

#include "verify/cases/plain_text.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify::toml_fields {

inline std::string at(const std::string& path, const toml::node& n) {
    const auto& s = n.source();
    return path + ":" + std::to_string(s.begin.line);
}

inline double number(const toml::node& n, const std::string& where) {
    if (auto v = n.value<double>()) {
        if (!std::isfinite(*v))
            throw InputError(where + ": value is not finite");
        return *v;
    }
    throw InputError(where + ": expected a number");
}

inline std::vector<double> numbers(const toml::table& t, const char* key, const std::string& path,
                                   const std::string& what, double unit) {
    const toml::node* n = t.get(key);
    if (!n)
        throw InputError(at(path, t) + ": " + what + ": missing field '" + key + "'");
    const toml::array* a = n->as_array();
    if (!a || a->empty())
        throw InputError(at(path, *n) + ": " + what + ": '" + key + "' must be a non-empty array");
    std::vector<double> v;
    for (std::size_t i = 0; i < a->size(); ++i)
        v.push_back(number(*a->get(i), at(path, *n) + ": " + what + ": " + key + "[" +
                                           std::to_string(i) + "]") *
                    unit);
    return v;
}

/// A string field (or `fallback` when it is absent), one printable line: names reach gnuplot,
/// CSV, HTML and NASTRAN outputs.
inline std::string text(const toml::table& t, const char* key, const std::string& path,
                        const std::string& fallback, bool required = false) {
    const toml::node* n = t.get(key);
    if (!n) {
        if (required)
            throw InputError(path + ": missing field '" + std::string(key) + "'");
        return plain_text(fallback, path, "'" + std::string(key) + "'");
    }
    auto s = n->value<std::string>();
    if (!s)
        throw InputError(at(path, *n) + ": '" + key + "' must be a string");
    return plain_text(*s, at(path, *n), "'" + std::string(key) + "'");
}

} // namespace slosh::verify::toml_fields
