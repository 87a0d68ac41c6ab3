#pragma once
// What a gnuplot figure script really plots, found by gnuplot itself: each plot command is run
// again on the "unknown" terminal and into a table (`set table`), which lists every point of
// every curve with the values gnuplot computed from the data files, and the axes' ranges are
// printed. The checks of issue 32 read it: points beyond the axes, bands too thin to see, text
// too small to read in print. Only for scripts of single plots (no multiplot).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace slosh::test::figures {

struct Axis {
    double lo = 0, hi = 0;
    bool used() const { return lo <= hi; }
    // Beyond the axis, past the round-off of the printed data (a billionth of its span).
    bool beyond(double v) const {
        const double slack = 1e-9 * std::max(hi - lo, 1e-300);
        return v < lo - slack || v > hi + slack;
    }
};

struct Curve {
    std::string clause;              // the plot clause that drew it
    std::vector<std::string> header; // the table's columns: x y type, x y1 y2 type, ...
    std::vector<std::vector<std::string>> rows;
    bool on_y2 = false, has_key_entry = false;
};

struct Plot {
    Axis x, y, y2;
    std::vector<Curve> curves;
};

/// The clauses of a plot command (what follows "plot "), split at the commas between them: a
/// comma outside quotes and brackets followed by what starts a clause in these scripts (a
/// quoted file name, a datablock $name, a "for" loop), not the comma of "offset 0.5,0".
inline std::vector<std::string> plot_clauses(const std::string& command) {
    auto starts_clause = [&command](std::size_t at) {
        const std::size_t i = command.find_first_not_of(" \t", at);
        return i != std::string::npos &&
               (command[i] == '\'' || command[i] == '"' || command[i] == '$' ||
                command.compare(i, 4, "for ") == 0 || command.compare(i, 4, "for[") == 0);
    };
    std::vector<std::string> out;
    std::string cur;
    int depth = 0;
    char quote = 0;
    for (std::size_t i = 0; i < command.size(); ++i) {
        const char c = command[i];
        if (quote) {
            if (c == quote && !(quote == '"' && i > 0 && command[i - 1] == '\\'))
                quote = 0;
        } else if (c == '\'' || c == '"') {
            quote = c;
        } else if (c == '(' || c == '[') {
            ++depth;
        } else if (c == ')' || c == ']') {
            --depth;
        } else if (c == ',' && depth == 0 && starts_clause(i + 1)) {
            out.push_back(cur);
            cur.clear();
            continue;
        }
        cur += c;
    }
    out.push_back(cur);
    return out;
}

/// The lines of a script with its continuations ("\\\n") joined.
inline std::vector<std::string> script_lines(const std::string& script) {
    std::vector<std::string> lines;
    std::istringstream in(script);
    std::string joined;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\\') {
            joined += line.substr(0, line.size() - 1);
            continue;
        }
        lines.push_back(joined + line);
        joined.clear();
    }
    return lines;
}

/// Every plot command of `script` (run in `folder`, where its data paths lead) as gnuplot drew
/// it. `scratch` holds the tables.
inline std::vector<Plot> replay(const std::string& script, const std::filesystem::path& folder,
                                const std::filesystem::path& scratch) {
    namespace fs = std::filesystem;
    fs::create_directories(scratch);
    std::string check = "set terminal unknown\n";
    std::vector<std::vector<std::string>> clauses;
    for (const auto& line : script_lines(script)) {
        if (line.rfind("set terminal", 0) == 0 || line.rfind("set output", 0) == 0)
            continue;
        check += line + "\n";
        if (line.rfind("plot ", 0) != 0)
            continue;
        const std::size_t k = clauses.size();
        clauses.push_back(plot_clauses(line.substr(5)));
        check += "print sprintf('AXES " + std::to_string(k) +
                 " %.17g %.17g %.17g %.17g %.17g %.17g', GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, "
                 "GPVAL_Y_MAX, GPVAL_Y2_MIN, GPVAL_Y2_MAX)\nset table '" +
                 (scratch / (std::to_string(k) + ".tab")).string() + "'\nreplot\nunset table\n";
    }
    std::ofstream(scratch / "check.gp") << check;
    const std::string cmd = "cd '" + folder.string() + "' && gnuplot '" +
                            (scratch / "check.gp").string() + "' > '" + (scratch / "log").string() +
                            "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(scratch / "log").rdbuf();
    std::vector<Plot> plots(clauses.size());
    std::ifstream log(scratch / "log");
    for (std::string line; std::getline(log, line);) {
        std::istringstream in(line);
        std::string tag;
        std::size_t k;
        if (!(in >> tag) || tag != "AXES" || !(in >> k) || k >= plots.size())
            continue;
        in >> plots[k].x.lo >> plots[k].x.hi >> plots[k].y.lo >> plots[k].y.hi >> plots[k].y2.lo >>
            plots[k].y2.hi;
    }
    for (std::size_t k = 0; k < plots.size(); ++k) {
        // The curves of the clauses: a "for [i=a:b]" clause draws b - a + 1.
        std::vector<const std::string*> of_curve;
        const std::regex loop(R"(^\s*for\s*\[\s*\w+\s*=\s*(\d+)\s*:\s*(\d+)\s*\])");
        for (const auto& c : clauses[k]) {
            std::smatch m;
            const int n = std::regex_search(c, m, loop) ? std::stoi(m[2]) - std::stoi(m[1]) + 1 : 1;
            for (int i = 0; i < n; ++i)
                of_curve.push_back(&c);
        }
        std::ifstream tab(scratch / (std::to_string(k) + ".tab"));
        Curve* cur = nullptr;
        const std::regex curve_re(R"(^# Curve \d+ of \d+)");
        for (std::string line; std::getline(tab, line);) {
            if (std::regex_search(line, curve_re)) {
                plots[k].curves.emplace_back();
                cur = &plots[k].curves.back();
                const std::size_t i = plots[k].curves.size() - 1;
                if (i < of_curve.size()) {
                    cur->clause = *of_curve[i];
                    cur->on_y2 = cur->clause.find("axes x1y2") != std::string::npos;
                    cur->has_key_entry = cur->clause.find("notitle") == std::string::npos;
                }
            } else if (cur && line.rfind("# ", 0) == 0 &&
                       line.find("Curve title") == std::string::npos) {
                std::istringstream in(line.substr(2));
                cur->header.clear();
                for (std::string w; in >> w;)
                    cur->header.push_back(w);
            } else if (cur && !line.empty() && line[0] != '#') {
                std::istringstream in(line);
                std::vector<std::string> row;
                for (std::string w; in >> w;)
                    row.push_back(w);
                if (!row.empty())
                    cur->rows.push_back(row);
            }
        }
        EXPECT_EQ(plots[k].curves.size(), of_curve.size())
            << "plot " << k << ": the table's curves and the clauses do not match";
    }
    return plots;
}

