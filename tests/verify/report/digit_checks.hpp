#pragma once
// Checks of how a document prints its numbers (verify/output/number_text's rules), as a reader
// reads them: running text without exponents, five-digit numbers with thousands separators,
// value and error bar rounded together, plurals.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace slosh::test {

/// The decimals of a printed number ("0.00078": 5, "806553": 0).
inline int printed_decimals(const std::string& s) {
    const auto dot = s.find('.');
    return dot == std::string::npos ? 0 : static_cast<int>(s.size() - dot - 1);
}

/// Significant digits of a printed error bar ("0.0000020": 2, "1.4": 2, "40": 2).
inline int printed_significant(const std::string& s) {
    std::string digits;
    for (char c : s)
        if (std::isdigit(static_cast<unsigned char>(c)))
            digits += c;
    const auto first = digits.find_first_not_of('0');
    if (first == std::string::npos)
        return 0;
    if (s.find('.') == std::string::npos) // an integer: its trailing zeros are places, not digits
        digits.erase(digits.find_last_not_of('0') + 1);
    return static_cast<int>(digits.size() - first);
}

/// Significant digits of a printed value, its trailing zeros counted ("0.49551800": 8).
inline int value_significant(const std::string& s) {
    std::string digits;
    for (char c : s)
        if (std::isdigit(static_cast<unsigned char>(c)))
            digits += c;
    const auto first = digits.find_first_not_of('0');
    return first == std::string::npos ? 0 : static_cast<int>(digits.size() - first);
}

/// Every "value ± error" of `text` (± as in the text: "±" or "&plusmn;"): the error has at most
/// two significant digits, and value and error end at the same decimal place. Returns how many
/// pairs were read.
inline int expect_consistent_pairs(const std::string& text, const std::string& pm,
                                   const std::string& what) {
    const std::regex pair("(-?[0-9][0-9,]*(?:\\.[0-9]+)?) " + pm +
                          " (<|&lt;)?([0-9]+(?:\\.[0-9]+)?)");
    int n = 0;
    for (std::sregex_iterator m(text.begin(), text.end(), pair), stop; m != stop; ++m, ++n) {
        const std::string value = (*m)[1], error = (*m)[3];
        const bool below = (*m)[2].matched;
        EXPECT_EQ(printed_decimals(value), printed_decimals(error)) << what << ": " << (*m)[0];
        if (!below)
            EXPECT_LE(printed_significant(error), 2) << what << ": " << (*m)[0];
        else // "<0.00000001": one unit of the value's last digit
            EXPECT_EQ(printed_significant(error), 1) << what << ": " << (*m)[0];
        // A value has at most 8 significant digits (number_text's max_value_digits).
        EXPECT_LE(value_significant(value), 8) << what << ": " << (*m)[0];
    }
    return n;
}

/// Running text without exponents ("1.506e+04"), without five-digit numbers lacking thousands
/// separators ("15060 lbf"), and without "1 rows"-style plurals.
inline void expect_plain_prose(const std::string& prose, const std::string& what) {
    static const std::regex exponent("[0-9]\\.?[0-9]*[eE][-+]?[0-9]+");
    static const std::regex unseparated("(^|[^0-9.,#_a-zA-Z])([0-9]{5,})(?![0-9])");
    static const std::regex one_plural("(^|[^0-9.,])1 ([a-z]+s)\\b");
    // English words ending in s after "1" that are not plurals.
    static const std::vector<std::string> not_plural = {"is", "was",  "has",   "does", "its",
                                                        "as", "plus", "minus", "this", "thus"};
    std::smatch m;
    for (auto it = prose.cbegin(); std::regex_search(it, prose.cend(), m, exponent);
         it = m[0].second)
        ADD_FAILURE() << what << ": exponent in running text: "
                      << std::string(std::max(prose.cbegin(), m[0].first - 60),
                                     std::min(prose.cend(), m[0].second + 20));
    for (auto it = prose.cbegin(); std::regex_search(it, prose.cend(), m, unseparated);
         it = m[0].second)
        // A document's number ("NSTS 08209") is a name, not a quantity.
        if (std::string(std::max(prose.cbegin(), m[2].first - 5), m[2].first) != "NSTS ")
            ADD_FAILURE() << what << ": no thousands separator: "
                          << std::string(std::max(prose.cbegin(), m[2].first - 60),
                                         std::min(prose.cend(), m[2].second + 20));
    for (auto it = prose.cbegin(); std::regex_search(it, prose.cend(), m, one_plural);
         it = m[0].second)
        if (std::find(not_plural.begin(), not_plural.end(), m[2].str()) == not_plural.end())
            ADD_FAILURE() << what << ": plural after 1: "
                          << std::string(std::max(prose.cbegin(), m[0].first - 60),
                                         std::min(prose.cend(), m[0].second + 20));
}

/// The running text of a Markdown document: its paragraphs and list items, without tables,
/// code blocks and image lines.
inline std::string markdown_prose(const std::string& md) {
    std::string out;
    std::istringstream in(md);
    bool code = false;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("```")) {
            code = !code;
            continue;
        }
        if (code || line.starts_with("|") || line.starts_with("![") || line.starts_with("#"))
            continue;
        out += line + "\n";
    }
    return out;
}

} // namespace slosh::test
