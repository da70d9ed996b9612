// What both experiments share (experiment.h): statistics, the paper's
// figures, the request dispatch and the outputs.
#include "foa/simulation/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/candidate_track.h"
#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/simulation/charts.h"
#include "foa/simulation/circle_experiment.h"
#include "foa/simulation/line_experiment.h"
#include "foa/simulation/replay_page.h"
#include "foa/simulation/replay_recorder.h"

namespace foa::simulation {
namespace {

// Histograms run to this quantile of all strategies' per-step errors
// pooled, so that a few huge errors do not squash every bar into the first
// bin; the larger ones are counted in the last bin.
constexpr double kHistogramQuantile = 0.99;
constexpr int kHistogramBins = 50;

const char* Title(const std::string& experiment) {
  return experiment == "line" ? "Cameras on a line (paper 3.2.3, Fig. 5)"
                              : "Range sensors on a circle (paper 3.3.1, Fig. 12)";
}

// The value below which `quantile` of `values` lie (nearest rank); 0 for none.
double Quantile(std::vector<double> values, double quantile) {
  if (values.empty()) return 0.0;
  const std::size_t rank = std::min(
      values.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

}  // namespace

ErrorStatistics ComputeStatistics(std::span<const double> values) {
  ErrorStatistics statistics;
  if (values.empty()) return statistics;
  const double count = static_cast<double>(values.size());
  for (double value : values) statistics.mean += value;
  statistics.mean /= count;
  for (double value : values) {
    statistics.variance += (value - statistics.mean) * (value - statistics.mean);
  }
  statistics.variance /= count;
  return statistics;
}

std::optional<PaperFigures> PaperFiguresOf(const std::string& experiment,
                                           const std::string& strategy) {
  struct Row {
    const char* experiment;
    const char* strategy;
    PaperFigures figures;
  };
  // Section 3.2.3 (Fig. 5) and section 3.3.1 (Fig. 12); the paper counts
  // the reassignments of the circle only, "out of 80,000 possible".
  static const Row kRows[] = {
      {"line", "static", {15.30, 35.93, std::nullopt}},
      {"line", "greedy", {4.48, 21.02, std::nullopt}},
      {"line", "line-2approx", {2.69, 2.73, std::nullopt}},
      {"circle", "static", {87.5, 49.7, std::nullopt}},
      {"circle", "greedy", {70.9, 66.8, 61'241}},
      {"circle", "circle-1.42", {68.4, 29.3, 2'206}},
  };
  for (const Row& row : kRows) {
    if (experiment == row.experiment && strategy == row.strategy) return row.figures;
  }
  return std::nullopt;
}

ExperimentResult RunExperiment(const ExperimentRequest& request) {
  if (request.steps && (*request.steps < 1 || *request.steps > kMaxExperimentSteps)) {
    throw InputError("command line", "--steps",
                     "must be in [1, " + std::to_string(kMaxExperimentSteps) + "], got " +
                         std::to_string(*request.steps));
  }
  const double switch_cost = request.strategies.switch_cost;
  if (!(switch_cost >= 0 && switch_cost <= kMaxTrackError)) {
    throw InputError("command line", "--switch-cost",
                     "must be a number in [0, 1e300], got " + std::to_string(switch_cost));
  }
  const auto apply = [&request](auto scenario) {
    if (request.steps) scenario.steps = *request.steps;
    if (request.seed) scenario.seed = *request.seed;
    return scenario;
  };
  const bool from_file = !request.scenario_path.empty();
  if (request.experiment == "line") {
    return RunLineExperiment(
        apply(from_file ? LoadLineScenario(request.scenario_path, request.max_input_bytes)
                        : LineScenario{}),
        request.progress, request.strategies);
  }
  if (request.experiment == "circle") {
    return RunCircleExperiment(
        apply(from_file ? LoadCircleScenario(request.scenario_path, request.max_input_bytes)
                        : CircleScenario{}),
        request.progress, request.strategies);
  }
  throw InputError("command line", "experiment",
                   "unknown experiment '" + request.experiment + "' (known: line, circle)");
}

std::string ExperimentJson(const ExperimentResult& result) {
  nlohmann::ordered_json json;
  json["experiment"] = result.experiment;
  json["steps"] = result.steps;
  json["seed"] = result.seed;
  json["targets"] = result.num_targets;
  json["possible_reassignments"] = result.possible_reassignments();
  nlohmann::ordered_json& strategies = json["strategies"];
  strategies = nlohmann::ordered_json::object();
  for (const StrategyOutcome& strategy : result.strategies) {
    // nlohmann writes a NaN or an infinity as null.
    FOA_CHECK(std::isfinite(strategy.statistics.mean) &&
              std::isfinite(strategy.statistics.variance))
        << strategy.name << ": mse " << strategy.statistics.mean << ", variance "
        << strategy.statistics.variance;
    strategies[strategy.name] = {{"mse", strategy.statistics.mean},
                                 {"variance", strategy.statistics.variance},
                                 {"reassignments", strategy.reassignments},
                                 {"fallbacks", strategy.fallbacks}};
  }
  return json.dump() + "\n";
}

std::string ExperimentReport(const ExperimentResult& result) {
  double best_ours = 0.0;
  double best_paper = 0.0;
  for (const StrategyOutcome& strategy : result.strategies) {
    const double mse = strategy.statistics.mean;
    if (best_ours == 0.0 || mse < best_ours) best_ours = mse;
    if (std::optional<PaperFigures> paper = PaperFiguresOf(result.experiment, strategy.name)) {
      if (best_paper == 0.0 || paper->mse < best_paper) best_paper = paper->mse;
    }
  }
  const auto ratio = [](double value, double best) {
    return best > 0 ? fmt::format("{:6.2f}", value / best) : std::string("     -");
  };
  std::string text = std::string(Title(result.experiment)) + "\n";
  text += fmt::format("{} steps, seed {}, {} targets; scenario: {}; {:.1f} s\n", result.steps,
                      result.seed, result.num_targets, result.scenario, result.seconds);
  text +=
      "Per-step squared position error (mean over targets), ours in m^2; the paper gives no "
      "unit.\n\n";
  text += fmt::format("{:<14} {:>11} {:>6} {:>11} {:>15}   {:>8} {:>6} {:>8} {:>13}\n", "strategy",
                      "mse", "/best", "variance", "reassignments", "paper", "/best", "variance",
                      "reassignments");
  for (const StrategyOutcome& strategy : result.strategies) {
    const ErrorStatistics& ours = strategy.statistics;
    text += fmt::format("{:<14} {:11.4g} {} {:11.4g} {:15}   ", strategy.name, ours.mean,
                        ratio(ours.mean, best_ours), ours.variance, strategy.reassignments);
    if (std::optional<PaperFigures> paper = PaperFiguresOf(result.experiment, strategy.name)) {
      text += fmt::format("{:8.2f} {} {:8.2f} ", paper->mse, ratio(paper->mse, best_paper),
                          paper->variance);
      text += paper->reassignments ? fmt::format("{:13}", *paper->reassignments)
                                   : fmt::format("{:>13}", "-");
    }
    text += "\n";
  }
  text += fmt::format("Reassignments out of {}, (steps - 1) x targets",
                      result.possible_reassignments());
  text += result.experiment == "circle" ? "; the paper's out of 80,000.\n"
                                        : "; the paper does not report them.\n";
  text += "Fallbacks (no measurement usable):";
  for (const StrategyOutcome& strategy : result.strategies) {
    text += fmt::format(" {} {}", strategy.name, strategy.fallbacks);
  }
  return text + "\n";
}

std::string ExperimentReplay(const ExperimentResult& result) {
  ReplaySetup setup;
  setup.kind = result.experiment;
  setup.title =
      fmt::format("foa experiment {}: {}, {} targets, {} steps, seed {}", result.experiment,
                  Title(result.experiment), result.num_targets, result.steps, result.seed);
  setup.scene = result.scene;
  setup.region = result.region;
  for (const StrategyOutcome& strategy : result.strategies) {
    setup.strategies.push_back(strategy.name);
  }
  setup.steps = result.steps;
  setup.first_step = 0;
  setup.num_targets = result.num_targets;
  setup.candidates = false;
  setup.metric = result.metric;
  setup.seed = result.seed;
  ReplayRecorder recorder(std::move(setup),
                          {.particles_per_target = 0, .candidates_per_target = 0});

  const int steps = recorder.recorded_steps();
  const int targets = result.num_targets;
  std::vector<Vec2> positions(targets);
  for (int step = 0; step < steps; ++step) {
    for (int target = 0; target < targets; ++target) {
      positions[target] = result.truth.position(step, target);
    }
    recorder.AddTruth(positions);
  }
  std::vector<CandidateTrack> tracks;
  std::vector<std::uint8_t> measured(targets);
  for (std::size_t s = 0; s < result.strategies.size(); ++s) {
    const StrategyOutcome& strategy = result.strategies[s];
    for (int step = 0; step < steps; ++step) {
      tracks.clear();
      for (int target = 0; target < targets; ++target) {
        const TargetStep& record = strategy.record(step, target);
        positions[target] = record.estimate;
        measured[target] = record.fallback ? 0 : 1;
        if (record.pair.tracked()) {
          tracks.push_back({record.pair.sensor_a, record.pair.sensor_b, target,
                            std::numeric_limits<double>::quiet_NaN()});
        }
      }
      recorder.AddStep(static_cast<int>(s), {.estimates = positions,
                                             .tracks = tracks,
                                             .measured = measured,
                                             .rmse = std::sqrt(strategy.squared_errors[step])});
    }
  }
  return recorder.Encode();
}

OutputFolder ExperimentOutput(const ExperimentResult& result, bool replay) {
  OutputFolder folder;
  folder.Add("summary.json", ExperimentJson(result));

  // Numbers as the shortest text that reads back to the same double.
  std::string csv = "step,strategy,squared_error,reassignments,fallbacks\n";
  for (const StrategyOutcome& strategy : result.strategies) {
    for (int step = 0; step < static_cast<int>(strategy.squared_errors.size()); ++step) {
      int fallbacks = 0;
      for (int target = 0; target < strategy.num_targets; ++target) {
        fallbacks += strategy.record(step, target).fallback ? 1 : 0;
      }
      csv += std::to_string(step) + "," + strategy.name + "," +
             fmt::format("{}", strategy.squared_errors[step]) + "," +
             std::to_string(strategy.reassignments_per_step[step]) + "," +
             std::to_string(fallbacks) + "\n";
    }
  }
  folder.Add("errors.csv", std::move(csv));

  Histograms histograms;
  histograms.title = std::string(Title(result.experiment)) + ": per-step squared error";
  histograms.x_label = "per-step squared position error, m^2";
  histograms.bins = kHistogramBins;
  std::vector<double> pooled;
  for (const StrategyOutcome& strategy : result.strategies) {
    histograms.panels.push_back({strategy.name, strategy.squared_errors});
    pooled.insert(pooled.end(), strategy.squared_errors.begin(), strategy.squared_errors.end());
  }
  const double x_max = Quantile(std::move(pooled), kHistogramQuantile);
  if (x_max > 0) histograms.x_max = x_max;
  for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kSvg}) {
    folder.Add(std::string("errors.") + ImageFormatExtension(format),
               RenderHistograms(histograms, format));
  }
  if (replay) folder.Add("replay.html", ReplayHtml(ExperimentReplay(result)));
  return folder;
}

}  // namespace foa::simulation