/// Points of a plot with any value beyond its axes: x against the x axis, the values of y
/// (y, ylow, yhigh, y1, y2) against the curve's y axis; undefined points ("u") are not drawn.
inline int points_beyond(const Plot& p) {
    int beyond = 0;
    for (const auto& c : p.curves) {
        const Axis& y = c.on_y2 ? p.y2 : p.y;
        for (const auto& row : c.rows) {
            bool out = false, undefined = false;
            for (std::size_t i = 0; i < row.size() && i < c.header.size(); ++i) {
                const std::string& h = c.header[i];
                if (h == "type") {
                    undefined = row[i] == "u";
                    continue;
                }
                if (h != "x" && h != "y" && h != "ylow" && h != "yhigh" && h != "y1" && h != "y2")
                    continue; // a label's text, an image's colour value
                const double v = std::strtod(row[i].c_str(), nullptr);
                out |= h == "x" ? p.x.beyond(v) : y.beyond(v);
            }
            beyond += out && !undefined;
        }
    }
    return beyond;
}

/// The points a figure says lie beyond its axes: the sum of every "N of M points beyond the
/// axis" in the script.
inline int points_said_beyond(const std::string& script) {
    const std::regex re(R"((\d+) of (\d+) points beyond the axis)");
    int n = 0;
    for (auto it = std::sregex_iterator(script.begin(), script.end(), re);
         it != std::sregex_iterator(); ++it)
        n += std::stoi((*it)[1]);
    return n;
}

/// The printed size in points of every font of a script (the terminal's and each "font ',N'"),
/// for the figure printed 170 mm wide (an A4 page between 20 mm margins). pngcairo draws N
/// points at 96 dpi (N * 96/72 pixels; a 100-point 'H', 0.729 em, measured 98 pixels tall);
/// svg draws a font of N at N pixels.
inline std::vector<double> printed_font_points(const std::string& script) {
    const std::regex terminal(
        R"(set terminal (pngcairo|svg) size (\d+),(\d+)[^\n]*font 'sans,(\d+(\.\d+)?)')");
    std::smatch t;
    std::vector<double> out;
    if (!std::regex_search(script, t, terminal)) {
        ADD_FAILURE() << "no terminal with a canvas size and a font";
        return out;
    }
    constexpr double print_mm = 170, mm_per_point = 25.4 / 72;
    const double px_per_unit = t[1] == "pngcairo" ? 96.0 / 72.0 : 1.0;
    const double width = std::stod(t[2]);
    auto printed = [&](double size) {
        return size * px_per_unit * print_mm / width / mm_per_point;
    };
    out.push_back(printed(std::stod(t[4])));
    const std::regex font(R"(font ',(\d+(\.\d+)?)')");
    for (auto it = std::sregex_iterator(script.begin(), script.end(), font);
         it != std::sregex_iterator(); ++it)
        out.push_back(printed(std::stod((*it)[1])));
    return out;
}

} // namespace slosh::test::figures
