// The chart kit (foa/simulation/canvas.h, charts.h, chart_style.h) on its
// own: its ticks, its canvas and the layout the line chart and the
// histograms render, probed pixel by pixel (decoded_png.h) at places
// computed by hand from the documented layout and transforms.
#include "foa/simulation/charts.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "decoded_png.h"
#include "foa/check.h"
#include "foa/simulation/canvas.h"
#include "foa/simulation/chart_style.h"
#include "internal/png_encoder.h"

namespace foa::simulation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- The 900 x 700 layout (chart_style.h; f = 1 at this size) ----
// Plot rectangle [64, 900 - 170] x [44, 700 - 52] = [64, 730] x [44, 648]:
// 666 wide, 604 high, centre (397, 346).
constexpr double kPlotLeft = 64.0, kPlotTop = 44.0, kPlotWidth = 666.0, kPlotHeight = 604.0;

// ---- Nice ticks ----

void ExpectTicks(const Ticks& ticks, double step, const std::vector<double>& values) {
  EXPECT_NEAR(ticks.step, step, 1e-12);
  ASSERT_EQ(ticks.values.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(ticks.values[i], values[i], 1e-12);
}

TEST(NiceTicksTest, PicksTheSmallestOneTwoFiveStepThatFits) {
  // [0, 9], 8 intervals: step 1 gives 9 > 8, step 2 gives 4.5.
  ExpectTicks(NiceTicks(0, 9, 8), 2, {0, 2, 4, 6, 8});
  // [-5, 105], 8: 110 / 8 = 13.75, so powers of 10: 10 gives 11 > 8, 20 gives 5.5.
  ExpectTicks(NiceTicks(-5, 105, 8), 20, {0, 20, 40, 60, 80, 100});
  // [0.013, 0.087], 5: 0.074 / 5 = 0.0148; 0.01 gives 7.4 > 5, 0.02 gives 3.7.
  ExpectTicks(NiceTicks(0.013, 0.087, 5), 0.02, {0.02, 0.04, 0.06, 0.08});
  // [0, 10], 2: steps 1 and 2 give 10 and 5; 5 gives exactly 2, which fits.
  ExpectTicks(NiceTicks(0, 10, 2), 5, {0, 5, 10});
  // [0, 9.5], 1: 1, 2, 5 give 9.5, 4.75, 1.9 > 1, so the next power, 10.
  ExpectTicks(NiceTicks(0, 9.5, 1), 10, {0});
}

TEST(NiceTicksTest, AxisWidensToWholeSteps) {
  ExpectTicks(NiceAxis(0, 9, 8), 2, {0, 2, 4, 6, 8, 10});
  ExpectTicks(NiceAxis(0, 9.5, 1), 10, {0, 10});
  // [-3.2, 7.9], 5: 11.1 / 5 = 2.22; 2 gives 5.55 > 5, 5 gives 2.22; widened
  // to [-5, 10].
  ExpectTicks(NiceAxis(-3.2, 7.9, 5), 5, {-5, 0, 5, 10});
}

TEST(NiceTicksTest, DegenerateSpansBecomeUnitSpans) {
  // [3, 3] is taken as [3, 4]: 0.25 per interval, 0.1 and 0.2 give 10 and
  // 5 > 4 intervals, 0.5 gives 2.
  ExpectTicks(NiceTicks(3, 3, 4), 0.5, {3, 3.5, 4});
  ExpectTicks(NiceTicks(kNan, kNan, 4), 0.5, {0, 0.5, 1});
  ExpectTicks(NiceTicks(0, kInf, 4), 0.5, {0, 0.5, 1});
  // Near 1e16 doubles are 2 apart: the tick multiples (2e16 + k, step 0.5)
  // no longer count up one by one, and the ticks still end.
  EXPECT_LE(NiceTicks(1e16, 1e16 + 2, 8).values.size(), 1001u);
}

// ---- Interval chart ----
//
// Two categories over x in [-0.5, 1.5]: u = 64 + 666 (c + 0.5) / 2, so 230.5
// and 563.5, pixel centres, where a 1.5 px bar covers its column fully. y:
// NiceAxis(0, 8, 10) = [0, 8] by 1, v = 44 + 604 (8 - y) / 8.
double IntervalV(double y) { return 44.0 + 604.0 * (8.0 - y) / 8.0; }

TEST(IntervalChartTest, BarsSpanTheirIntervalsAtTheirCategories) {
  IntervalChart chart{"tracks", "threshold", "tracks", {"0.3", "1"}, {}};
  chart.series.push_back({"greedy", {2, 4}, {1, 3}, {3, 8}});
  const DecodedPng image(RenderIntervalChart(chart, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  const Rgb colour = PaletteColour(0);
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(1.5), colour));  // inside [1, 3]
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(0.5), kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(3.5), kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 563.5, IntervalV(6.5), colour));  // inside [3, 8]
  EXPECT_TRUE(HasColour(image, 563.5, IntervalV(2.5), kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(2), colour));  // the mean's dot
}

