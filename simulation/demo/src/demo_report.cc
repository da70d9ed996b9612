// What a demo run reports: summary.json, steps.csv, the terminal table and
// the pictures (foa/simulation/demo.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/parallel.h"
#include "foa/simulation/charts.h"
#include "foa/simulation/csv_field.h"
#include "foa/simulation/demo.h"
#include "foa/simulation/replay_page.h"
#include "foa/simulation/scene_snapshot.h"

namespace foa::simulation {
namespace {

// printf into a std::string: the one printf wrapper of the demo library.
template <typename... Args>
std::string Format(const char* format, Args... args) {
  const int size = std::snprintf(nullptr, 0, format, args...);
  FOA_CHECK(size >= 0) << "bad format " << format;
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, args...);
  text.pop_back();
  return text;
}

// A number for the CSV and the table: never NaN (warning 3 of demo.h).
double Checked(double value, const char* what) {
  FOA_CHECK(!std::isnan(value)) << what << " is NaN";
  return value;
}

nlohmann::ordered_json OptionalNumber(const std::optional<double>& value) {
  if (!value) return nullptr;
  return Checked(*value, "an improvement");
}

nlohmann::ordered_json TimingJson(const DemoTiming& seconds) {
  return {{"filter", Checked(seconds.filter, "filter seconds")},
          {"metric", Checked(seconds.metric, "metric seconds")},
          {"build", Checked(seconds.build, "build seconds")},
          {"assign", Checked(seconds.assign, "assign seconds")}};
}

}  // namespace

std::string DemoSummaryJson(const DemoResult& result) {
  nlohmann::ordered_json strategies = nlohmann::ordered_json::object();
  for (const DemoStrategySummary& summary : result.strategies) {
    strategies[summary.name] = {
        {"mean_valid_tracks", Checked(summary.mean_valid_tracks, "mean valid tracks")},
        {"mean_greedy_tracks", Checked(summary.mean_greedy_tracks, "mean greedy tracks")},
        {"mean_candidates", Checked(summary.mean_candidates, "mean candidates")},
        {"rmse", Checked(summary.rmse, "rmse")},
        {"untracked_target_steps", summary.untracked_target_steps},
        {"weight_collapses", summary.weight_collapses},
        {"reassignments", summary.reassignments},
        {"assign_seconds_per_step", Checked(summary.assign_seconds_per_step(), "seconds")},
        {"seconds", TimingJson(summary.seconds)}};
  }
  const nlohmann::ordered_json json = {
      {"scenario", result.scenario_name},
      {"steps", result.steps},
      {"seed", result.seed},
      {"metric", result.metric},
      {"threshold", result.threshold},
      {"cameras", result.scene.num_sensors()},
      {"targets", result.num_targets},
      {"particles_per_target", result.particles_per_target},
      {"strategies", strategies},
      {"improvement_percent", OptionalNumber(result.ImprovementPercent())},
      {"paired_improvement_percent", OptionalNumber(result.PairedImprovementPercent())},
      {"wall_seconds", result.wall_seconds},
      {"loop_seconds", result.loop_seconds}};
  return json.dump(2) + "\n";
}

std::string DemoStepsCsv(const DemoResult& result) {
  std::string csv =
      "step,strategy,candidates,valid_tracks,greedy_tracks,tracked_targets,rmse,assign_seconds,"
      "filter_seconds,metric_seconds,build_seconds,weight_collapses,total_error,reassignments\n";
  for (const DemoStepRecord& record : result.records) {
    csv += Format("%d,%s,%d,%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%d\n", record.step,
                  CsvField(result.strategies[record.strategy].name).c_str(), record.candidates,
                  record.valid_tracks, record.greedy_tracks, record.tracked_targets,
                  Checked(record.rmse, "rmse"), record.seconds.assign, record.seconds.filter,
                  record.seconds.metric, record.seconds.build, record.weight_collapses,
                  Checked(record.total_error, "total error"), record.reassignments);
  }
  return csv;
}

