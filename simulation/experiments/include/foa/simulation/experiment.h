// The paper's two tracking experiments (`foa experiment line|circle`,
// docs/experiments.md): several assignment strategies track the same
// simulated targets, and per strategy we report the mean and the variance of
// the per-step squared position error and how often targets changed pairs.
//
//  * line (paper 3.2.3, Fig. 5): bearing cameras on a line, targets on a
//    random walk, each estimate the triangulation of its pair's two bearings
//    (line_experiment.h);
//  * circle (paper 3.3.1, Fig. 12): range sensors on a circle, robots that
//    fuse their pair's two ranges with noisy odometry in an EKF
//    (circle_experiment.h).
//
// This header holds what both share: the per-strategy record, the
// statistics, the outputs (the --json object, a readable table beside the
// paper's figures, the CSV and the histogram images) and RunExperiment(),
// the one call the command line makes. The scenarios, what is simulated,
// and their files are experiment_scenario.h's (foa::simulation_scenarios).
//
//   foa::simulation::ExperimentRequest request;
//   request.experiment = "line";
//   request.steps = 2000;
//   foa::simulation::ExperimentResult result = foa::simulation::RunExperiment(request);
//   std::cout << foa::simulation::ExperimentReport(result);
//   foa::simulation::ExperimentOutput(result).Write("out/line");
//
// Definitions (the same in both experiments):
//  * the squared error of a target at a step is |estimate - truth|^2, m^2,
//    after the step's measurements; the per-step squared error is its mean
//    over the targets;
//  * mse is the mean of the per-step squared errors over the steps, and
//    variance their population variance (divided by the number of steps);
//  * a reassignment is a (step, target), step >= 1, whose pair differs from
//    the pair of the step before (becoming untracked counts); out of
//    (steps - 1) x targets possible;
//  * a fallback is a (step, target) whose estimate could use none of the
//    step's measurements (a degenerate triangulation, an EKF update that
//    rejected both ranges, or no pair): the estimate is then the previous
//    one (line) or the odometry prediction (circle), never NaN. An update
//    that rejected one range of two uses the other and is no fallback.
//
// Warnings:
//  1. Bad input (a scenario file, an unknown experiment name, a strategy
//     name that is unknown, given twice, or an assigner whose precondition
//     the scene fails) throws foa::InputError before anything is simulated;
//     "<file>:<line>: /<field>: <what>" for scenario files, "command line:
//     --strategies: <what>" for the strategies.
//  2. Everything is a function of the scenario and its seed: the same seed
//     gives the same numbers, bit for bit, on one build.
//  3. Memory: about 50 bytes per (step, target, strategy) plus the truth.
//  4. Every figure is finite: a NaN or infinite squared error is a broken
//     invariant (FOA_CHECK), never a null in the JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/io/text_file.h"
#include "foa/registry.h"
#include "foa/scene.h"
#include "foa/simulation/experiment_scenario.h"
#include "foa/simulation/output_folder.h"
#include "foa/simulation/progress.h"
#include "foa/simulation/region.h"
#include "foa/simulation/trajectory.h"

namespace foa::simulation {

// A sensor pair by scene index, sensor_a < sensor_b; {-1, -1} is "no pair".
struct SensorPair {
  int sensor_a = -1;
  int sensor_b = -1;

  bool tracked() const { return sensor_a >= 0; }
  bool operator==(const SensorPair&) const = default;
};

// One target at one step of one strategy.
struct TargetStep {
  // The estimate the step's assignment was made on: the previous step's
  // estimate (line; the true start at step 0) or the filter's prediction
  // (circle).
  Vec2 assigned_on = Vec2::Zero();
  Vec2 estimate = Vec2::Zero();  // after the step's measurements, m
  SensorPair pair;
  double squared_error = 0.0;  // |estimate - truth|^2, m^2
  bool fallback = false;       // none of the step's measurements was used
};

struct ErrorStatistics {
  double mean = 0.0;
  double variance = 0.0;  // population variance: divided by the count
};

// Mean and population variance of `values` (two passes, so the variance
// does not cancel); zeros for an empty span.
ErrorStatistics ComputeStatistics(std::span<const double> values);

struct StrategyOutcome {
  std::string name;  // "static", "greedy", "line-2approx", "circle-1.42"
  int num_targets = 0;
  // steps x num_targets, step-major: record(step, target).
  std::vector<TargetStep> records;
  // Per step: the mean over targets of the squared error, m^2.
  std::vector<double> squared_errors;
  // Per step: how many targets changed pairs at it (0 at step 0).
  std::vector<int> reassignments_per_step;
  long long reassignments = 0;  // the sum of reassignments_per_step
  long long fallbacks = 0;      // over all (step, target)
  ErrorStatistics statistics;   // of squared_errors

