#pragma once
// Outputs that appear whole or not at all.
#include <string>
#include <vector>

namespace slosh::verify {

/// The output files of one command, written together by commit(): every regular file is first
/// staged as a temporary beside it, and only when all are staged are they renamed into place,
/// so a failure leaves every output as it was. A symbolic link is followed (its target is
/// written, the link stays); a character device or FIFO (/dev/null, a pipe) is written
/// directly. Throws OutputError naming the path.
class OutputFiles {
  public:
    void add(std::string path, std::string content);
    void commit();

  private:
    std::vector<std::pair<std::string, std::string>> m_files;
};

/// One output file, as OutputFiles.
void write_file_atomic(const std::string& path, const std::string& content);

} // namespace slosh::verify
