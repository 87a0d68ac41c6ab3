// Every Markdown table of README.md, tables/README.md and docs/*.md renders as the table it is
// written as (GitHub-flavoured Markdown): a strict scanner, since a renderer silently pads or
// truncates a row of the wrong width and turns the rows after a blank line into a paragraph.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Cells of a table line: split at the pipes that are not escaped (GFM splits at a pipe inside a
// code span too, so a literal one must be written \| there as well), outer pipes dropped.
int cell_count(const std::string& line) {
    std::string s = line;
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r'))
        s.pop_back();
    std::size_t begin = s.find_first_not_of(' ');
    if (begin == std::string::npos)
        return 0;
    s = s.substr(begin);
    int pipes = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i] == '\\')
            ++i;
        else if (s[i] == '|')
            ++pipes;
    const bool leading = s.front() == '|';
    const bool trailing = s.size() > 1 && s.back() == '|' && s[s.size() - 2] != '\\';
    return pipes + 1 - leading - trailing;
}

bool is_table_line(const std::string& line) {
    const auto begin = line.find_first_not_of(' ');
    return begin != std::string::npos && begin < 4 && line[begin] == '|';
}

bool is_delimiter_row(const std::string& line) {
    if (!is_table_line(line))
        return false;
    bool dash = false;
    for (char c : line)
        if (c == '-')
            dash = true;
        else if (c != '|' && c != ':' && c != ' ' && c != '\r')
            return false;
    return dash;
}

// Problems of one document, each "file:line: what".
std::vector<std::string> table_problems(const fs::path& file, int* tables) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    std::vector<std::string> problems;
    auto problem = [&](std::size_t i, const std::string& what) {
        problems.push_back(file.filename().string() + ":" + std::to_string(i + 1) + ": " + what);
    };
    bool fenced = false;
    int columns = 0; // of the table the previous line belongs to; 0 outside a table
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& line = lines[i];
        if (line.find_first_not_of(' ') != std::string::npos &&
            line.compare(line.find_first_not_of(' '), 3, "```") == 0) {
            fenced = !fenced, columns = 0;
            continue;
        }
        if (fenced)
            continue;
        if (!is_table_line(line)) {
            columns = 0;
            continue;
        }
        if (columns > 0) {
            if (cell_count(line) != columns)
                problem(i, "row of " + std::to_string(cell_count(line)) + " cells in a table of " +
                               std::to_string(columns) + " columns");
            continue;
        }
        // A table starts here: a header row and a delimiter row of the same width.
        if (i + 1 < lines.size() && is_delimiter_row(lines[i + 1])) {
            columns = cell_count(line);
            if (cell_count(lines[i + 1]) != columns)
                problem(i + 1, "delimiter row of " + std::to_string(cell_count(lines[i + 1])) +
                                   " cells under a header of " + std::to_string(columns));
            ++*tables;
            ++i;
            continue;
        }
        const bool after_blank = i > 0 && lines[i - 1].find_first_not_of(' ') == std::string::npos;
        problem(i, after_blank ? "table row after a blank line (it ends the table above, and the "
                                 "row renders as a paragraph)"
                               : "table row without a header and delimiter row");
    }
    return problems;
}

std::vector<fs::path> documents() {
    const fs::path root(SLOSH_SOURCE_DIR);
    std::vector<fs::path> files{root / "README.md", root / "tables" / "README.md"};
    for (const auto& e : fs::directory_iterator(root / "docs"))
        if (e.path().extension() == ".md")
            files.push_back(e.path());
    return files;
}

} // namespace

TEST(DocsTables, EveryTableHasOneColumnCount) {
    int tables = 0;
    std::vector<std::string> problems;
    for (const auto& f : documents())
        for (const auto& p : table_problems(f, &tables))
            problems.push_back(p);
    EXPECT_GE(tables, 20); // the scanner finds the documents' tables at all
    for (const auto& p : problems)
        ADD_FAILURE() << p;
}

// The scanner itself: each kind of break is found, a correct table passes.
TEST(DocsTables, ScannerFindsEachBreak) {
    const fs::path dir = fs::temp_directory_path() / "slosh_docs_tables_test";
    fs::create_directories(dir);
    auto problems_of = [&](const std::string& text) {
        const fs::path f = dir / "t.md";
        std::ofstream(f) << text;
        int tables = 0;
        return table_problems(f, &tables);
    };
    EXPECT_TRUE(problems_of("| a | b |\n| --- | --- |\n| `x\\|y` | 2 |\n\ntext\n").empty());
    EXPECT_TRUE(problems_of("```\n| not | a table\n```\n").empty());
    EXPECT_EQ(problems_of("| a | b |\n| --- | --- |\n| 1 | 2 | 3 |\n").size(), 1u);
    EXPECT_EQ(problems_of("| a | b |\n| --- | --- |\n| 1 |\n").size(), 1u);
    EXPECT_EQ(problems_of("| a | b |\n| --- |\n| 1 | 2 |\n").size(), 1u);
    EXPECT_EQ(problems_of("| a | b |\n| --- | --- |\n| 1 | 2 |\n\n| 3 | 4 |\n").size(), 1u);
    // a pipe in a code span splits the cell unless escaped
    EXPECT_EQ(problems_of("| a | b |\n| --- | --- |\n| `x|y` | 2 |\n").size(), 1u);
    fs::remove_all(dir);
}
