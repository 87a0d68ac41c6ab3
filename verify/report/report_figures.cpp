// The report's figures: a gnuplot script per figure, drawn together, each placed in the
// documents with its caption; and the data columns the scripts plot, by name.
#include "verify/report/report_document.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "verify/output/figure_text.hpp"
#include "verify/output/output_error.hpp"
#include "verify/output/quoting.hpp"
#include "verify/report/html_page.hpp"

namespace slosh::verify::report_sections {

namespace {

// The gnuplot reference "($k)" to the column `name` of a data file with the given header.
std::string ref_in(const std::vector<std::string>& header, const std::string& name,
                   const char* file) {
    for (std::size_t k = 0; k < header.size(); ++k)
        if (header[k] == name)
            return "($" + std::to_string(k + 1) + ")";
    throw std::runtime_error(std::string("report: no column ") + name + " in " + file);
}

} // namespace

void Report::plot(const std::string& name, const std::string& caption, const std::string& body,
                  int key_entries) {
    // The key below the plot in two columns: the data keep the figure's width (a key beside
    // them took a third). The bottom margin holds the tic labels, the x label and the key's
    // rows (gnuplot's automatic margin lets the key cover the x label).
    constexpr int key_columns = 2, axis_lines = 4;
    const int key_rows = (key_entries + key_columns - 1) / key_columns;
    const std::string head =
        figure_terminal(FigureFormat::png) + "set output " +
        gnuplot_string("figures/" + name + ".png") +
        "\nset termoption noenhanced\nset datafile separator ','\nset key outside below center "
        "horizontal box maxcols " +
        std::to_string(key_columns) + "\nset bmargin " + std::to_string(axis_lines + key_rows) +
        "\nset grid\n";
    const fs::path gp = m_stage / "figures" / (name + ".gp");
    spit(gp, head + body + "\n");
    m_figures.push_back({name, caption, body});
}

// Every figure's gnuplot, as many at a time as the report's jobs, then checked in the
// figures' order.
void Report::draw_figures() {
    std::vector<std::string> names;
    for (const auto& f : m_figures)
        names.push_back(f.name);
    try {
        verify::draw_figures(m_stage, names, "png", m_settings.jobs);
    } catch (const OutputError& e) {
        throw OutputError(std::string("report: ") + e.what());
    }
}

void Report::figure(slosh::mesh::TextStream& h, slosh::mesh::TextStream& md,
                    const std::string& name) const {
    const auto it = std::find_if(m_figures.begin(), m_figures.end(),
                                 [&](const Figure& f) { return f.name == name; });
    if (it == m_figures.end())
        throw std::runtime_error("report: no figure " + name);
    h << figure_html(m_stage, name, "png", it->caption);
    md << "![" << name << "](figures/" << name << ".png)\n\n*" << it->caption << "*\n\n";
}

// The x axis of every figure over the fill.
std::string Report::fill_axis() const {
    return "set xlabel " + gnuplot_string("fill height h [" + m_u.l + "]") + "\n";
}

// The styles of section 4's figures: distinct colours and dash types; the table under review as
// markers at its rows (2, 3); the bands around zero (6: the FEM's discretisation error, 7: its
// geometry band, 8: the table's tolerance) shaded.
std::string Report::sweep_styles() {
    return "set style line 1 lc rgb '#1f4e79' lw 2.5 dt 1\n"
           "set style line 2 lc rgb '#d62728' pt 7 ps 0.6 lw 1\n"
           "set style line 3 lc rgb '#ff7f0e' pt 9 ps 0.6 lw 1\n"
           "set style line 4 lc rgb '#2ca02c' lw 1.5 dt 2\n"
           "set style line 5 lc rgb '#9467bd' lw 1.5 dt 4\n"
           "set style line 6 lc rgb '#8c8c8c' lw 1\n"
           "set style line 7 lc rgb '#17becf' lw 1.5 pt 6 ps 0.8\n"
           "set style line 8 lc rgb '#d62728' lw 1\n"
           "set style fill transparent solid 0.2 noborder\n";
}

// Six line styles, distinct in colour and in dash type (points for style 3).
std::string Report::six_styles() {
    return "set style line 1 lc rgb '#1f4e79' lw 2 dt 1\nset style line 2 lc rgb '#d62728' lw "
           "2 dt 2\n"
           "set style line 3 lc rgb '#2ca02c' lw 2 dt 3 pt 6 ps 0.8\nset style line 4 lc rgb "
           "'#ff7f0e' lw 2 dt 4\n"
           "set style line 5 lc rgb '#9467bd' lw 2 dt 5\nset style line 6 lc rgb '#8c564b' lw "
           "2 dt 6\n";
}

std::string Report::comparison_ref(const std::string& name) const {
    std::vector<std::string> h;
    for (const auto& c : m_columns)
        h.push_back(c.name);
    return ref_in(h, name, "data/comparison.csv");
}

std::string Report::header_of(const std::string& file) const {
    std::ifstream in(m_stage / "data" / file);
    std::string line;
    std::getline(in, line);
    return line;
}

std::string Report::csv_ref(const std::string& file, const std::string& name) const {
    std::vector<std::string> h;
    std::stringstream ss(header_of(file));
    for (std::string c; std::getline(ss, c, ',');)
        h.push_back(c);
    return ref_in(h, name, file.c_str());
}

std::string Report::row_ref(const std::string& name) const {
    return csv_ref("table_rows.csv", name);
}

std::string Report::band_ref(const std::string& name) const {
    return csv_ref("geometry_band.csv", name);
}

} // namespace slosh::verify::report_sections
