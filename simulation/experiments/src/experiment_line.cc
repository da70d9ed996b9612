// The cameras-on-a-line experiment's run (line_experiment.h); its scenario
// is read in scenarios/ (experiment_scenario.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/filters/triangulation.h"
#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/line_experiment.h"
#include "internal/experiment_rules.h"

namespace foa::simulation {
namespace {

// The triangulations of one step, shared by the strategies: a target
// measured by the same pair gives the same two bearings in every strategy
// (common random numbers: the noise is keyed by step, camera and target),
// so it is triangulated once. A handful of entries a step: a linear search.
class StepFixes {
 public:
  StepFixes(const Scene& scene, const CommonRandomNumbers& noise, double sigma)
      : scene_(scene), noise_(noise), sigma_(sigma) {}

  void Start(int step) {
    step_ = step;
    entries_.clear();
  }

  // The triangulated position of `target` (truly at `truth`) by `pair`, or
  // nullopt when the triangulation is degenerate (status not ok).
  std::optional<Vec2> Fix(int target, const SensorPair& pair, const Vec2& truth) {
    for (const Entry& entry : entries_) {
      if (entry.target == target && entry.pair == pair) return entry.position;
    }
    const Sensor& a = scene_.sensors[pair.sensor_a];
    const Sensor& b = scene_.sensors[pair.sensor_b];
    const filters::TriangulationResult fix = filters::Triangulate(
        a, Bearing(pair.sensor_a, target, truth), b, Bearing(pair.sensor_b, target, truth));
    entries_.push_back({target, pair, fix.ok() ? std::optional<Vec2>(fix.position) : std::nullopt});
    return entries_.back().position;
  }

 private:
  struct Entry {
    int target;
    SensorPair pair;
    std::optional<Vec2> position;
  };

  // The true bearing from the camera to the target plus its noise, rad.
  double Bearing(int camera, int target, const Vec2& truth) const {
    const Vec2 d = truth - scene_.sensors[camera].position;
    return std::atan2(d.y(), d.x()) + sigma_ * noise_.Normal(step_, camera, target);
  }

  const Scene& scene_;
  const CommonRandomNumbers& noise_;
  double sigma_;
  int step_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace

ExperimentResult RunLineExperiment(const LineScenario& scenario, const ProgressCallback& progress,
                                   const StrategyChoice& choice) {
  std::string why;
  FOA_CHECK(scenario.IsValid(&why)) << why;
  const auto start_time = std::chrono::steady_clock::now();
  const Scene scene = LineScene(scenario);
  const Region region = Region::Box(scenario.region_min, scenario.region_max);
  const int steps = scenario.steps;
  const int targets = scenario.num_targets;

  ExperimentResult result = internal::StartRun(
      "line", scenario, targets,
      {.region = region, .motion = TruthMotion::kRandomWalk, .step_sigma = scenario.step_sigma},
      0.0, scene, "stereo-z-over-b");

  // Each strategy's estimates; step 0 is assigned on the true starts.
  std::vector<TargetBelief> start(targets);
  for (int target = 0; target < targets; ++target) {
    start[target].mean = result.truth.position(0, target);
  }
  const internal::Registries registries = internal::RegistriesOf(choice);
  const std::unique_ptr<ErrorMetric> metric = registries.metrics.Create(result.metric);
  const auto reassign = [&](const char* assigner) {
    return internal::MakeReassignRule(scene, *metric, registries.assigners.Create(assigner));
  };
  const internal::OwnStrategy own[] = {
      {"static",
       [&] {
         return internal::MakeStaticRule(
             internal::AssignPairs(*registries.assigners.Create("exact"), scene, start, *metric));
       }},
      {"greedy",
       [&] {
         return reassign(scenario.greedy == LineScenario::Greedy::kLineGreedy ? "line-greedy"
                                                                              : "greedy");
       }},
      {"line-2approx", [&] { return reassign("line-2approx"); }},
  };
  std::vector<internal::Strategy> strategies = internal::MakeStrategies(
      choice, own, {.scene = scene, .metric = *metric, .start = start, .first = {}}, steps,
      targets);
  std::vector<std::vector<TargetBelief>> estimates(strategies.size(), start);

  const CommonRandomNumbers noise(scenario.seed);
  StepFixes fixes(scene, noise, Radians(scenario.bearing_sigma_deg));
  ProgressMeter meter(progress, steps);
  for (int step = 0; step < steps; ++step) {
    fixes.Start(step);
    for (std::size_t s = 0; s < strategies.size(); ++s) {
      std::vector<TargetBelief>& beliefs = estimates[s];
      const std::vector<SensorPair> pairs = strategies[s].rule->Choose(step, beliefs);
      StrategyOutcome& outcome = strategies[s].outcome;
      for (int target = 0; target < targets; ++target) {
        TargetStep& record = outcome.records[static_cast<std::size_t>(step) * targets + target];
        const Vec2& truth = result.truth.position(step, target);
        record.assigned_on = beliefs[target].mean;
        record.pair = pairs[target];
        const std::optional<Vec2> fix =
            record.pair.tracked() ? fixes.Fix(target, record.pair, truth) : std::nullopt;
        // A degenerate triangulation (or no pair) keeps the previous estimate.
        if (fix) beliefs[target].mean = *fix;
        record.fallback = !fix.has_value();
        record.estimate = beliefs[target].mean;
        record.squared_error = (record.estimate - truth).squaredNorm();
      }
    }
    meter.Advance();
  }
  meter.Finish();
  internal::FinishRun(&strategies, start_time, &result);
  return result;
}

}  // namespace foa::simulation
