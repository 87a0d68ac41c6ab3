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
};

/// Reads a CSV file; throws InputError "path:line: problem" on unbalanced quotes or ragged rows.
CsvTable read_csv(const std::string& path);

} // namespace slosh::verify
