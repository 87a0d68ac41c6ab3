#pragma once
// VTK XML unstructured grids (.vtu), ASCII or binary. Binary output is VTK's appended raw
// encoding, zlib-compressed (UInt64 headers): single-precision points and point data, 32-bit
// connectivity; field data (a handful of per-file numbers) stays ASCII at full precision.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace slosh::mesh {

enum class VtkEncoding { ascii, binary };

/// Parses "ascii" or "binary"; throws std::invalid_argument otherwise.
VtkEncoding vtk_encoding(const std::string& name);

struct VtuGrid {
    std::vector<std::array<double, 3>> points;
    std::vector<std::int64_t> connectivity; // all cells' point indices, cell after cell
    std::vector<std::int64_t> offsets;      // end of each cell in `connectivity`
    std::vector<std::uint8_t> types;        // VTK cell type of each cell
    /// One value per point.
    std::vector<std::pair<std::string, std::vector<double>>> point_data;
    /// Values for the whole data set (one tuple each), e.g. a mode's frequency.
    std::vector<std::pair<std::string, std::vector<double>>> field_data;
};

/// VTK cell types used here (VTK's vtkCellType.h).
inline constexpr std::uint8_t vtk_triangle = 5, vtk_wedge = 13, vtk_quadratic_triangle = 22,
                              vtk_lagrange_triangle = 69;

/// The .vtu text (binary data in the appended section when `encoding` is binary). Throws
/// std::invalid_argument when an array's length does not match the grid.
std::string vtu_text(const VtuGrid& grid, VtkEncoding encoding);

} // namespace slosh::mesh
