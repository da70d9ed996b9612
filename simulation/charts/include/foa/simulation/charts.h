// Pictures of a run, drawn with cairo into PNG or SVG bytes (not files: an
// OutputFolder writes them once the run has succeeded):
//  * a scene snapshot like the paper's Fig. 14 (left): cameras with their
//    fields of view, occluders, targets with their particle clouds, and a
//    line from each sensor of an assigned pair to its target;
//  * a line chart of per-step series, e.g. valid tracks over time for each
//    strategy (Fig. 14, centre and right);
//  * histograms of per-strategy samples, one panel per strategy on a common
//    axis (the paper's Figs. 5 and 12).
//
//   foa::simulation::LineChart chart;
//   chart.title = "Valid tracks per step";
//   chart.series = {{"greedy", greedy_counts}, {"2-local", two_local_counts}};
//   std::string png = foa::simulation::RenderLineChart(chart, foa::simulation::ImageFormat::kPng);
//
// Every picture has its title above the plot, tick labels to the left and
// below, and a legend (or the histogram panels' labels) in a column to the
// right. Text uses the "sans-serif" face of the cairo toy font API; a
// machine without fonts gets cairo's built-in fallback glyphs. An SVG also
// carries the title as its <title> element (cairo writes glyphs as paths).
//
// Warnings:
//  1. Non-finite values are left out of charts and histograms (a line chart
//     breaks its line there); an empty series or panel draws its axes only.
//  2. Rendering failures (cairo out of memory, a size cairo cannot hold,
//     text that is not UTF-8) throw std::runtime_error with cairo's status
//     string. A size below 100, a null scene, a track naming a missing
//     sensor or target, bins < 1 or a bad x_max is a programming error
//     (FOA_CHECK throws foa::InvariantError).
//  3. Thread-safe: each call has its own surface.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/simulation/region.h"
#include "foa/target_belief.h"

namespace foa::simulation {

enum class ImageFormat { kPng, kSvg };

// "png" or "svg" (the file extension).
const char* ImageFormatExtension(ImageFormat format);

struct PictureSize {
  int width = 900;   // pixels (PNG) or points (SVG), >= 100
  int height = 700;  // >= 100
};

// One assigned pair: sensors a and b (indices into the scene) watch target
// `target` (an index into true_positions / beliefs).
struct SnapshotTrack {
  int sensor_a = 0;
  int sensor_b = 0;
  int target = 0;
};

// A picture of one step of a run. Drawn, bottom to top: a grid with metre
// ticks; each camera's field of view as a lightly shaded wedge (cut at its
// maximum range, or at the drawn area's edge when the range is infinite; an
// omnidirectional camera of infinite range shades nothing) and each finite
// range as a faint circle; the occluders in grey (a segment as a thick
// line); for each track, a line from each of its two sensors to its
// target's true position (to its belief mean when true_positions is empty);
// each target's particles as dots (every k-th particle, at most 500 per
// target); the belief mean as a cross; the true position as a ringed dot;
// the sensors (a camera as a triangle pointing along its heading, a dot
// when omnidirectional; a range sensor as a square), with their indices
// when there are at most 200. Target i's particles, true position and
// track lines share palette colour i.
//
// World to picture: B is the region's bounding box, widened to hold every
// sensor no farther from it than its larger side (every sensor when the
// region is empty), then by 5% of its larger side on each side (1 m when
// that side is 0). B is scaled by s = min(plot width / B width, plot height
// / B height) pixels per metre and centred in the plot rectangle, y up:
//   u = u_c + s (x - x_c),   v = v_c - s (y - y_c),
// (u_c, v_c) the plot rectangle's centre, (x_c, y_c) B's centre. Whatever
// falls outside B is cut off: lines, polygons and discs are clipped before
// cairo sees them, so any finite geometry draws, however far or large (a
// disc of radius 1e300 fills the plot, at once).
struct SceneSnapshot {
  std::string title;
  // Cameras (with fields of view, ranges) and occluders; never null.
  const Scene* scene = nullptr;
  // With the sensors, fixes the drawn area B (above).
  Region region;
  // One per target, or empty (not drawn). Targets are indexed alike in both.
  std::vector<Vec2> true_positions;
  std::vector<TargetBelief> beliefs;  // mean and particles (weights unused)
  std::vector<SnapshotTrack> tracks;  // the assignment at this step
};

std::string RenderSceneSnapshot(const SceneSnapshot& snapshot, ImageFormat format,
                                PictureSize size = {});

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

}  // namespace foa::simulation
