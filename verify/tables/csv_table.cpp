#include "verify/tables/csv_table.hpp"

#include "verify/cases/input_file.hpp"
#include "verify/cases/plain_text.hpp"
#include "verify/cases/units.hpp"

namespace slosh::verify {

std::size_t CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    std::string known;
    for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
    throw InputError(path + ": no column '" + name + "' (columns: " + known + ")");
}

bool CsvTable::number(std::size_t row, std::size_t col, double& value, std::string& why) const {
    const std::string& text = rows.at(row).at(col);
    const NumberStatus s = read_number(text, value);
    if (s == NumberStatus::ok)
        return true;
    why = "line " + std::to_string(lines.at(row)) + ", column '" + header.at(col) + "': '" + text +
          "' " + describe(s);
    return false;
}

double CsvTable::number(std::size_t row, std::size_t col) const {
    double v = 0;
    std::string why;
    if (!number(row, col, v, why))
        throw InputError(path + ": " + why);
    return v;
}

CsvTable read_csv(const std::string& path) {
    const std::string text = read_input_file(path);
    CsvTable t;
    t.path = path;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false, any = false;
    int line = 1, record_line = 1;
    auto end_record = [&] {
        record.push_back(field);
        field.clear();
        // A cell is one printable line: a NUL would cut a message, a line break a record of a
        // CSV written back.
        for (std::size_t k = 0; k < record.size(); ++k)
            plain_text(record[k], path + ":" + std::to_string(record_line),
                       "field " + std::to_string(k + 1));
        if (t.header.empty()) {
            t.header = record;
        } else {
            if (record.size() != t.header.size())
                throw InputError(path + ":" + std::to_string(record_line) + ": " + std::to_string(record.size()) +
                                 " fields, the header has " + std::to_string(t.header.size()));
            t.rows.push_back(record);
            t.lines.push_back(record_line);
        }
        record.clear();
        any = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
                else quoted = false;
            } else {
                if (c == '\n') ++line;
                field += c;
            }
            continue;
        }
        if (c == '"') quoted = true, any = true;
        else if (c == ',') record.push_back(field), field.clear(), any = true;
        else if (c == '\r') continue;
        else if (c == '\n') {
            if (any || !field.empty()) end_record();
            ++line;
            record_line = line;
        } else field += c, any = true;
    }
    if (quoted) throw InputError(path + ":" + std::to_string(record_line) + ": unbalanced quote");
    if (any || !field.empty()) end_record();
    if (t.header.empty()) throw InputError(path + ": empty file (no header row)");
    return t;
}

} // namespace slosh::verify