TEST(IntervalChartTest, AnUndefinedIntervalLeavesTheDotAlone) {
  IntervalChart chart{"tracks", "threshold", "tracks", {"0.3", "1"}, {}};
  chart.series.push_back({"greedy", {2, 4}, {kNan, 3}, {kNan, 8}});
  const DecodedPng image(RenderIntervalChart(chart, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(2), PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, 230.5, IntervalV(1.5), kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 563.5, IntervalV(6.5), PaletteColour(0)));
}

TEST(IntervalChartTest, ASeriesOfTheWrongLengthIsAProgrammingError) {
  IntervalChart chart{"tracks", "threshold", "tracks", {"0.3", "1"}, {}};
  chart.series.push_back({"greedy", {2}, {1}, {3}});
  EXPECT_THROW(RenderIntervalChart(chart, ImageFormat::kPng), InvariantError);
}

// ---- Line chart ----
//
// "flat" is 2.5 with gaps, "falling" is 9 - step over 10 steps. x spans
// [0, 9]: u = 64 + 666 j / 9 = 64 + 74 j. y spans NiceAxis(0, 9, 604 / 60 =
// 10) = [0, 9] in steps of 1: v = 44 + 604 (9 - y) / 9, so y = 2.5 is row
// 44 + 436.2 = 480.2, halfway between grid lines. x grid: NiceTicks(0, 9, 8)
// = every 2 steps, u = 64, 212, 360, 508, 656.
double ChartU(double step) { return 64.0 + 74.0 * step; }
constexpr double kFlatRow = 44.0 + 604.0 * 6.5 / 9.0;

LineChart GappyChart() {
  LineChart chart;
  chart.title = "Valid tracks";
  chart.y_label = "tracks";
  chart.series.push_back({"flat", {2.5, 2.5, 2.5, 2.5, kNan, 2.5, kInf, 2.5, 2.5, 2.5}});
  chart.series.push_back({"falling", {9, 8, 7, 6, 5, 4, 3, 2, 1, 0}});
  chart.series.push_back({"nothing", {kNan, -kInf}});
  return chart;
}

