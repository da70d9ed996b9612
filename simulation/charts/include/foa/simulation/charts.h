// The chart kit's three charts, drawn with cairo into PNG or SVG bytes (not
// files: an OutputFolder writes them once the run has succeeded):
//  * a line chart of per-step series, e.g. valid tracks over time for each
//    strategy (the paper's Fig. 14, centre and right);
//  * histograms of per-strategy samples, one panel per strategy on a common
//    axis (the paper's Figs. 5 and 12);
//  * an interval chart: means with their confidence intervals against the
//    values of a campaign's grid axis, one line per strategy.
//
//   foa::simulation::LineChart chart;
//   chart.title = "Valid tracks per step";
//   chart.series = {{"greedy", greedy_counts}, {"2-local", two_local_counts}};
//   std::string png = foa::simulation::RenderLineChart(chart, foa::simulation::ImageFormat::kPng);
//
// Both have their title above the plot, tick labels to the left and below,
// and a legend (or the histogram panels' labels) in a column to the right,
// as chart_style.h lays out; canvas.h has the pieces they are drawn with.
// The kit knows nothing of scenes or strategies: series are labelled lists
// of numbers.
//
// Warnings:
//  1. Non-finite values are left out of charts and histograms (a line chart
//     breaks its line there); an empty series or panel draws its axes only.
//  2. Rendering failures (cairo out of memory, a size cairo cannot hold,
//     text that is not UTF-8) throw std::runtime_error with cairo's status
//     string. A size below 100, bins < 1 or a bad x_max is a programming
//     error (FOA_CHECK throws foa::InvariantError).
//  3. Thread-safe: each call has its own surface.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foa/simulation/image_format.h"

namespace foa::simulation {

struct ChartSeries {
  std::string label;
  std::vector<double> values;  // y; x is the index (the step)
};

// x spans the steps [0, n - 1] of the longest series (n <= 1: [0, 1]); y
// spans 1-2-5 ticks from min(0, smallest value) to max(0, largest value),
// widened to whole ticks. A finite value between two non-finite ones is a
// dot.
struct LineChart {
  std::string title;
  std::string x_label = "step";
  std::string y_label;
  std::vector<ChartSeries> series;  // drawn in distinct colours, with a legend
};

std::string RenderLineChart(const LineChart& chart, ImageFormat format, PictureSize size = {});

// Panel i draws its bars in palette colour i, its mean (of the finite
// samples) as a dashed line when inside the axis, and beside it its label,
// the mean, and how many samples were above x_max ("12 above 50"), below 0
// or not finite, when any. Bin k holds [k w, (k + 1) w), w = x_max / bins;
// the last one also holds x_max.
struct Histograms {
  std::string title;
  std::string x_label;
  // One panel each, stacked, sharing the x axis [0, x_max].
  std::vector<ChartSeries> panels;
  int bins = 50;  // >= 1
  // Upper end of the shared axis, finite and > 0; nullopt: the largest
  // finite value (1 when there is none above 0). Samples above x_max are
  // counted in the last bin, samples below 0 in the first, and the panel
  // says how many.
  std::optional<double> x_max;
};

std::string RenderHistograms(const Histograms& histograms, ImageFormat format,
                             PictureSize size = {});

// x is categorical: the categories equally spaced, labelled below, in
// order. Each series draws its means as dots joined by a line and each
// [low, high] as a bar with caps, a series a little to the side of the one
// before so that bars do not hide each other. y spans 1-2-5 ticks over 0
// and every finite mean and end. A NaN mean is left out (the line breaks
// there), a NaN end leaves the bar out.
struct IntervalSeries {
  std::string label;
  std::vector<double> means;  // one per category
  std::vector<double> lows;
  std::vector<double> highs;
};

struct IntervalChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> categories;
  std::vector<IntervalSeries> series;  // each of categories.size() values
};

std::string RenderIntervalChart(const IntervalChart& chart, ImageFormat format,
                                PictureSize size = {});

}  // namespace foa::simulation