std::string DemoTable(const DemoResult& result) {
  std::size_t width = 8;  // "strategy"
  for (const DemoStrategySummary& summary : result.strategies) {
    width = std::max(width, summary.name.size());
  }
  const int w = static_cast<int>(width);
  std::string table = Format(
      "scenario '%s': %d cameras, %d targets (%d particles each), %d steps, seed %llu\n"
      "metric %s, delta_0 = %g (the metric's unit)\n\n",
      result.scenario_name.c_str(), result.scene.num_sensors(), result.num_targets,
      result.particles_per_target, result.steps, static_cast<unsigned long long>(result.seed),
      result.metric.c_str(), result.threshold);
  const char* const header = "%-*s  %12s  %15s  %10s  %12s  %13s  %8s  %9s\n";
  table += Format(header, w, "strategy", "valid tracks", "greedy on the", "candidates", "untracked",
                  "reassignments", "RMSE", "assign ms");
  table += Format(header, w, "", "per step", "same candidates", "per step", "target-steps", "",
                  "(m)", "per step");
  for (const DemoStrategySummary& summary : result.strategies) {
    table += Format("%-*s  %12.3f  %15.3f  %10.1f  %12lld  %13lld  %8.3f  %9.3f\n", w,
                    summary.name.c_str(), summary.mean_valid_tracks, summary.mean_greedy_tracks,
                    summary.mean_candidates, summary.untracked_target_steps, summary.reassignments,
                    summary.rmse, 1e3 * summary.assign_seconds_per_step());
  }
  // Notes under the table: the improvement, and any filter collapses.
  std::string notes;
  const std::optional<double> improvement = result.ImprovementPercent();
  const std::optional<double> paired = result.PairedImprovementPercent();
  if (improvement && paired) {
    notes += Format(
        "2-local over greedy: %+.1f%% valid tracks per step (each in its own world), "
        "%+.1f%% on the same candidates\n",
        *improvement, *paired);
  }
  std::string collapses;
  long long num_collapses = 0;
  for (const DemoStrategySummary& summary : result.strategies) {
    collapses += Format("%s%s %lld", collapses.empty() ? "" : ", ", summary.name.c_str(),
                        summary.weight_collapses);
    num_collapses += summary.weight_collapses;
  }
  if (num_collapses > 0) {
    notes += "filters re-spread after a weight collapse (a measurement far from the belief): " +
             collapses + "\n";
  }
  if (!notes.empty()) table += "\n" + notes;
  table += Format("\n%-*s  %9s  %9s  %9s  %9s  %9s  %9s\n", w, "seconds", "filter", "metric",
                  "build", "assign", "total", "steps/s");
  DemoTiming all;
  for (const DemoStrategySummary& summary : result.strategies) {
    const double total = summary.seconds.total();
    table += Format("%-*s  %9.3f  %9.3f  %9.3f  %9.3f  %9.3f  %9.1f\n", w, summary.name.c_str(),
                    summary.seconds.filter, summary.seconds.metric, summary.seconds.build,
                    summary.seconds.assign, total, total > 0 ? result.steps / total : 0.0);
    all += summary.seconds;
  }
  if (result.strategies.size() > 1) {
    table += Format("%-*s  %9.3f  %9.3f  %9.3f  %9.3f  %9.3f  %9.1f\n", w, "all", all.filter,
                    all.metric, all.build, all.assign, all.total(),
                    all.total() > 0 ? result.steps / all.total() : 0.0);
  }
  return table;
}

OutputFolder DemoOutputs(const DemoResult& result, int num_threads) {
  OutputFolder out;
  out.Add("steps.csv", DemoStepsCsv(result));
  out.Add("summary.json", DemoSummaryJson(result));

  const DemoSnapshot& last = result.snapshot;
  SceneSnapshot snapshot;
  snapshot.title = Format("%s, step %d: %zu valid tracks for %d targets", last.strategy.c_str(),
                          last.step, last.tracks.size(), result.num_targets);
  snapshot.scene = &result.scene;
  snapshot.region = result.region;  // the picture widens it to the cameras (scene_snapshot.h)
  snapshot.true_positions = last.true_positions;
  snapshot.beliefs = last.beliefs;
  snapshot.tracks = last.tracks;

  // One series per strategy; index 0 (the prior, no assignment) is left out.
  LineChart chart;
  chart.title = Format("Valid tracks per step (delta_0 = %g)", result.threshold);
  chart.y_label = "valid tracks";
  const std::size_t num_strategies = result.strategies.size();
  for (std::size_t s = 0; s < num_strategies; ++s) {
    ChartSeries series{result.strategies[s].name,
                       std::vector<double>(static_cast<std::size_t>(result.steps) + 1,
                                           std::numeric_limits<double>::quiet_NaN())};
    for (int step = 1; step <= result.steps; ++step) {
      series.values[step] =
          result.records[(static_cast<std::size_t>(step) - 1) * num_strategies + s].valid_tracks;
    }
    chart.series.push_back(std::move(series));
  }

  // Each picture is a surface of its own, so they are drawn side by side,
  // the scene's PNG, the longest, first.
  constexpr ImageFormat kFormats[] = {ImageFormat::kPng, ImageFormat::kSvg};
  std::array<std::string, 4> pictures;
  ParallelFor(static_cast<int>(pictures.size()), num_threads, [&](int i) {
    const ImageFormat format = kFormats[i / 2];
    pictures[i] =
        i % 2 == 0 ? RenderSceneSnapshot(snapshot, format) : RenderLineChart(chart, format);
  });
  for (int i = 0; i < static_cast<int>(pictures.size()); ++i) {
    const std::string extension = ImageFormatExtension(kFormats[i / 2]);
    out.Add((i % 2 == 0 ? "scene." : "valid_tracks.") + extension, std::move(pictures[i]));
  }
  if (!result.replay.empty()) out.Add("replay.html", ReplayHtml(result.replay));
  return out;
}

}  // namespace foa::simulation
