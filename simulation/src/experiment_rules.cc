#include "internal/experiment_rules.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "foa/candidate_set.h"
#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/plugins/builtins.h"
#include "foa/valid_track_builder.h"

namespace foa::simulation::internal {

namespace {

// `assigner` on `candidates`, minimizing the error where it can, from the
// warm start `initial` (candidate ids) with `switch_cost`.
AssignmentResult SolveForPairs(const Assigner& assigner, const CandidateSet& candidates,
                               const Scene& scene, std::span<const TargetBelief> beliefs,
                               std::vector<int> initial, double switch_cost) {
  return assigner.Solve({.candidates = candidates,
                         .objective = assigner.traits().supports_min_error ? Objective::kMinError
                                                                           : Objective::kMaxTracks,
                         .scene = &scene,
                         .beliefs = beliefs,
                         .initial = std::move(initial),
                         .switch_cost = switch_cost});
}

// The ids of the targets' `pairs` (pair k of target k) that are still
// candidates.
std::vector<int> CandidateIdsOf(const CandidateSet& candidates, std::span<const SensorPair> pairs) {
  std::vector<int> ids;
  for (int target = 0; target < static_cast<int>(pairs.size()); ++target) {
    const SensorPair& pair = pairs[target];
    const int id = pair.tracked() ? candidates.Find(pair.sensor_a, pair.sensor_b, target) : -1;
    if (id >= 0) ids.push_back(id);
  }
  return ids;
}

// The pair of every target in `result` (which must be solved, FOA_CHECK);
// {-1, -1} for the untracked.
std::vector<SensorPair> PairsOf(const AssignmentResult& result, const CandidateSet& candidates,
                                std::size_t num_targets) {
  FOA_CHECK(result.status == SolveStatus::kSolved)
      << SolveStatusName(result.status) << ": " << result.message;
  std::vector<SensorPair> pairs(num_targets);
  for (int id : result.track_ids) {
    const CandidateTrack& track = candidates[id];
    pairs[track.target] = {track.sensor_a, track.sensor_b};
  }
  return pairs;
}

}  // namespace

Registries RegistriesOf(const StrategyChoice& choice) {
  return {
      .metrics = choice.metrics != nullptr ? *choice.metrics : plugins::Builtins().metrics,
      .assigners = choice.assigners != nullptr ? *choice.assigners : plugins::Builtins().assigners};
}

std::vector<SensorPair> AssignPairs(const Assigner& assigner, const CandidateSet& candidates,
                                    const Scene& scene, std::span<const TargetBelief> beliefs,
                                    std::span<const SensorPair> previous, double switch_cost) {
  // With a switch cost, the targets' previous pairs are the warm start whose
  // tracks it is cheaper to keep.
  std::vector<int> initial;
  if (switch_cost > 0) initial = CandidateIdsOf(candidates, previous);
  return PairsOf(
      SolveForPairs(assigner, candidates, scene, beliefs, std::move(initial), switch_cost),
      candidates, beliefs.size());
}

std::vector<SensorPair> AssignPairs(const Assigner& assigner, const Scene& scene,
                                    std::span<const TargetBelief> beliefs,
                                    const ErrorMetric& metric, std::span<const SensorPair> previous,
                                    double switch_cost) {
  const CandidateSet candidates = ValidTrackBuilder().Build(scene, beliefs, metric);
  return AssignPairs(assigner, candidates, scene, beliefs, previous, switch_cost);
}

namespace {

class StaticRule final : public PairingRule {
 public:
  explicit StaticRule(std::vector<SensorPair> pairs) : pairs_(std::move(pairs)) {}

  std::vector<SensorPair> Choose(int, std::span<const TargetBelief>) override { return pairs_; }

 private:
  std::vector<SensorPair> pairs_;
};

class ReassignRule final : public PairingRule {
 public:
  ReassignRule(const Scene& scene, const ErrorMetric& metric, std::unique_ptr<Assigner> each,
               std::vector<SensorPair> first, double switch_cost)
      : scene_(scene),
        metric_(metric),
        each_(std::move(each)),
        first_(std::move(first)),
        switch_cost_(switch_cost) {}

  std::vector<SensorPair> Choose(int step, std::span<const TargetBelief> beliefs) override {
    previous_ = step == 0 && !first_.empty()
                    ? first_
                    : AssignPairs(*each_, scene_, beliefs, metric_, previous_, switch_cost_);
    return previous_;
  }