TEST(LineChartTest, ConstantSeriesIsDrawnAtItsRowAndBreaksAtNonFiniteValues) {
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 700);
  const Rgb flat = PaletteColour(0);
  EXPECT_TRUE(HasColour(image, ChartU(0.5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(2.5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(8.5), kFlatRow, flat));
  // Step 4 is NaN: no line on either side of it.
  EXPECT_TRUE(HasColour(image, ChartU(3.5), kFlatRow, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, ChartU(4.5), kFlatRow, kBackgroundColour));
  // Step 5 stands alone (NaN before, +inf after): a dot of radius 2.
  EXPECT_TRUE(HasColour(image, ChartU(5), kFlatRow, flat));
  EXPECT_TRUE(HasColour(image, ChartU(5.5), kFlatRow, kBackgroundColour));
  // "falling" crosses y = 2.5 at step 6.5 in its own colour.
  EXPECT_TRUE(HasColour(image, ChartU(6.5), kFlatRow, PaletteColour(1)));
}

TEST(LineChartTest, TheFrameIsTheHandComputedPlotRectangle) {
  // The frame is stroked one pixel wide on pixel centres: columns 64 and
  // 64 + 666 = 730, rows 44 and 44 + 604 = 648, in the axis colour, with
  // background on both sides. The probes avoid the grid and both series
  // (at row 80 "falling" is near u = 104, "flat" runs along row 480).
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  const Rgb axis = kAxisColour, paper = kBackgroundColour;
  const double right = kPlotLeft + kPlotWidth, bottom = kPlotTop + kPlotHeight;
  for (const auto& [x, y] : {std::pair{kPlotLeft, 80.0}, std::pair{right, 300.0}}) {
    EXPECT_TRUE(HasColour(image, x, y, axis));
    EXPECT_TRUE(HasColour(image, x - 1, y, paper));
    EXPECT_TRUE(HasColour(image, x + 1, y, paper));
  }
  for (const auto& [x, y] : {std::pair{300.0, kPlotTop}, std::pair{100.0, bottom}}) {
    EXPECT_TRUE(HasColour(image, x, y, axis));
    EXPECT_TRUE(HasColour(image, x, y - 1, paper));
    EXPECT_TRUE(HasColour(image, x, y + 1, paper));
  }
}

TEST(LineChartTest, EmptyChartsDrawAxesOnly) {
  LineChart chart;
  EXPECT_TRUE(DecodedPng(RenderLineChart(chart, ImageFormat::kPng, {100, 100})).ok());
  chart.series.push_back({"one", {4.0}});
  EXPECT_TRUE(DecodedPng(RenderLineChart(chart, ImageFormat::kPng)).ok());
}

TEST(LineChartTest, TitleTextRendersAsInk) {
  // Dark pixels in the band above the plot come from the title's glyphs
  // only: none without a title, many with one.
  const auto dark_pixels_above_plot = [](const LineChart& chart) {
    const DecodedPng image(RenderLineChart(chart, ImageFormat::kPng));
    int dark = 0;
    for (int y = 0; y < static_cast<int>(kPlotTop) - 2; ++y) {
      for (int x = static_cast<int>(kPlotLeft); x < kPlotLeft + kPlotWidth; ++x) {
        dark += image.At(x, y)[0] < 128;
      }
    }
    return dark;
  };
  LineChart chart = GappyChart();
  EXPECT_GT(dark_pixels_above_plot(chart), 50);
  chart.title.clear();
  EXPECT_EQ(dark_pixels_above_plot(chart), 0);
}

TEST(LineChartTest, SvgCarriesTheTitle) {
  LineChart chart = GappyChart();
  chart.title = "Tracks & <errors>";
  const std::string svg = RenderLineChart(chart, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<title>Tracks &amp; &lt;errors&gt;</title>"), std::string::npos);
}

TEST(LineChartTest, TheSameDrawingIsTheSameSvg) {
  // cairo numbers its surfaces over the process and names the SVG's page
  // group after the number; the canvas names it surface1, so surfaces made
  // in between change nothing.
  const std::string first = RenderLineChart(GappyChart(), ImageFormat::kSvg);
  for (int i = 0; i < 3; ++i) RenderLineChart(GappyChart(), ImageFormat::kPng);
  const std::string second = RenderLineChart(GappyChart(), ImageFormat::kSvg);
  EXPECT_TRUE(first == second);
  EXPECT_NE(first.find("<g id=\"surface1\""), std::string::npos);
}

TEST(LineChartTest, CairoFailuresThrowRuntimeErrors) {
  // cairo image surfaces stop at 32767 pixels a side.
  try {
    RenderLineChart(GappyChart(), ImageFormat::kPng, {40000, 200});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cairo: "), std::string::npos) << error.what();
  }
  EXPECT_THROW(RenderLineChart(GappyChart(), ImageFormat::kSvg, {100, 20}), InvariantError);
}

// ---- The kit's pieces (canvas.h) ----

TEST(CanvasTest, ThePlotRectangleShrinksWithSmallPictures) {
  // f = min(1, W / 600, H / 450) scales the margins (chart_style.h).
  const auto plot = [](int width, int height) {
    return Canvas(ImageFormat::kPng, {width, height}).PlotRect();
  };
  // 900 x 700: f = 1, [64, 900 - 170] x [44, 700 - 52].
  const Rect full = plot(900, 700);
  EXPECT_DOUBLE_EQ(full.left, 64.0);
  EXPECT_DOUBLE_EQ(full.top, 44.0);
  EXPECT_DOUBLE_EQ(full.width, 666.0);
  EXPECT_DOUBLE_EQ(full.height, 604.0);
  // 300 x 225: f = 0.5, margins 32, 85, 22 and 26: 183 x 177 at (32, 22).
  const Rect half = plot(300, 225);
  EXPECT_DOUBLE_EQ(half.left, 32.0);
  EXPECT_DOUBLE_EQ(half.top, 22.0);
  EXPECT_DOUBLE_EQ(half.width, 183.0);
  EXPECT_DOUBLE_EQ(half.height, 177.0);
  // 120 x 900: the width alone sets f = 0.2: 120 - 46.8 wide, 900 - 19.2 high.
  const Rect narrow = plot(120, 900);
  EXPECT_DOUBLE_EQ(narrow.left, 12.8);
  EXPECT_DOUBLE_EQ(narrow.top, 8.8);
  EXPECT_NEAR(narrow.width, 73.2, 1e-12);
  EXPECT_NEAR(narrow.height, 880.8, 1e-12);
}

TEST(CanvasTest, AFrameMapsTheDataBoxOntoItsPixelsYUp) {
  const Frame frame{{10, 20, 100, 50}, 0.0, 10.0, -5.0, 5.0};
  EXPECT_DOUBLE_EQ(frame.X(0.0), 10.0);
  EXPECT_DOUBLE_EQ(frame.X(10.0), 110.0);
  EXPECT_DOUBLE_EQ(frame.X(2.5), 35.0);
  EXPECT_DOUBLE_EQ(frame.Y(5.0), 20.0);  // the top of the data is the top row
  EXPECT_DOUBLE_EQ(frame.Y(-5.0), 70.0);
  EXPECT_DOUBLE_EQ(frame.Y(0.0), 45.0);
}

TEST(CanvasTest, OneTickIntervalPerEightyPixelsAtLeastTwo) {
  EXPECT_EQ(MaxIntervals(666.0), 8);         // 8.3
  EXPECT_EQ(MaxIntervals(604.0, 60.0), 10);  // 10.07
  EXPECT_EQ(MaxIntervals(100.0), 2);         // 1.25, raised to 2
  EXPECT_EQ(MaxIntervals(0.0), 2);
}

TEST(CanvasTest, APictureOfItsOwnIsDrawnWithTheKit) {
  // A 200 x 200 picture without axes: a square marker of radius 10 at
  // (100, 100), a dot of radius 5 at (40, 150), nothing else.
  Canvas canvas(ImageFormat::kPng, {200, 200});
  DrawMarker(canvas, Marker::kSquare, 100, 100, 10, PaletteColour(2));
  DrawMarker(canvas, Marker::kDot, 40, 150, 5, PaletteColour(3));
  const DecodedPng image(canvas.Finish());
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, 91, 91, PaletteColour(2)));  // inside [90, 110]^2
  EXPECT_TRUE(HasColour(image, 109, 109, PaletteColour(2)));
  EXPECT_TRUE(HasColour(image, 111, 100, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 40, 150, PaletteColour(3)));
  EXPECT_TRUE(HasColour(image, 40, 157, kBackgroundColour));
  EXPECT_EQ(InkedPixels(image, 0, 0, 200, 80), 0);
}

