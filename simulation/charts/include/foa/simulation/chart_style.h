// The look of the chart kit, shared by every picture drawn on a Canvas
// (canvas.h): the colours, the page layout, and the 1-2-5 axis ticks. A
// picture of its own uses them to match the others; the tests read them to
// know where and in which colour things are drawn.
//
//   const Ticks y = NiceAxis(0.0, 9.0, 8);   // {0, 2, 4, 6, 8, 10}, step 2
//   canvas.SetColour(PaletteColour(series_index));
//
// Layout (pixels for PNG, points for SVG), the same for every picture (the
// line chart, the histograms, the scene snapshot):
//
//   +--------------------------------------------------+
//   |                  title (top band)                |
//   |      +----------------------------+              |
//   | tick |                            |  legend, or  |
//   | labels           plot             |  the panels' |
//   |      |                            |  labels      |
//   |      +----------------------------+              |
//   |         tick labels, axis label                  |
//   +--------------------------------------------------+
//
//   plot rectangle = [f kPlotLeft, W - f kPlotRight] x [f kPlotTop, H - f kPlotBottom],
//   f = min(1, W / kFullLayoutWidth, H / kFullLayoutHeight)
//
// so pictures at least 600 x 450 have exactly these margins and smaller ones
// shrink them in proportion.
//
// Warnings:
//  1. Colour channels are in [0, 1], as cairo takes them.
//  2. Ticks stop at 1001 values: where doubles run out of digits (a span
//     near 1e16 of a few units) the multiples no longer count up one by one.
#pragma once

#include <vector>

namespace foa::simulation {

struct Rgb {
  double r = 0.0;  // each in [0, 1]
  double g = 0.0;
  double b = 0.0;
};

inline constexpr Rgb kBackgroundColour{1.0, 1.0, 1.0};
inline constexpr Rgb kInkColour{0.13, 0.13, 0.13};   // text, crosses, outlines
inline constexpr Rgb kAxisColour{0.55, 0.55, 0.55};  // the plot's frame
inline constexpr Rgb kGridColour{0.89, 0.89, 0.89};  // grid lines at the ticks

// Colour of series, panel or target `index` (>= 0): ten distinct hues,
// repeated after the tenth.
Rgb PaletteColour(int index);

inline constexpr double kPlotLeft = 64.0;
inline constexpr double kPlotRight = 170.0;  // the legend column
inline constexpr double kPlotTop = 44.0;
inline constexpr double kPlotBottom = 52.0;
inline constexpr double kFullLayoutWidth = 600.0;
inline constexpr double kFullLayoutHeight = 450.0;
// Tick labels, 11 px below the plot (x) or 5 px left of it (y).
inline constexpr double kTickFontSize = 10.0;

// Axis ticks: `step` is 1, 2 or 5 times a power of ten; `values` are its
// multiples, ascending.
struct Ticks {
  double step = 1.0;
  std::vector<double> values;
};

// The smallest 1-2-5 step that cuts [low, high] into at most max_intervals
// (>= 1) intervals, and its multiples inside [low, high]. An empty or
// non-finite span is taken as [low, low + 1] ([0, 1] when low is not finite).
// E.g. NiceTicks(0, 9, 8): step 1 gives 9 intervals, step 2 gives 4.5, so
// {0, 2, 4, 6, 8}.
Ticks NiceTicks(double low, double high, int max_intervals);

// NiceTicks with [low, high] first widened to multiples of the step, so the
// first and last values are the ends of the axis: NiceAxis(0, 9, 8) is
// {0, 2, 4, 6, 8, 10}.
Ticks NiceAxis(double low, double high, int max_intervals);

}  // namespace foa::simulation
