// The chart kit's line chart, histograms and interval chart (charts.h),
// drawn on a Canvas.
#include "foa/simulation/charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/geometry.h"
#include "foa/simulation/canvas.h"
#include "foa/simulation/chart_style.h"

namespace foa::simulation {
namespace {

std::string FormatNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// The smallest and largest finite values of all series, with 0.
std::pair<double, double> FiniteRangeWithZero(const std::vector<ChartSeries>& series) {
  double low = 0.0, high = 0.0;
  for (const ChartSeries& s : series) {
    for (double value : s.values) {
      if (!std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  return {low, high};
}

// Counts of one histogram panel.
struct PanelCounts {
  std::vector<int> bins;
  int above = 0, below = 0, not_finite = 0, finite = 0;
  double sum = 0.0;
};

PanelCounts CountPanel(const ChartSeries& panel, int bins, double x_max) {
  PanelCounts counts;
  counts.bins.assign(bins, 0);
  for (double value : panel.values) {
    if (!std::isfinite(value)) {
      ++counts.not_finite;
      continue;
    }
    ++counts.finite;
    counts.sum += value;
    counts.above += value > x_max;
    counts.below += value < 0.0;
    // Clamped in double first: value / x_max may be huge.
    const double bin = std::clamp(std::floor(value / x_max * bins), 0.0, bins - 1.0);
    ++counts.bins[static_cast<int>(bin)];
  }
  return counts;
}

std::vector<LegendEntry> PanelLegend(const ChartSeries& panel, const PanelCounts& counts,
                                     double x_max, const Rgb& colour) {
  std::vector<LegendEntry> entries = {{panel.label, colour, Marker::kPatch}};
  if (counts.finite > 0) entries.push_back({"mean " + FormatNumber(counts.sum / counts.finite)});
  const auto add_count = [&](int count, const std::string& what) {
    if (count > 0) entries.push_back({std::to_string(count) + " " + what});
  };
  add_count(counts.above, "above " + FormatNumber(x_max));
  add_count(counts.below, "below 0");
  add_count(counts.not_finite, "not finite");
  return entries;
}

// Draws the path of `values` at x = u(j): a line through consecutive
// finite values, a dot for one alone between gaps; then strokes it.
template <typename XOf>
void StrokeSeries(Canvas& canvas, const Frame& frame, const std::vector<double>& values, XOf u,
                  const Rgb& colour) {
  cairo_t* cr = canvas.cr();
  const auto finite = [&](size_t j) { return j < values.size() && std::isfinite(values[j]); };
  for (size_t j = 0; j < values.size(); ++j) {
    if (!finite(j)) continue;
    const double x = u(j), y = frame.Y(values[j]);
    if (j > 0 && finite(j - 1)) {
      cairo_line_to(cr, x, y);
    } else if (finite(j + 1)) {
      cairo_move_to(cr, x, y);
    } else {  // alone between gaps: a dot, stroked with the line below
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, 1.0, 0.0, kTwoPi);
    }
  }
  canvas.SetColour(colour);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
}

}  // namespace

std::string RenderLineChart(const LineChart& chart, ImageFormat format, PictureSize size) {
  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  size_t steps = 0;
  for (const ChartSeries& series : chart.series) steps = std::max(steps, series.values.size());
  const double x_max = steps <= 1 ? 1.0 : static_cast<double>(steps - 1);
  const auto [y_low, y_high] = FiniteRangeWithZero(chart.series);
  const Ticks y_ticks = NiceAxis(y_low, y_high, MaxIntervals(plot.height, 60.0));
  const Frame frame{plot, 0.0, x_max, y_ticks.values.front(), y_ticks.values.back()};
  DrawAxes(canvas, frame, NiceTicks(0.0, x_max, MaxIntervals(plot.width)), y_ticks);
  DrawAxisLabels(canvas, plot, chart.x_label, chart.y_label);

  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < chart.series.size(); ++i) {
    const Rgb colour = PaletteColour(static_cast<int>(i));
    StrokeSeries(
        canvas, frame, chart.series[i].values,
        [&frame](size_t j) { return frame.X(static_cast<double>(j)); }, colour);
    legend.push_back({chart.series[i].label, colour, Marker::kLine});
  }
  canvas.Title(chart.title);
  DrawLegend(canvas, LegendLeft(plot), plot.top + 8, legend);
  return canvas.Finish();
}

std::string RenderHistograms(const Histograms& histograms, ImageFormat format, PictureSize size) {
  FOA_CHECK(histograms.bins >= 1) << "histograms need at least one bin, not " << histograms.bins;
  FOA_CHECK(!histograms.x_max || (std::isfinite(*histograms.x_max) && *histograms.x_max > 0.0))
      << "histogram x_max " << *histograms.x_max << " is not finite and > 0";
  double x_max = histograms.x_max.value_or(FiniteRangeWithZero(histograms.panels).second);
  if (x_max <= 0.0) x_max = 1.0;

  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  const int num_panels = static_cast<int>(histograms.panels.size());
  constexpr double kGap = 14.0;  // between panels
  const double panel_height =
      std::max(1.0, (plot.height - kGap * (num_panels - 1)) / std::max(1, num_panels));
  const Ticks x_ticks = NiceTicks(0.0, x_max, MaxIntervals(plot.width));
  const double bin_width = x_max / histograms.bins;
  cairo_t* cr = canvas.cr();
  for (int i = 0; i < num_panels; ++i) {
    const ChartSeries& panel = histograms.panels[i];
    const PanelCounts counts = CountPanel(panel, histograms.bins, x_max);
    const int most = *std::max_element(counts.bins.begin(), counts.bins.end());
    const Rect pixels{plot.left, plot.top + i * (panel_height + kGap), plot.width, panel_height};
    const Ticks y_ticks = NiceAxis(0.0, most, MaxIntervals(panel_height, 40.0));
    const Frame frame{pixels, 0.0, x_max, 0.0, y_ticks.values.back()};
    DrawAxes(canvas, frame, x_ticks, y_ticks, /*label_x=*/i == num_panels - 1);

    // Bars a little apart, so neighbours stay distinguishable.
    const double inset = std::min(0.5, 0.15 * (frame.X(bin_width) - frame.X(0.0)));
    for (int bin = 0; bin < histograms.bins; ++bin) {
      if (counts.bins[bin] == 0) continue;
      const double u0 = frame.X(bin * bin_width) + inset;
      const double u1 = frame.X((bin + 1) * bin_width) - inset;
      cairo_rectangle(cr, u0, frame.Y(counts.bins[bin]), u1 - u0,
                      frame.Y(0.0) - frame.Y(counts.bins[bin]));
    }
    const Rgb colour = PaletteColour(i);
    canvas.SetColour(colour);
    cairo_fill(cr);
    const double mean = counts.sum / counts.finite;  // NaN without samples: not drawn
    if (mean >= 0.0 && mean <= x_max) {
      const double dashes[] = {4.0, 3.0};
      cairo_set_dash(cr, dashes, 2, 0.0);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, frame.X(mean), pixels.top);
      cairo_line_to(cr, frame.X(mean), pixels.bottom());
      canvas.SetColour(kInkColour);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    DrawLegend(canvas, LegendLeft(plot), pixels.top + 8, PanelLegend(panel, counts, x_max, colour));
  }
  DrawAxisLabels(canvas, plot, histograms.x_label, "count");
  canvas.Title(histograms.title);
  return canvas.Finish();
}

std::string RenderIntervalChart(const IntervalChart& chart, ImageFormat format, PictureSize size) {
  const size_t categories = chart.categories.size();
  for (const IntervalSeries& series : chart.series) {
    FOA_CHECK(series.means.size() == categories && series.lows.size() == categories &&
              series.highs.size() == categories)
        << "interval series '" << series.label << "' has not one value per category";
  }
  Canvas canvas(format, size);
  const Rect plot = canvas.PlotRect();
  std::vector<ChartSeries> ends;
  for (const IntervalSeries& series : chart.series) {
    ends.push_back({"", series.means});
    ends.push_back({"", series.lows});
    ends.push_back({"", series.highs});
  }
  const auto [y_low, y_high] = FiniteRangeWithZero(ends);
  const Ticks y_ticks = NiceAxis(y_low, y_high, MaxIntervals(plot.height, 60.0));
  // Category c at x = c, with half a category of margin on either side.
  const double x_max = std::max<double>(1.0, static_cast<double>(categories));
  const Frame frame{plot, -0.5, x_max - 0.5, y_ticks.values.front(), y_ticks.values.back()};
  DrawAxes(canvas, frame, Ticks{1.0, {}}, y_ticks);
  for (size_t c = 0; c < categories; ++c) {
    canvas.Text(chart.categories[c], frame.X(static_cast<double>(c)), plot.bottom() + 11,
                kTickFontSize, 0.5);
  }
  DrawAxisLabels(canvas, plot, chart.x_label, chart.y_label);

  cairo_t* cr = canvas.cr();
  const double spread = std::min(0.3, 0.08 * static_cast<double>(chart.series.size()));
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < chart.series.size(); ++i) {
    const IntervalSeries& series = chart.series[i];
    const Rgb colour = PaletteColour(static_cast<int>(i));
    const double offset =
        chart.series.size() < 2
            ? 0.0
            : spread * (static_cast<double>(i) / (chart.series.size() - 1.0) - 0.5);
    const auto u = [&](size_t c) { return frame.X(static_cast<double>(c) + offset); };
    for (size_t c = 0; c < categories; ++c) {
      if (!std::isfinite(series.lows[c]) || !std::isfinite(series.highs[c])) continue;
      const double x = u(c), top = frame.Y(series.highs[c]), bottom = frame.Y(series.lows[c]);
      cairo_move_to(cr, x, top);
      cairo_line_to(cr, x, bottom);
      cairo_move_to(cr, x - 4.0, top);
      cairo_line_to(cr, x + 4.0, top);
      cairo_move_to(cr, x - 4.0, bottom);
      cairo_line_to(cr, x + 4.0, bottom);
    }
    canvas.SetColour(colour);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    StrokeSeries(canvas, frame, series.means, u, colour);
    for (size_t c = 0; c < categories; ++c) {
      if (std::isfinite(series.means[c])) {
        DrawMarker(canvas, Marker::kDot, u(c), frame.Y(series.means[c]), 3.5, colour);
      }
    }
    legend.push_back({series.label, colour, Marker::kDot});
  }
  canvas.Title(chart.title);
  DrawLegend(canvas, LegendLeft(plot), plot.top + 8, legend);
  return canvas.Finish();
}

}  // namespace foa::simulation
