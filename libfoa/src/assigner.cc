#include "foa/assigner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "foa/check.h"

namespace foa {

const char* ObjectiveName(Objective objective) {
  return objective == Objective::kMaxTracks ? "max-tracks" : "min-error";
}

std::optional<Objective> ParseObjective(std::string_view name) {
  if (name == "max-tracks") return Objective::kMaxTracks;
  if (name == "min-error") return Objective::kMinError;
  return std::nullopt;
}

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kTimeLimitReached:
      return "time-limit-reached";
    case SolveStatus::kPreconditionFailed:
      return "precondition-failed";
    case SolveStatus::kUnsupportedObjective:
      return "unsupported-objective";
  }
  return "unknown";
}

std::string AssignmentResult::BriefReport() const {
  std::ostringstream out;
  out << SolveStatusName(status) << ": " << num_tracks << " tracks, total error " << total_error
      << ", max error " << max_error << ", " << untracked_targets.size() << " untracked, "
      << seconds << " s";
  if (stats.improving_swaps) out << ", " << *stats.improving_swaps << " swaps";
  if (stats.proven_optimal) out << (*stats.proven_optimal ? ", proven optimal" : ", not proven");
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

bool IsPacking(const CandidateSet& candidates, std::span<const int> ids, std::string* why) {
  std::vector<int> sensor_owner(candidates.num_sensors(), -1);
  std::vector<int> target_owner(candidates.num_targets(), -1);
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const int id = ids[i];
    if (id < 0 || id >= candidates.size()) {
      return fail("entry " + std::to_string(i) + " is not a candidate");
    }
    const CandidateTrack& track = candidates[id];
    for (int* owner : {&sensor_owner[track.sensor_a], &sensor_owner[track.sensor_b],
                       &target_owner[track.target]}) {
      if (*owner != -1) {
        return fail("entry " + std::to_string(i) + " conflicts with entry " +
                    std::to_string(*owner));
      }
      *owner = static_cast<int>(i);
    }
  }
  return true;
}

AssignmentResult Assigner::Solve(const AssignmentProblem& problem) const {
  const auto start = std::chrono::steady_clock::now();
  AssignmentResult result;
  const AssignerTraits capabilities = traits();
  std::string why;
  if (!capabilities.Supports(problem.objective)) {
    result.status = SolveStatus::kUnsupportedObjective;
    result.message = std::string("objective ") + ObjectiveName(problem.objective) +
                     " is not supported";
  } else if (capabilities.needs_scene && problem.scene == nullptr) {
    result.status = SolveStatus::kPreconditionFailed;
    result.message = "needs the scene: give the instance in scene form";
  } else if (!IsPacking(problem.candidates, problem.initial, &why)) {
    result.status = SolveStatus::kPreconditionFailed;
    result.message = "the initial assignment is not a packing: " + why;
  } else {
    result.track_ids = Assign(problem, &result);
    FOA_CHECK(IsPacking(problem.candidates, result.track_ids, &why))
        << "the assigner returned a non-packing: " << why;
  }

  const CandidateSet& candidates = problem.candidates;
  std::sort(result.track_ids.begin(), result.track_ids.end(), [&candidates](int x, int y) {
    return candidates[x].target < candidates[y].target;
  });
  std::vector<bool> tracked(candidates.num_targets(), false);
  for (int id : result.track_ids) {
    const CandidateTrack& track = candidates[id];
    tracked[track.target] = true;
    result.total_error += track.error;
    result.max_error = std::max(result.max_error, track.error);
  }
  result.num_tracks = static_cast<int>(result.track_ids.size());
  for (int target = 0; target < candidates.num_targets(); ++target) {
    if (!tracked[target]) result.untracked_targets.push_back(target);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace foa
