#include "verify/cases/plain_text.hpp"

#include <cstdio>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {

constexpr unsigned char first_printable = 0x20, delete_character = 0x7f;
// UTF-8 writes U+0080..U+00BF as C2 80..C2 BF; U+0080..U+009F are the C1 controls.
constexpr unsigned char utf8_c1_lead = 0xc2, utf8_c1_first = 0x80, utf8_c1_last = 0x9f;

} // namespace

std::size_t find_control_character(std::string_view s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c < first_printable || c == delete_character)
            return i;
        if (c == utf8_c1_lead && i + 1 < s.size()) {
            const auto next = static_cast<unsigned char>(s[i + 1]);
            if (next >= utf8_c1_first && next <= utf8_c1_last)
                return i;
        }
    }
    return std::string_view::npos;
}

std::string plain_text(std::string s, const std::string& where, const std::string& what) {
    const std::size_t at = find_control_character(s);
    if (at == std::string_view::npos)
        return s;
    char code[16];
    std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(s[at]));
    throw InputError(where + ": " + what + " holds a control character (byte " + code +
                     " at character " + std::to_string(at + 1) +
                     "): names and texts must be one printable line");
}

} // namespace slosh::verify
