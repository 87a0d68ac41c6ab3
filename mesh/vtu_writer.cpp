#include "mesh/text_stream.hpp"
#include "mesh/vtu_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace slosh::mesh {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");
const char* byte_order() {
    return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

// Collects the appended section, each array zlib-compressed in blocks as VTK's
// vtkZLibDataCompressor writes them: a UInt64 header [number of blocks, block size, size of a
// partial last block (0 if none), compressed size of each block], then the compressed blocks.
class Appended {
  public:
    template <class T, class S> std::size_t add(const std::vector<S>& values) {
        std::string raw;
        raw.reserve(values.size() * sizeof(T));
        for (const S& v : values) {
            const T t = static_cast<T>(v);
            raw.append(reinterpret_cast<const char*>(&t), sizeof t);
        }
        const std::size_t offset = m_bytes.size();
        const std::uint64_t last = raw.size() % block_size;
        const std::uint64_t blocks = raw.size() / block_size + (last ? 1 : 0);
        std::vector<std::uint64_t> header = {blocks, block_size, last};
        std::string packed;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::size_t begin = b * block_size,
                              size = std::min<std::size_t>(block_size, raw.size() - begin);
            uLongf out = compressBound(static_cast<uLong>(size));
            std::string block(out, '\0');
            if (compress2(reinterpret_cast<Bytef*>(block.data()), &out,
                          reinterpret_cast<const Bytef*>(raw.data() + begin),
                          static_cast<uLong>(size), Z_DEFAULT_COMPRESSION) != Z_OK)
                throw std::runtime_error("vtu export: zlib compression failed");
            header.push_back(out);
            packed.append(block.data(), out);
        }
        m_bytes.append(reinterpret_cast<const char*>(header.data()),
                       header.size() * sizeof(std::uint64_t));
        m_bytes += packed;
        return offset;
    }
    const std::string& bytes() const { return m_bytes; }

  private:
    static constexpr std::uint64_t block_size = 32768; // VTK's default
    std::string m_bytes;
};

template <class T, class S>
void data_array(std::ostream& os, Appended& app, VtkEncoding enc, const char* type,
                const std::string& name, int components, const std::vector<S>& values) {
    os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (components > 1)
        os << " NumberOfComponents=\"" << components << "\"";
    if (enc == VtkEncoding::binary) {
        os << " format=\"appended\" offset=\"" << app.add<T>(values) << "\"/>\n";
        return;
    }
    os << " format=\"ascii\">\n";
    for (std::size_t i = 0; i < values.size(); ++i)
        os << +values[i] << ((i + 1) % static_cast<std::size_t>(components) == 0 ? "\n" : " ");
    os << "</DataArray>\n";
}

} // namespace

VtkEncoding vtk_encoding(const std::string& name) {
    if (name == "ascii")
        return VtkEncoding::ascii;
    if (name == "binary")
        return VtkEncoding::binary;
    throw std::invalid_argument("VTK encoding must be 'ascii' or 'binary', not '" + name + "'");
}

std::string vtu_text(const VtuGrid& g, VtkEncoding enc) {
    if (g.offsets.size() != g.types.size())
        throw std::invalid_argument("vtu export: one type per cell");
    if (!g.offsets.empty() && g.offsets.back() != static_cast<std::int64_t>(g.connectivity.size()))
        throw std::invalid_argument("vtu export: cell offsets do not match the connectivity");
    for (const auto& [name, values] : g.point_data)
        if (values.size() != g.points.size())
            throw std::invalid_argument("vtu export: array '" + name + "' has the wrong length");
    std::vector<double> xyz;
    xyz.reserve(3 * g.points.size());
    for (const auto& p : g.points)
        xyz.insert(xyz.end(), p.begin(), p.end());

    // ASCII keeps every digit of a double; binary uses single precision for the bulk arrays,
    // enough to draw them, and 32-bit indices (VTK widens them on reading).
    const bool bin = enc == VtkEncoding::binary;
    const char* real = bin ? "Float32" : "Float64";
    const char* index = bin ? "Int32" : "Int64";
    Appended app;
    slosh::mesh::TextStream os;
    os.precision(17);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
          "byte_order=\""
       << byte_order() << "\" header_type=\"UInt64\""
       << (bin ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n<UnstructuredGrid>\n";
    if (!g.field_data.empty()) {
        os << "<FieldData>\n";
        for (const auto& [name, values] : g.field_data) {
            os << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfTuples=\""
               << values.size() << "\" format=\"ascii\">\n";
            for (double v : values)
                os << v << "\n";
            os << "</DataArray>\n";
        }
        os << "</FieldData>\n";
    }
    os << "<Piece NumberOfPoints=\"" << g.points.size() << "\" NumberOfCells=\"" << g.types.size()
       << "\">\n<Points>\n";
    if (bin)
        data_array<float>(os, app, enc, real, "Points", 3, xyz);
    else
        data_array<double>(os, app, enc, real, "Points", 3, xyz);
    os << "</Points>\n<Cells>\n";
    if (bin) {
        data_array<std::int32_t>(os, app, enc, index, "connectivity", 1, g.connectivity);
        data_array<std::int32_t>(os, app, enc, index, "offsets", 1, g.offsets);
    } else {
        data_array<std::int64_t>(os, app, enc, index, "connectivity", 1, g.connectivity);
        data_array<std::int64_t>(os, app, enc, index, "offsets", 1, g.offsets);
    }
    data_array<std::uint8_t>(os, app, enc, "UInt8", "types", 1, g.types);
    os << "</Cells>\n";
    if (!g.point_data.empty()) {
        os << "<PointData>\n";
        for (const auto& [name, values] : g.point_data) {
            if (bin)
                data_array<float>(os, app, enc, real, name, 1, values);
            else
                data_array<double>(os, app, enc, real, name, 1, values);
        }
        os << "</PointData>\n";
    }
    os << "</Piece>\n</UnstructuredGrid>\n";
    if (bin)
        os << "<AppendedData encoding=\"raw\">\n_" << app.bytes() << "\n</AppendedData>\n";
    os << "</VTKFile>\n";
    return os.str();
}

} // namespace slosh::mesh
