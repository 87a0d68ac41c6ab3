#pragma once
// A complete NASTRAN deck as the tests read it: INCLUDE lines replaced by their files, the
// executive control (SOL 103), the case control (the matrices and MPC set selected) and the bulk
// data (nastran_reader.hpp), for the tests' model (nastran_model.hpp).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nastran_model.hpp"
#include "nastran_reader.hpp"

namespace slosh::test {

/// A deck's text with every "INCLUDE 'file'" line replaced by the file's text (relative paths
/// from `dir`); throws when a file cannot be read.
inline std::string nastran_expand_includes(const std::string& text,
                                           const std::filesystem::path& dir) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
        if (line.rfind("INCLUDE", 0) == 0) {
            const auto a = line.find('\''), b = line.rfind('\'');
            if (a == std::string::npos || b <= a)
                throw std::runtime_error("INCLUDE without a quoted file name: " + line);
            const std::filesystem::path p = dir / line.substr(a + 1, b - a - 1);
            std::ifstream f(p);
            if (!f)
                throw std::runtime_error("INCLUDE: cannot read " + p.string());
            std::stringstream s;
            s << f.rdbuf();
            out += nastran_expand_includes(s.str(), p.parent_path());
            continue;
        }
        out += line + "\n";
    }
    return out;
}

/// A complete deck (executive control with SOL 103, CEND, case control, BEGIN BULK, bulk data,
/// ENDDATA): its case control and its bulk data. Case control lines other than TITLE, ECHO,
/// METHOD, SPC, MPC, M2GG, K2GG, DISPLACEMENT, SUBCASE and comments are refused.
struct NastranDeck {
    CaseControl control;
    BulkData bulk;
    std::string title;
};

inline std::vector<std::string> nastran_names(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream s(list);
    std::string item;
    while (std::getline(s, item, ','))
        out.push_back(bulk_trim(item));
    return out;
}

inline NastranDeck read_nastran_deck(const std::string& text) {
    NastranDeck d;
    std::istringstream in(text);
    std::string line, bulk;
    enum { executive, control, data, done } part = executive;
    bool sol103 = false;
    while (std::getline(in, line)) {
        const std::string t = bulk_trim(line);
        if (part == executive) {
            if (t == "SOL 103")
                sol103 = true;
            else if (t == "CEND")
                part = control;
            else if (!t.empty() && t[0] != '$')
                throw std::runtime_error("executive control: unknown line '" + t + "'");
            continue;
        }
        if (part == control) {
            if (t == "BEGIN BULK") {
                part = data;
                continue;
            }
            if (t.empty() || t[0] == '$')
                continue;
            const auto eq = t.find('=');
            const std::string key = bulk_trim(t.substr(0, eq));
            const std::string value = eq == std::string::npos ? "" : bulk_trim(t.substr(eq + 1));
            if (key == "M2GG")
                d.control.m2gg = nastran_names(value);
            else if (key == "K2GG")
                d.control.k2gg = nastran_names(value);
            else if (key == "MPC")
                d.control.mpc = std::stoi(value);
            else if (key == "TITLE")
                d.title = value;
            else if (key != "ECHO" && key != "METHOD" && key != "DISPLACEMENT" &&
                     key.rfind("SUBCASE", 0) != 0)
                throw std::runtime_error("case control: unknown line '" + t + "'");
            continue;
        }
        if (part == data) {
            if (t == "ENDDATA") {
                part = done;
                continue;
            }
            bulk += line + "\n";
            continue;
        }
        if (!t.empty())
            throw std::runtime_error("text after ENDDATA: '" + t + "'");
    }
    if (!sol103 || part != done)
        throw std::runtime_error(
            "not a complete SOL 103 deck (SOL 103, CEND, BEGIN BULK, ENDDATA)");
    d.bulk = read_bulk(bulk);
    return d;
}

} // namespace slosh::test