// ---- Rendered layout of the line chart ----
//
// The grid and the frame are one-pixel lines on pixel centres,
// floor(position) + 0.5, so each covers exactly the pixel row or column
// floor(position).

TEST(LineChartTest, GridLinesAreAtTheHandComputedTicks) {
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // x: every 2 steps, u = 64 + 74 j: columns 212, 360, 508, 656 inside the
  // frame. Probed at row 100, above both series there.
  for (const int column : {212, 360, 508, 656}) {
    EXPECT_TRUE(HasColour(image, column, 100, kGridColour)) << column;
    EXPECT_TRUE(HasColour(image, column + 1, 100, kBackgroundColour)) << column;
    EXPECT_TRUE(HasColour(image, column - 1, 100, kBackgroundColour)) << column;
  }
  // y: every 1, v = 44 + 604 (9 - y) / 9: y = 8 at 111.1, y = 3 at 446.7,
  // y = 1 at 580.9. Probed at column 600 (x = 7.24 steps), where "falling"
  // is near y = 1.8 and "flat" at row 480; y = 1 is left out, too near.
  for (const int row : {111, 178, 245, 312, 379, 446}) {
    EXPECT_TRUE(HasColour(image, 600, row, kGridColour)) << row;
    EXPECT_TRUE(HasColour(image, 600, row + 1, kBackgroundColour)) << row;
  }
}

