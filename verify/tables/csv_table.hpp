#pragma once
// A CSV file with a header row (RFC 4180 quoting), as read from tables/.
#include <map>
#include <string>
#include <vector>

namespace slosh::verify {

struct CsvTable {
    std::string path;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<int> lines; // file line of each row

    /// Column index by name; throws InputError naming the file and the known columns.
    std::size_t column(const std::string& name) const;

    /// The whole field of row `row` (0-based) in column `col` read strictly as a finite number;
    /// on failure returns false and sets `why` to "line L, column 'name': 'text' is not a number".
    bool number(std::size_t row, std::size_t col, double& value, std::string& why) const;
    /// As above; throws InputError "path:line: column 'name': 'text' is not a number".
    double number(std::size_t row, std::size_t col) const;
};

/// Reads a CSV file (at most max_input_file_bytes, a UTF-8 byte-order mark skipped); throws
/// InputError "path:line: problem" on unbalanced quotes or ragged rows.
CsvTable read_csv(const std::string& path);

} // namespace slosh::verify
