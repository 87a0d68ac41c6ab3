#pragma once
// The canvas and the text sizes of every figure slosh draws with gnuplot (the report's PNGs, the
// vehicle report's and the flight chart's SVGs, `profile --plot`): text that stays readable in
// print. A figure printed across an A4 page's text width (170 mm between 20 mm margins) at the
// canvas width below shows its smallest text at 7 pt or more, its ordinary text at 8 pt.
//   pngcairo draws a font of N points N * 96/72 pixels tall (measured: a 100-point 'H' is 98
//   pixels, DejaVu Sans' capital height being 0.729 em); svg draws a font of N at N pixels. One
//   pixel of a 960-pixel canvas printed 170 mm wide is 0.177 mm, 0.502 pt.
#include <string>

namespace slosh::verify {

enum class FigureFormat { png, svg };

/// Pixels of every figure's canvas (a panel's, for figures of several panels).
inline constexpr int figure_width = 960, figure_height = 600;

/// Font size, in the terminal's unit, of the figure's ordinary text (axes, legend) and of its
/// small text (labels on the data, notes, titles of several lines).
int figure_font_size(FigureFormat format, bool small = false);

/// "font ',N'" of the small or the ordinary text, for a label, a title or a key.
std::string figure_font(FigureFormat format, bool small = false);

/// The terminal line ("set terminal pngcairo size 960,600 font 'sans,12'\n"); `dynamic`: an SVG
/// that scales with the page (the flight chart).
std::string figure_terminal(FigureFormat format, int width = figure_width,
                            int height = figure_height, bool dynamic = false);

/// Characters of running text that fit in `fraction` of a canvas `width` pixels wide in the
/// small font (DejaVu Sans: 0.6 em per character on average, digits and capitals included).
int figure_text_columns(FigureFormat format, double fraction, int width = figure_width);

} // namespace slosh::verify
