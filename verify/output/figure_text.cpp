#include "verify/output/figure_text.hpp"

#include <cmath>

namespace slosh::verify {

namespace {

// Sizes for 8 pt and 7 pt in print at figure_width (see the header): pngcairo 12 and 11 points
// (8.0 and 7.4 pt), svg 16 and 14 pixels (8.0 and 7.0 pt).
constexpr int png_text = 12, png_small = 11, svg_text = 16, svg_small = 14;
constexpr double png_pixels_per_point = 96.0 / 72.0;
constexpr double em_per_character = 0.6;

} // namespace

int figure_font_size(FigureFormat format, bool small) {
    if (format == FigureFormat::png)
        return small ? png_small : png_text;
    return small ? svg_small : svg_text;
}

std::string figure_font(FigureFormat format, bool small) {
    return "font '," + std::to_string(figure_font_size(format, small)) + "'";
}

std::string figure_terminal(FigureFormat format, int width, int height, bool dynamic) {
    const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
    const std::string font = " font 'sans," + std::to_string(figure_font_size(format)) + "'";
    if (format == FigureFormat::png)
        return "set terminal pngcairo" + size + font + "\n";
    return "set terminal svg" + size + (dynamic ? " dynamic" : "") + font + "\n";
}

int figure_text_columns(FigureFormat format, double fraction, int width) {
    const double em =
        figure_font_size(format, true) * (format == FigureFormat::png ? png_pixels_per_point : 1.0);
    return static_cast<int>(std::floor(fraction * width / (em_per_character * em)));
}

} // namespace slosh::verify