 private:
  const Scene& scene_;
  const ErrorMetric& metric_;
  std::unique_ptr<Assigner> each_;
  std::vector<SensorPair> first_;
  const double switch_cost_;
  std::vector<SensorPair> previous_;  // the last step's pairs
};

// circle-1.42 with fixed groups (experiment_rules.h). Group g is the
// sensors g, g + n, g + 2n, g + 3n, a quarter turn apart counter-clockwise
// (as CircleScene() lists them); its pairs join neighbours. The rule's warm
// start is its last answer, and at step 1 the least-GDOP assignment among
// those pairs on the step-0 estimates, which so fixes the groups.
class CircleGroupRule final : public PairingRule {
 public:
  CircleGroupRule(const Scene& scene, const ErrorMetric& metric, std::unique_ptr<Assigner> exact,
                  std::unique_ptr<Assigner> circle, std::vector<SensorPair> first)
      : scene_(scene),
        metric_(metric),
        quarter_(scene.num_sensors() / 4),
        exact_(std::move(exact)),
        circle_(std::move(circle)),
        first_(std::move(first)) {
    FOA_CHECK(scene.num_sensors() >= 4 && scene.num_sensors() % 4 == 0)
        << "circle-1.42 needs 4n sensors, got " << scene.num_sensors();
  }

  std::vector<SensorPair> Choose(int step, std::span<const TargetBelief> beliefs) override {
    if (step == 0) {
      warm_start_ = QuarterTurnOptimum(beliefs);
      pairs_ = first_;
      return pairs_;
    }
    const CandidateSet candidates = ValidTrackBuilder().Build(scene_, beliefs, metric_);
    const AssignmentResult result = SolveForPairs(*circle_, candidates, scene_, beliefs,
                                                  CandidateIdsOf(candidates, warm_start_), 0.0);
    // An estimate outside the circle fails the assigner's precondition: the
    // pairs stay as they were until the estimates are back inside.
    if (result.status == SolveStatus::kPreconditionFailed) return pairs_;
    pairs_ = warm_start_ = PairsOf(result, candidates, beliefs.size());
    return pairs_;
  }

 private:
  // The least-GDOP assignment on the quarter-turn pairs, (g + p n, g + (p +
  // 1) n) of every group g and p = 0..3.
  std::vector<SensorPair> QuarterTurnOptimum(std::span<const TargetBelief> beliefs) const {
    std::vector<CandidateTrack> tracks;
    for (int target = 0; target < static_cast<int>(beliefs.size()); ++target) {
      for (int group = 0; group < quarter_; ++group) {
        for (int pair = 0; pair < 4; ++pair) {
          const int c = group + pair * quarter_;
          const int d = group + ((pair + 1) % 4) * quarter_;
          const int a = std::min(c, d);
          const int b = std::max(c, d);
          const double error = PairError(metric_, scene_, beliefs[target], a, b);
          if (error <= kMaxTrackError) tracks.push_back({a, b, target, error});
        }
      }
    }
    const CandidateSet candidates(scene_.num_sensors(), static_cast<int>(beliefs.size()),
                                  std::move(tracks));
    return AssignPairs(*exact_, candidates, scene_, beliefs);
  }

