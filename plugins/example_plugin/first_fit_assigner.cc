#include "example_plugin/first_fit_assigner.h"

namespace foa::plugins {

AssignerTraits FirstFitAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.max_tracks_ratio = 3.0;
  traits.summary =
      "example plugin: warm start, then candidates in id order, each kept if it fits; a maximal "
      "packing, >= OPT/3 tracks; O(N)";
  return traits;
}

std::vector<int> FirstFitAssigner::Assign(const AssignmentProblem& problem,
                                          AssignmentResult* result) const {
  const CandidateSet& candidates = problem.candidates;
  std::vector<bool> sensor_used(candidates.num_sensors(), false);
  std::vector<bool> target_used(candidates.num_targets(), false);
  std::vector<int> kept;
  auto keep_if_it_fits = [&](int id) {
    const CandidateTrack& track = candidates[id];
    if (sensor_used[track.sensor_a] || sensor_used[track.sensor_b] || target_used[track.target]) {
      return;
    }
    sensor_used[track.sensor_a] = sensor_used[track.sensor_b] = target_used[track.target] = true;
    kept.push_back(id);
  };
  // Solve() checked that the warm start is a packing, so all of it fits.
  for (int id : problem.initial) keep_if_it_fits(id);
  for (int id = 0; id < candidates.size(); ++id) keep_if_it_fits(id);
  // A figure of its own: "stats": {"skipped": ...} in the assignment JSON.
  result->stats.figures.Set("skipped", candidates.size() - static_cast<int>(kept.size()));
  return kept;
}

}  // namespace foa::plugins
