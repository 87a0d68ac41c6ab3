#include "verify/cases/toml_file.hpp"

#include <algorithm>
#include <cctype>

#include "verify/cases/input_file.hpp"
#include "verify/cases/nearest_name.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {

bool in_bare_run(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' ||
           c == ':';
}

// Throws when a line holds a key with more than max_toml_key_depth parts. A dot outside strings
// and comments separates key parts, except the one dot of a number (digits on both sides, no
// other dot in the same bare run: 1.5, 1979-05-27T07:32:00.5).
void check_key_depth(const std::string& text, const std::string& path) {
    int line = 1, dots = 0;
    bool run_has_dot = false;
    char prev = '\n';
    auto fail = [&] {
        throw InputError(path + ":" + std::to_string(line) +
                         ": a key or table header nested deeper than " +
                         std::to_string(max_toml_key_depth) +
                         " levels: refused before parsing (no slosh input nests keys that deep)");
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line, dots = 0, run_has_dot = false, prev = c;
            continue;
        }
        if (c == '#') { // comment to the end of the line
            while (i + 1 < text.size() && text[i + 1] != '\n')
                ++i;
            continue;
        }
        if (c == '"' || c == '\'') {
            const bool multi = text.compare(i, 3, std::string(3, c)) == 0;
            const std::string close = multi ? std::string(3, c) : std::string(1, c);
            std::size_t j = i + close.size();
            for (; j < text.size(); ++j) {
                if (c == '"' && text[j] == '\\') {
                    ++j;
                    continue;
                }
                if (text[j] == '\n') {
                    if (!multi)
                        break; // unterminated: toml++ reports it
                    ++line;
                }
                if (text.compare(j, close.size(), close) == 0)
                    break;
            }
            i = std::min(text.size(), j + close.size()) - 1;
            if (i < text.size() && text[i] == '\n')
                --i; // the newline ends the line above
            run_has_dot = false, prev = c;
            continue;
        }
        if (c == '.') {
            const bool numeric = std::isdigit(static_cast<unsigned char>(prev)) &&
                                 i + 1 < text.size() &&
                                 std::isdigit(static_cast<unsigned char>(text[i + 1]));
            if (!numeric || run_has_dot)
                if (++dots >= max_toml_key_depth)
                    fail();
            run_has_dot = true;
        } else if (!in_bare_run(c)) {
            run_has_dot = false;
        }
        if (c != ' ' && c != '\t')
            prev = c;
    }
}

} // namespace

toml::table parse_toml_file(const std::string& path) {
    const std::string text = read_input_file(path);
    check_key_depth(text, path);
    try {
        return toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        const auto& s = e.source();
        if (s.begin.line == 0)
            throw InputError(path + ": " + std::string(e.description()));
        throw InputError(path + ":" + std::to_string(s.begin.line) + ": " +
                         std::string(e.description()));
    }
}

void check_keys(const toml::table& t, const std::vector<std::string>& known,
                const std::string& path, const std::string& what) {
    for (const auto& [key, value] : t) {
        const std::string k(key.str());
        if (std::find(known.begin(), known.end(), k) != known.end())
            continue;
        const auto line =
            key.source().begin.line ? key.source().begin.line : value.source().begin.line;
        throw InputError(path + ":" + std::to_string(line) + ": unknown key '" + k + "' in " +
                         what + " (did you mean '" + nearest_name(k, known) + "'?)");
    }
}

} // namespace slosh::verify