  const Scene& scene_;
  const ErrorMetric& metric_;
  const int quarter_;  // n: sensors per quarter turn
  std::unique_ptr<Assigner> exact_;
  std::unique_ptr<Assigner> circle_;
  const std::vector<SensorPair> first_;
  std::vector<SensorPair> warm_start_;  // the groups and their arrangements
  std::vector<SensorPair> pairs_;       // the last step's pairs
};

}  // namespace

std::unique_ptr<PairingRule> MakeStaticRule(std::vector<SensorPair> pairs) {
  return std::make_unique<StaticRule>(std::move(pairs));
}

std::unique_ptr<PairingRule> MakeReassignRule(const Scene& scene, const ErrorMetric& metric,
                                              std::unique_ptr<Assigner> each,
                                              std::vector<SensorPair> first, double switch_cost) {
  return std::make_unique<ReassignRule>(scene, metric, std::move(each), std::move(first),
                                        switch_cost);
}

std::unique_ptr<PairingRule> MakeCircleGroupRule(const Scene& scene, const ErrorMetric& metric,
                                                 const AssignerRegistry& assigners,
                                                 std::vector<SensorPair> first) {
  return std::make_unique<CircleGroupRule>(scene, metric, assigners.Create("exact"),
                                           assigners.Create("circle-1.42"), std::move(first));
}

std::vector<Strategy> MakeStrategies(const StrategyChoice& choice, std::span<const OwnStrategy> own,
                                     const RuleSetting& setting, int steps, int num_targets) {
  const auto fail = [](const std::string& message) {
    throw InputError("command line", "--strategies", message);
  };
  std::vector<std::string> names = choice.names;
  if (names.empty()) {
    for (const OwnStrategy& strategy : own) names.push_back(strategy.name);
  }
  const AssignerRegistry& assigners = RegistriesOf(choice).assigners;
  const auto own_named = [own](const std::string& name) {
    return std::find_if(own.begin(), own.end(),
                        [&name](const OwnStrategy& strategy) { return strategy.name == name; });
  };
  std::vector<Strategy> strategies;
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!seen.insert(name).second) fail("'" + name + "' is named twice");
    std::unique_ptr<PairingRule> rule;
    if (const auto mine = own_named(name); mine != own.end()) {
      rule = mine->make();
    } else if (!assigners.Contains(name)) {
      std::string known;
      for (const OwnStrategy& strategy : own) known += strategy.name + ", ";
      for (const std::string& assigner : assigners.names()) {
        if (own_named(assigner) == own.end()) known += assigner + ", ";
      }
      fail("unknown strategy '" + name + "' (known: " + known.substr(0, known.size() - 2) + ")");
    } else {
      std::unique_ptr<Assigner> assigner = assigners.Create(name, "command line", "--strategies");
      const CandidateSet candidates =
          ValidTrackBuilder().Build(setting.scene, setting.start, setting.metric);
      const AssignmentResult trial = SolveForPairs(*assigner, candidates, setting.scene,
                                                   setting.start, {}, choice.switch_cost);
      if (trial.status != SolveStatus::kSolved) {
        fail("assigner '" + name + "' cannot run here: " + trial.message);
      }
      rule = MakeReassignRule(setting.scene, setting.metric, std::move(assigner), setting.first,
                              choice.switch_cost);
    }
    strategies.push_back({std::move(rule), StartOutcome(name, steps, num_targets)});
  }
  return strategies;
}

StrategyOutcome StartOutcome(std::string name, int steps, int num_targets) {
  StrategyOutcome outcome;
  outcome.name = std::move(name);
  outcome.num_targets = num_targets;
  outcome.records.resize(static_cast<std::size_t>(steps) * num_targets);
  return outcome;
}

void FinishRun(std::vector<Strategy>* strategies, std::chrono::steady_clock::time_point start,
               ExperimentResult* result) {
  for (Strategy& strategy : *strategies) {
    FinishOutcome(&strategy.outcome);
    result->strategies.push_back(std::move(strategy.outcome));
  }
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void FinishOutcome(StrategyOutcome* outcome) {
  const int targets = outcome->num_targets;
  const int steps = targets > 0 ? static_cast<int>(outcome->records.size()) / targets : 0;
  outcome->squared_errors.assign(steps, 0.0);
  outcome->reassignments_per_step.assign(steps, 0);
  outcome->reassignments = 0;
  outcome->fallbacks = 0;
  for (int step = 0; step < steps; ++step) {
    double sum = 0.0;
    for (int target = 0; target < targets; ++target) {
      const TargetStep& record = outcome->record(step, target);
      sum += record.squared_error;
      outcome->fallbacks += record.fallback ? 1 : 0;
      if (step > 0 && !(record.pair == outcome->record(step - 1, target).pair)) {
        ++outcome->reassignments_per_step[step];
      }
    }
    outcome->squared_errors[step] = sum / targets;
    FOA_CHECK(std::isfinite(outcome->squared_errors[step]))
        << outcome->name << ", step " << step << ": per-step squared error "
        << outcome->squared_errors[step];
    outcome->reassignments += outcome->reassignments_per_step[step];
  }
  outcome->statistics = ComputeStatistics(outcome->squared_errors);
  FOA_CHECK(std::isfinite(outcome->statistics.mean) && std::isfinite(outcome->statistics.variance))
      << outcome->name << ": mse " << outcome->statistics.mean << ", variance "
      << outcome->statistics.variance;
}

}  // namespace foa::simulation::internal
