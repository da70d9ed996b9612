#include "foa/attention_planner.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "foa/input_error.h"

namespace foa {
namespace {

const char* const kSource = "planner";
const char* const kGreedy = "greedy";

}  // namespace

bool AttentionPlanner::Options::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  std::string builder_why;
  if (!builder.IsValid(&builder_why)) return fail("builder." + builder_why);
  if (!(switch_cost >= 0 && switch_cost <= kMaxTrackError)) {
    return fail("switch_cost: must be in [0, 1e300]");
  }
  if (switch_cost > 0 && warm_start != WarmStart::kPrevious) {
    return fail("switch_cost: needs warm_start kPrevious, the assignment whose pairs it keeps");
  }
  if (!(time_limit_seconds > 0)) return fail("time_limit_seconds: must be > 0");
  return true;
}

std::string AttentionPlanner::Summary::BriefReport() const {
  std::ostringstream out;
  out << num_candidates << " candidates, warm start " << warm_start_tracks << " tracks; "
      << assignment.BriefReport() << "; build " << build_seconds << " s (metric " << metric_seconds
      << " s), assign " << assign_seconds << " s";
  return out.str();
}

AttentionPlanner::AttentionPlanner(Options options, const MetricRegistry& metrics,
                                   const AssignerRegistry& assigners)
    : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) {
    const std::size_t colon = why.find(':');
    throw InputError(kSource, why.substr(0, colon), why.substr(colon + 2));
  }
  metric_ = metrics.Create(options_.metric, kSource, "metric");
  const bool from_greedy = options_.warm_start == WarmStart::kGreedy;
  if (from_greedy) greedy_ = assigners.Create(kGreedy, kSource, "warm_start");
  // Greedy from greedy's own answer would only repeat it.
  if (!(from_greedy && options_.assigner == kGreedy && options_.assigner_parameters.empty())) {
    assigner_ = assigners.Create(options_.assigner, options_.assigner_parameters, kSource,
                                 "assigner", "assigner_parameters");
  }
  if (assigner_ != nullptr && !assigner_->traits().Supports(options_.objective)) {
    throw InputError(kSource, "objective",
                     "assigner '" + options_.assigner + "' does not support objective " +
                         ObjectiveName(options_.objective));
  }
  builder_ = ValidTrackBuilder(options_.builder);
}

AttentionPlanner::Summary AttentionPlanner::Plan(const Scene& scene,
                                                 std::span<const TargetBelief> beliefs) {
  Summary summary;
  Plan(scene, beliefs, &summary);
  return summary;
}

void AttentionPlanner::Plan(const Scene& scene, std::span<const TargetBelief> beliefs,
                            Summary* plan) {
  Summary& summary = *plan;
  ValidTrackBuilder::Summary built;
  builder_.Build(scene, beliefs, *metric_, &summary.candidates, &builder_workspace_, &built);
  const CandidateSet& candidates = summary.candidates;
  summary.num_candidates = candidates.size();
  summary.metric_seconds = built.metric_seconds;
  summary.build_seconds = built.seconds;
  summary.assign_seconds = 0.0;
  summary.assignment = {};
  summary.tracks.clear();

  AssignmentProblem problem{.candidates = candidates,
                            .objective = options_.objective,
                            .scene = &scene,
                            .beliefs = beliefs,
                            .time_limit_seconds = options_.time_limit_seconds,
                            .bound = options_.bound,
                            .num_threads = options_.builder.num_threads,
                            .switch_cost = options_.switch_cost};
  if (greedy_ != nullptr) {
    AssignmentResult greedy = greedy_->Solve(problem);
    summary.assign_seconds += greedy.seconds;
    problem.initial = greedy.track_ids;
    if (assigner_ == nullptr) summary.assignment = std::move(greedy);
  } else {
    for (const CandidateTrack& track : previous_) {
      if (track.target >= candidates.num_targets()) continue;  // the target is gone
      const int id = candidates.Find(track.sensor_a, track.sensor_b, track.target);
      if (id >= 0) problem.initial.push_back(id);
    }
  }
  summary.warm_start_tracks = static_cast<int>(problem.initial.size());
  if (assigner_ != nullptr) {
    summary.assignment = assigner_->Solve(problem);
    summary.assign_seconds += summary.assignment.seconds;
  }
  for (int id : summary.assignment.track_ids) summary.tracks.push_back(candidates[id]);
  previous_ = summary.tracks;
}

}  // namespace foa