TEST(LineChartTest, TickLabelsStandBesideTheirTicks) {
  // y labels end 5 px left of the plot, centred on their tick's row; x
  // labels are centred under their tick, 11 px below the plot. Between two
  // ticks, halfway, there is no ink.
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  const auto row = [](double y) { return static_cast<int>(44.0 + 604.0 * (9.0 - y) / 9.0); };
  for (int y = 1; y <= 8; ++y) {
    EXPECT_GT(InkedPixels(image, 40, row(y) - 3, 59, row(y) + 4), 0) << "label " << y;
    EXPECT_EQ(InkedPixels(image, 40, row(y + 0.5) - 3, 59, row(y + 0.5) + 4), 0) << y + 0.5;
  }
  const int label_row = 648 + 11;
  for (const double step : {2.0, 4.0, 6.0}) {
    const int column = static_cast<int>(ChartU(step));
    EXPECT_GT(InkedPixels(image, column - 4, label_row - 4, column + 5, label_row + 5), 0) << step;
    const int between = static_cast<int>(ChartU(step + 1.0));
    EXPECT_EQ(InkedPixels(image, between - 4, label_row - 4, between + 5, label_row + 5), 0)
        << step + 1;
  }
}

TEST(LineChartTest, TheLegendListsTheSeriesInTheRightColumn) {
  // The legend column starts at 730 + 14 = 744; entry i's line marker is
  // centred on (744 + 8, 44 + 8 + 18 i), 12 px long and 2 px thick, in the
  // series' colour.
  const DecodedPng image(RenderLineChart(GappyChart(), ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  for (int i = 0; i < 3; ++i) {
    const double row = 52.0 + 18.0 * i;
    EXPECT_TRUE(HasColour(image, 748, row, PaletteColour(i))) << i;
    EXPECT_TRUE(HasColour(image, 756, row, PaletteColour(i))) << i;
    EXPECT_TRUE(HasColour(image, 752, row + 9, kBackgroundColour)) << i;
  }
  EXPECT_TRUE(HasColour(image, 752, 52.0 + 18.0 * 3, kBackgroundColour));  // no fourth entry
}

TEST(LineChartTest, ASmallChartKeepsItsFrameWhereTheScaledMarginsPutIt) {
  // 300 x 225: the plot is 183 x 177 at (32, 22) (CanvasTest above), so the
  // frame covers columns 32 and 32 + 183 = 215, rows 22 and 22 + 177 = 199.
  LineChart chart;
  chart.series.push_back({"rising", {0, 1, 2, 3}});
  const DecodedPng image(RenderLineChart(chart, ImageFormat::kPng, {300, 225}));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, 32, 60, kAxisColour));
  EXPECT_TRUE(HasColour(image, 215, 60, kAxisColour));
  EXPECT_TRUE(HasColour(image, 150, 22, kAxisColour));
  EXPECT_TRUE(HasColour(image, 150, 199, kAxisColour));
  EXPECT_TRUE(HasColour(image, 216, 60, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, 150, 200, kBackgroundColour));
}