  const TargetStep& record(int step, int target) const {
    return records[static_cast<std::size_t>(step) * num_targets + target];
  }
};

struct ExperimentResult {
  std::string experiment;  // "line" or "circle"
  std::string scenario;    // where the scenario came from, for the report
  int steps = 0;
  std::uint64_t seed = 0;
  int num_targets = 0;
  Scene scene;         // the sensors
  Region region;       // where the targets move
  std::string metric;  // what rates the pairs: "stereo-z-over-b" or "range-gdop"
  // The truth the strategies tracked; steps 0 .. steps - 1 are used.
  Trajectories truth{0, 0};
  std::vector<StrategyOutcome> strategies;
  double seconds = 0.0;  // wall time of the simulation

  // (steps - 1) x targets: the reassignments possible.
  long long possible_reassignments() const {
    return steps > 0 ? static_cast<long long>(steps - 1) * num_targets : 0;
  }
};

// The paper's figures for one strategy, where it gives them.
struct PaperFigures {
  double mse = 0.0;
  double variance = 0.0;
  std::optional<long long> reassignments;
};

// The figures the paper reports for `strategy` of `experiment` (3.2.3 and
// 3.3.1); nullopt for a strategy it does not report.
std::optional<PaperFigures> PaperFiguresOf(const std::string& experiment,
                                           const std::string& strategy);

// Which strategies a run compares (--strategies), in order: the
// experiment's own ("static", "greedy", and "line-2approx" or
// "circle-1.42"), or any assigner of `assigners` by name, reassigning every
// target every step on the experiment's metric (min-error where the
// assigner supports it, else max-tracks) from the step's estimates; in the
// circle experiment it starts, like the others, from the exact optimum.
// With switch_cost > 0 (--switch-cost) such an assigner keeps a target's
// pair of the step before that much cheaper (AssignmentProblem::switch_cost,
// in the metric's unit); the experiment's own strategies ignore it. Those
// and the metric are looked up by name in the same registries ("exact",
// "greedy", "line-greedy", "line-2approx", "circle-1.42";
// "stereo-z-over-b", "range-gdop"), which must hold the built-ins.
struct StrategyChoice {
  std::vector<std::string> names;               // empty: the experiment's own three
  const AssignerRegistry* assigners = nullptr;  // null: the built-in assigners
  const MetricRegistry* metrics = nullptr;      // null: the built-in metrics
  double switch_cost = 0.0;                     // in [0, kMaxTrackError]
};

// What the command line asks.
struct ExperimentRequest {
  std::string experiment;  // "line" or "circle"; anything else is an InputError
  // A scenario file; empty for the built-in default (the same as
  // scenarios/<experiment>.yaml).
  std::string scenario_path;
  // The most bytes the scenario file may hold (io::ReadTextFile).
  std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes;
  std::optional<int> steps;           // overrides the scenario's, in [1, kMaxExperimentSteps]
  std::optional<std::uint64_t> seed;  // overrides the scenario's
  StrategyChoice strategies;
  ProgressCallback progress;  // may be empty
};

ExperimentResult RunExperiment(const ExperimentRequest& request);

// The --json object, one line plus a newline:
//   {"experiment": "line", "steps": N, "seed": S, "targets": T,
//    "possible_reassignments": (N - 1) T,
//    "strategies": {NAME: {"mse": m, "variance": v, "reassignments": r,
//                          "fallbacks": f}, ...}}
std::string ExperimentJson(const ExperimentResult& result);

// A readable table: per strategy our mse, variance and reassignments beside
// the paper's, each mse also as a ratio to the best strategy's.
std::string ExperimentReport(const ExperimentResult& result);

// The files of --out: summary.json (ExperimentJson), errors.csv (one row per
// step and strategy: step, strategy, squared_error, reassignments,
// fallbacks), the histograms of the per-step squared errors, one panel per
// strategy (Figs. 5 and 12), as errors.png and errors.svg, and, with
// `replay`, replay.html (ExperimentReplay).
OutputFolder ExperimentOutput(const ExperimentResult& result, bool replay = true);

// The replay of a run (replay_recorder.h, docs/replay.md): the sensors on
// their line or circle, and per step and strategy the true positions, the
// estimates, the pairs (their errors unknown: NaN) and, as "not measured",
// the fallbacks; no particles and no candidates. Steps from 0; at most the
// recorder's budget of them (its first 120,000 or so for the line's default
// sizes).
std::string ExperimentReplay(const ExperimentResult& result);

}  // namespace foa::simulation
