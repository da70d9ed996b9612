// The strategies of the experiments as pairing rules — each step, the pair
// of every target from the estimates the step starts with — and the
// bookkeeping of a run (experiment.h): StartRun() draws its truth,
// FinishRun() turns each strategy's per-(step, target) records into its
// outcome.
//
//   ExperimentResult result = StartRun("line", scenario, targets, motion, 0.0);
//   std::vector<Strategy> strategies = MakeStrategies(choice, own, setting, steps, targets);
//   for (int step = 0; step < steps; ++step) { ... strategy.rule->Choose(step, beliefs) ... }
//   FinishRun(&strategies, start_time, &result);
//
// Warnings:
//  1. Private to the experiments; the strategies' names and their order are
//     the --strategies contract of docs/cli.md.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/registry.h"
#include "foa/scene.h"
#include "foa/simulation/experiment.h"
#include "foa/simulation/region.h"
#include "foa/simulation/trajectory.h"
#include "foa/target_belief.h"

namespace foa::simulation::internal {

// The pseudo-sensor streams of an experiment's CommonRandomNumbers, apart
// from the truth's (-1) and from every real sensor's (>= 0), so one seed
// serves all: a sensor's measurement noise is keyed (step, sensor, target).
inline constexpr int kStartStream = -2;            // random starts and headings
inline constexpr int kOdometryStream = -3;         // circle: odometry noise
inline constexpr int kInitialEstimateStream = -4;  // circle: the filters' starts

// Where an experiment looks its metric and its assigners up by name: the
// choice's registries, or the built-ins (plugins::Builtins()).
struct Registries {
  const MetricRegistry& metrics;
  const AssignerRegistry& assigners;
};
Registries RegistriesOf(const StrategyChoice& choice);

// The pair of every target under `assigner` (objective kMinError, or
// kMaxTracks for an assigner without it) on the
// candidates `metric` rates for `beliefs` (every pair of finite error);
// untracked targets get {-1, -1}. With switch_cost > 0 a target keeping its
// `previous` pair costs that much less (AssignmentProblem::switch_cost). The assigner must solve
// (kSolved): the experiments build scenes that meet every precondition, so anything else is a
// broken invariant.
std::vector<SensorPair> AssignPairs(const Assigner& assigner, const Scene& scene,
                                    std::span<const TargetBelief> beliefs,
                                    const ErrorMetric& metric,
                                    std::span<const SensorPair> previous = {},
                                    double switch_cost = 0.0);
// The same on given candidates.
std::vector<SensorPair> AssignPairs(const Assigner& assigner, const CandidateSet& candidates,
                                    const Scene& scene, std::span<const TargetBelief> beliefs,
                                    std::span<const SensorPair> previous = {},
                                    double switch_cost = 0.0);

class PairingRule {
 public:
  virtual ~PairingRule() = default;
  // The pair of every target at `step` (0, 1, 2, ... in order), chosen on
  // `beliefs`, one per target.
  virtual std::vector<SensorPair> Choose(int step, std::span<const TargetBelief> beliefs) = 0;
};

// static: `pairs` at every step.
std::unique_ptr<PairingRule> MakeStaticRule(std::vector<SensorPair> pairs);
// Reassigned every step by `each`, keeping the last step's pair of a target
// `switch_cost` cheaper; step 0 takes `first` instead when it is not empty.
std::unique_ptr<PairingRule> MakeReassignRule(const Scene& scene, const ErrorMetric& metric,
                                              std::unique_ptr<Assigner> each,
                                              std::vector<SensorPair> first = {},
                                              double switch_cost = 0.0);
// circle-1.42 (circle_experiment.h): step 0 takes `first` (the exact
// optimum); the groups are fixed then by the least-GDOP assignment on
// quarter-turn pairs (`assigners`' "exact" on those pairs, rated by
// `metric`); from step 1 `assigners`' "circle-1.42", warm-started at its
// previous answer, which keeps the groups (circle_assigner.h, warning 4).
// A step whose estimates it refuses (one outside the circle) keeps the
// pairs of the step before. `scene`'s sensors must be 4n range sensors
// equally spaced counter-clockwise (sensor s at angle 2 pi s / 4n), as
// CircleScene() makes: the quarter-turn pairs are (g + p n, g + (p + 1) n).
std::unique_ptr<PairingRule> MakeCircleGroupRule(const Scene& scene, const ErrorMetric& metric,
                                                 const AssignerRegistry& assigners,
                                                 std::vector<SensorPair> first);

// One strategy of a run: its rule and what it recorded.
struct Strategy {
  std::unique_ptr<PairingRule> rule;
  StrategyOutcome outcome;
};

// A strategy an experiment defines itself: its name and its rule's maker.
struct OwnStrategy {
  std::string name;
  std::function<std::unique_ptr<PairingRule>()> make;
};

// Where an assigner strategy runs: its scene and metric, the estimates of
// step 0, and the pairs of step 0 (empty: assigned on those estimates).
struct RuleSetting {
  const Scene& scene;
  const ErrorMetric& metric;
  std::span<const TargetBelief> start;
  std::vector<SensorPair> first;
};

// The strategies `choice` names (experiment.h; empty: every one of `own`),
// sized for steps x num_targets. An assigner is tried on setting.start
// first, so a name that is unknown or given twice, or an assigner whose
// precondition the scene fails, is an InputError at --strategies before
// anything runs.
std::vector<Strategy> MakeStrategies(const StrategyChoice& choice, std::span<const OwnStrategy> own,
                                     const RuleSetting& setting, int steps, int num_targets);

// `count` positions uniform in `region` (Region::UniformPoint), drawn from
// `seed` on kStartStream; or `explicit_starts` when given. Velocities:
// `speed` m/s along a uniform heading (drawn in both cases, so the positions
// do not depend on it).
std::vector<TargetStart> MakeStarts(const std::vector<Vec2>& explicit_starts, int count,
                                    const Region& region, double speed, std::uint64_t seed);

// What a run of `experiment` on `scenario` (a LineScenario or a
// CircleScenario) simulates before any strategy tracks it: its source,
// steps, seed and `num_targets`, its `scene`, its `metric`'s name, and the
// truth over steps 0 .. steps - 1 — the targets move by `motion` (region
// included) from MakeStarts(the scenario's starts, ..., speed), all drawn
// from the scenario's seed.
template <typename Scenario>
ExperimentResult StartRun(const std::string& experiment, const Scenario& scenario, int num_targets,
                          const TrajectoryOptions& motion, double speed, const Scene& scene,
                          const std::string& metric) {
  ExperimentResult result;
  result.experiment = experiment;
  result.scenario = scenario.source;
  result.scene = scene;
  result.region = motion.region;
  result.metric = metric;
  result.steps = scenario.steps;
  result.seed = scenario.seed;
  result.num_targets = num_targets;
  result.truth = GenerateTrajectories(
      motion, MakeStarts(scenario.starts, num_targets, motion.region, speed, scenario.seed),
      scenario.steps - 1, scenario.seed);
  return result;
}

// An outcome with its records sized for steps x num_targets.
StrategyOutcome StartOutcome(std::string name, int steps, int num_targets);
// Fills the per-step means, the reassignments, the fallbacks and the
// statistics from outcome->records. Every per-step squared error, the mse
// and the variance must be finite (FOA_CHECK): the runs never produce NaN
// or infinity, and the JSON would carry them as null.
void FinishOutcome(StrategyOutcome* outcome);
// Finishes every strategy's outcome, moves them into `result`, and sets its
// wall time since `start`.
void FinishRun(std::vector<Strategy>* strategies, std::chrono::steady_clock::time_point start,
               ExperimentResult* result);

}  // namespace foa::simulation::internal