// ---- Histograms ----
//
// bins = 10 on [0, 10]: bin k is u in [64 + 66.6 k, 64 + 66.6 (k + 1)].
// The x grid, NiceTicks(0, 10, 8), is every 2.
double HistogramU(double x) { return 64.0 + 66.6 * x; }

TEST(HistogramsTest, OneFullBinAmongEmptyOnes) {
  Histograms histograms;
  histograms.title = "Errors";
  histograms.panels = {{"greedy", std::vector<double>(20, 7.5)}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 700);
  // One panel fills the plot: bottom row 648. Bin 7 holds all 20 and
  // reaches the top (NiceAxis(0, 20, 604 / 40 = 15): steps of 2, up to 20).
  // Probed at x = 7.2, clear of the dashed mean line at 7.5.
  const Rgb bar = PaletteColour(0);
  const double low_row = 648 - 8, high_row = 44 + 20;
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), low_row, bar));
  EXPECT_TRUE(HasColour(image, HistogramU(7.8), high_row, bar));
  for (double x : {0.5, 2.5, 5.5, 6.5, 8.5, 9.5}) {
    EXPECT_TRUE(HasColour(image, HistogramU(x), low_row, kBackgroundColour)) << x;
  }
  // The mean line: ink at x = 7.5 in a dash (dashes of 4, gaps of 3, from
  // the panel's top, row 44).
  EXPECT_TRUE(HasColour(image, HistogramU(7.5), 44 + 1, kInkColour));
}

TEST(HistogramsTest, SamplesAboveTheAxisLandInTheLastBin) {
  Histograms histograms;
  histograms.panels = {{"far", {15.0, 15.0, kNan, kInf}}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, HistogramU(9.5), 640, PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, HistogramU(8.5), 640, kBackgroundColour));
}

TEST(HistogramsTest, AxisEndsAtTheLargestSampleByDefault) {
  // x_max = 4, 4 bins of width 1: one sample in each, 4 in the last
  // (closed) bin. The mean, 7.5 / 4 = 1.875, is a dashed line clear of the
  // probes.
  Histograms histograms;
  histograms.panels = {{"each", {0.0, 1.5, 2.0, 4.0}}};
  histograms.bins = 4;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  for (double x : {0.5, 1.5, 2.5, 3.5}) {
    EXPECT_TRUE(HasColour(image, 64.0 + 666.0 * x / 4.0, 640, PaletteColour(0))) << x;
  }
}

TEST(HistogramsTest, PanelsStackTopToBottom) {
  // Two panels of (604 - 14) / 2 = 295 px: rows [44, 339] and [353, 648].
  Histograms histograms;
  histograms.panels = {{"first", std::vector<double>(5, 2.5)},
                       {"second", std::vector<double>(5, 7.5)}};
  histograms.bins = 10;
  histograms.x_max = 10.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  EXPECT_TRUE(HasColour(image, HistogramU(2.2), 339 - 8, PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), 339 - 8, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, HistogramU(7.2), 648 - 8, PaletteColour(1)));
  EXPECT_TRUE(HasColour(image, HistogramU(2.2), 648 - 8, kBackgroundColour));
}

TEST(HistogramsTest, BarsRiseToTheirCounts) {
  // Bins of width 1 on [0, 4], u = 64 + 166.5 x, holding 3, 1, 2 and 0
  // samples. The y axis is NiceAxis(0, 3, 604 / 40 = 15): steps of 0.2 up
  // to 3, so a bar of count c rises to row 44 + 604 (3 - c) / 3: 44, 446.7
  // and 245.3. The x grid, every 0.5, and the dashed mean at 8 / 6 = 1.33
  // are clear of the probes.
  Histograms histograms;
  histograms.panels = {{"counts", {0.5, 0.5, 0.5, 1.5, 2.5, 2.5}}};
  histograms.bins = 4;
  histograms.x_max = 4.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  const Rgb bar = PaletteColour(0);
  const auto u = [](double x) { return 64.0 + 666.0 * x / 4.0; };
  const auto top = [](int count) { return 44.0 + 604.0 * (3 - count) / 3.0; };
  EXPECT_TRUE(HasColour(image, u(0.3), top(3) + 3, bar));
  EXPECT_TRUE(HasColour(image, u(1.6), top(1) + 3, bar));
  EXPECT_TRUE(HasColour(image, u(1.6), top(1) - 3, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, u(2.7), top(2) + 3, bar));
  EXPECT_TRUE(HasColour(image, u(2.7), top(2) - 3, kBackgroundColour));
  EXPECT_TRUE(HasColour(image, u(3.3), 640, kBackgroundColour));  // the empty bin
}

