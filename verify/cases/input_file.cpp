#include "verify/cases/input_file.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "verify/cases/units.hpp"

namespace slosh::verify {

namespace {
constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

std::string megabytes(std::size_t bytes) {
    return std::to_string(bytes >> 20) + " MiB";
}
} // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st))
        throw InputError(path + ": cannot open file (no such file)");
    if (fs::is_directory(st))
        throw InputError(path + ": is a directory, not a file");
    if (!fs::is_regular_file(st))
        throw InputError(path +
                         ": not a regular file (a device, FIFO or socket cannot be read as input)");
    const auto size = fs::file_size(path, ec);
    if (!ec && size > max_bytes)
        throw InputError(path + ": file of " + std::to_string(size) +
                         " bytes is larger than the limit of " + megabytes(max_bytes) +
                         " for input files");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path + ": cannot open file (permission denied?)");
    // Read in chunks up to one byte past the limit: the file may grow while it is read.
    constexpr std::size_t chunk = 1 << 16;
    std::string text;
    char buf[chunk];
    while (text.size() <= max_bytes && in.read(buf, chunk).gcount() > 0)
        text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (in.bad())
        throw InputError(path + ": read error");
    if (text.size() > max_bytes)
        throw InputError(path + ": file is larger than the limit of " + megabytes(max_bytes) +
                         " for input files");
    if (text.starts_with(utf8_bom))
        text.erase(0, utf8_bom.size());
    return text;
}

} // namespace slosh::verify
