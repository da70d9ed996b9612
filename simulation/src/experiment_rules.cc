#include "internal/experiment_rules.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>

#include "circle/circle_assignment.h"
#include "exact/exact_assigner.h"
#include "foa/candidate_set.h"
#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/valid_track_builder.h"
#include "internal/builtin_registries.h"
#include "metrics/range_gdop_metric.h"

namespace foa::simulation::internal {

namespace {

// `assigner` on `candidates`, minimizing the error where it can. With a
// switch cost, the targets' `previous` pairs that are still candidates are
// the warm start whose tracks it is cheaper to keep.
AssignmentResult SolveForPairs(const Assigner& assigner, const CandidateSet& candidates,
                               const Scene& scene, std::span<const TargetBelief> beliefs,
                               std::span<const SensorPair> previous, double switch_cost) {
  std::vector<int> initial;
  if (switch_cost > 0) {
    for (int target = 0; target < static_cast<int>(previous.size()); ++target) {
      const SensorPair& pair = previous[target];
      const int id = pair.tracked() ? candidates.Find(pair.sensor_a, pair.sensor_b, target) : -1;
      if (id >= 0) initial.push_back(id);
    }
  }
  return assigner.Solve({.candidates = candidates,
                         .objective = assigner.traits().supports_min_error ? Objective::kMinError
                                                                           : Objective::kMaxTracks,
                         .scene = &scene,
                         .beliefs = beliefs,
                         .initial = std::move(initial),
                         .switch_cost = switch_cost});
}

}  // namespace

std::vector<SensorPair> AssignPairs(const Assigner& assigner, const CandidateSet& candidates,
                                    const Scene& scene, std::span<const TargetBelief> beliefs,
                                    std::span<const SensorPair> previous, double switch_cost) {
  const AssignmentResult result =
      SolveForPairs(assigner, candidates, scene, beliefs, previous, switch_cost);
  FOA_CHECK(result.status == SolveStatus::kSolved)
      << SolveStatusName(result.status) << ": " << result.message;
  std::vector<SensorPair> pairs(beliefs.size());
  for (int id : result.track_ids) {
    const CandidateTrack& track = candidates[id];
    pairs[track.target] = {track.sensor_a, track.sensor_b};
  }
  return pairs;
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

// circle-1.42 with fixed groups and a warm start (experiment_rules.h).
//
// Group g is the sensors c_0..c_3 = g, g + n, g + 2n, g + 3n, a quarter turn
// apart counter-clockwise; its pair p joins c_p and c_(p+1 mod 4), as in
// circle_assignment.h. A group holds up to two targets on opposite pairs p
// and p + 2; its state is the first target's pair p. ResolveGroup() tries
// "as assigned" first, so handing it the group rotated to start at c_p makes
// "as assigned" the previous step's arrangement.
class CircleGroupRule final : public PairingRule {
 public:
  CircleGroupRule(const Scene& scene, std::vector<SensorPair> first)
      : scene_(scene), quarter_(scene.num_sensors() / 4), first_(std::move(first)) {
    FOA_CHECK(scene.num_sensors() >= 4 && scene.num_sensors() % 4 == 0)
        << "circle-1.42 needs 4n sensors, got " << scene.num_sensors();
  }

  std::vector<SensorPair> Choose(int step, std::span<const TargetBelief> beliefs) override {
    if (step == 0) {
      FormGroups(beliefs);
      return first_;
    }
    return Resolve(beliefs);
  }

 private:
  struct Group {
    std::array<int, 2> targets = {-1, -1};  // the second is -1 for a group of one
    int pair = 0;                           // the first target's pair, 0..3
  };

  int Corner(int group, int corner) const { return group + (corner % 4) * quarter_; }

  SensorPair PairOf(int group, int pair) const {
    const int a = Corner(group, pair);
    const int b = Corner(group, pair + 1);
    return {std::min(a, b), std::max(a, b)};
  }

  // The groups of the least-GDOP assignment among quarter-turn pairs.
  void FormGroups(std::span<const TargetBelief> beliefs) {
    std::vector<CandidateTrack> tracks;
    for (int target = 0; target < static_cast<int>(beliefs.size()); ++target) {
      for (int group = 0; group < quarter_; ++group) {
        for (int pair = 0; pair < 4; ++pair) {
          const SensorPair sensors = PairOf(group, pair);
          const double error =
              PairError(metric_, scene_, beliefs[target], sensors.sensor_a, sensors.sensor_b);
          if (error <= kMaxTrackError) {
            tracks.push_back({sensors.sensor_a, sensors.sensor_b, target, error});
          }
        }
      }
    }
    const CandidateSet candidates(scene_.num_sensors(), static_cast<int>(beliefs.size()),
                                  std::move(tracks));
    const std::vector<SensorPair> pairs = AssignPairs(exact_, candidates, scene_, beliefs);
    groups_.assign(quarter_, Group{});
    for (int target = 0; target < static_cast<int>(pairs.size()); ++target) {
      if (!pairs[target].tracked()) continue;  // stays untracked: a fallback every step
      const int group = pairs[target].sensor_a % quarter_;
      const int low = pairs[target].sensor_a / quarter_;
      const int high = pairs[target].sensor_b / quarter_;
      // (c_p, c_p+1), or (c_0, c_3) for the pair p = 3 that wraps around.
      const int pair = high == low + 1 ? low : 3;
      Group& slot = groups_[group];
      if (slot.targets[0] < 0) {
        slot.targets[0] = target;
        slot.pair = pair;
      } else {
        FOA_CHECK(slot.targets[1] < 0 && (pair - slot.pair + 4) % 4 == 2)
            << "group " << group << ": target " << target << " on pair " << pair << " beside pair "
            << slot.pair;
        slot.targets[1] = target;
      }
    }
  }

  std::vector<SensorPair> Resolve(std::span<const TargetBelief> beliefs) {
    std::vector<SensorPair> pairs(beliefs.size());
    for (int g = 0; g < quarter_; ++g) {
      Group& group = groups_[g];
      if (group.targets[0] < 0) continue;
      std::array<Vec2, 4> rotated;
      for (int c = 0; c < 4; ++c) rotated[c] = scene_.sensors[Corner(g, group.pair + c)].position;
      const bool two = group.targets[1] >= 0;
      const plugins::GroupChoice choice = plugins::ResolveGroup(
          rotated, beliefs[group.targets[0]].mean, two ? &beliefs[group.targets[1]].mean : nullptr);
      const int previous = group.pair;
      group.pair = (previous + choice.first_pair) % 4;
      pairs[group.targets[0]] = PairOf(g, group.pair);
      if (two) pairs[group.targets[1]] = PairOf(g, previous + choice.second_pair);
    }
    return pairs;
  }

  const Scene& scene_;
  const int quarter_;  // n: sensors per quarter turn
  const plugins::RangeGdopMetric metric_;
  const plugins::ExactAssigner exact_;
  const std::vector<SensorPair> first_;
  std::vector<Group> groups_;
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

std::unique_ptr<PairingRule> MakeCircleGroupRule(const Scene& scene,
                                                 std::vector<SensorPair> first) {
  return std::make_unique<CircleGroupRule>(scene, std::move(first));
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
  const AssignerRegistry& assigners =
      choice.assigners != nullptr ? *choice.assigners : Builtins().assigners;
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