TEST(HistogramsTest, SamplesBelowZeroLandInTheFirstBin) {
  Histograms histograms;
  histograms.panels = {{"negative", {-5.0, -0.5}}};
  histograms.bins = 4;
  histograms.x_max = 4.0;
  const DecodedPng image(RenderHistograms(histograms, ImageFormat::kPng));
  ASSERT_TRUE(image.ok());
  // Both in bin 0, u in [64, 230.5]; nothing in bin 1 (probed off the x
  // grid, every 0.5).
  EXPECT_TRUE(HasColour(image, 64.0 + 666.0 * 0.3 / 4.0, 640, PaletteColour(0)));
  EXPECT_TRUE(HasColour(image, 64.0 + 666.0 * 1.3 / 4.0, 640, kBackgroundColour));
}

TEST(HistogramsTest, EdgeCasesAndPreconditions) {
  Histograms histograms;
  EXPECT_TRUE(DecodedPng(RenderHistograms(histograms, ImageFormat::kPng)).ok());  // no panels
  histograms.panels = {{"empty", {}}, {"odd", {kNan, -3.0, 1e300}}};
  EXPECT_TRUE(DecodedPng(RenderHistograms(histograms, ImageFormat::kPng)).ok());
  histograms.title = "Histograms";
  const std::string svg = RenderHistograms(histograms, ImageFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<title>Histograms</title>"), std::string::npos);
  histograms.bins = 0;
  EXPECT_THROW(RenderHistograms(histograms, ImageFormat::kPng), InvariantError);
  histograms.bins = 5;
  histograms.x_max = 0.0;
  EXPECT_THROW(RenderHistograms(histograms, ImageFormat::kPng), InvariantError);
}

TEST(ImageFormatTest, Extensions) {
  EXPECT_STREQ(ImageFormatExtension(ImageFormat::kPng), "png");
  EXPECT_STREQ(ImageFormatExtension(ImageFormat::kSvg), "svg");
}

// ---- The PNG encoder (internal/png_encoder.h) ----

struct SurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

TEST(PngEncoderTest, DecodesToEveryPixelOfTheSurface) {
  // Random colours in every pixel of an odd-sized image (its rows padded to
  // the stride), decoded by cairo's own reader: the same red, green and
  // blue everywhere.
  constexpr int kWidth = 101, kHeight = 37;
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight));
  ASSERT_EQ(cairo_surface_status(surface.get()), CAIRO_STATUS_SUCCESS);
  std::mt19937 rng(7);
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint32_t pixel = rng();  // the top byte is unused by RGB24
      std::memcpy(data + y * stride + 4 * x, &pixel, sizeof pixel);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  const DecodedPng decoded(internal::EncodeRgb24Png(surface.get()));
  ASSERT_TRUE(decoded.ok());
  ASSERT_EQ(decoded.width(), kWidth);
  ASSERT_EQ(decoded.height(), kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      std::uint32_t pixel;
      std::memcpy(&pixel, data + y * stride + 4 * x, sizeof pixel);
      const std::array<int, 3> want = {static_cast<int>((pixel >> 16) & 255),
                                       static_cast<int>((pixel >> 8) & 255),
                                       static_cast<int>(pixel & 255)};
      ASSERT_EQ(decoded.At(x, y), want) << "pixel (" << x << ", " << y << ")";
    }
  }
}

TEST(PngEncoderTest, RefusesSurfacesThatAreNotRgb24Images) {
  Surface argb(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10));
  EXPECT_THROW(internal::EncodeRgb24Png(argb.get()), std::invalid_argument);
}

}  // namespace
}  // namespace foa::simulation
