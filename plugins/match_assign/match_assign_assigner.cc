#include "foa/plugins/match_assign/match_assign_assigner.h"

#include <cmath>

#include "foa/plugins/line/camera_line.h"
#include "foa/plugins/line/line_assignment.h"
#include "match_assign/lemon_matching.h"

namespace foa::plugins {
namespace {

// A maximum-total-baseline perfect matching of the line's cameras, as pairs
// (lower index first).
std::vector<CameraPair> MaxBaselinePairs(const SortedLine& line) {
  const int n = static_cast<int>(line.positions.size());
  std::vector<double> weights(static_cast<std::size_t>(n) * n, 0.0);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      weights[static_cast<std::size_t>(u) * n + v] =
          std::abs(line.positions[v] - line.positions[u]);
    }
  }
  const std::vector<int> mate = MaxWeightPerfectMatching(n, weights);
  std::vector<CameraPair> pairs;
  for (int u = 0; u < n; ++u) {
    if (u < mate[u]) pairs.push_back({u, mate[u]});
  }
  return pairs;
}

}  // namespace

AssignerTraits MatchAssignAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_min_error = true;
  traits.needs_scene = true;
  traits.summary =
      "3.2.1 baseline: cameras on a line, max-total-baseline matching (LEMON) then Lemma 4; no "
      "ratio (Fig. 3); O(n^3 log n)";
  return traits;
}

std::vector<int> MatchAssignAssigner::Assign(const AssignmentProblem& problem,
                                             AssignmentResult* result) const {
  return AssignOnCameraLine(
      "match-assign", problem, result, [](const CameraLine& camera_line, AssignmentResult*) {
        const SortedLine line = SortLine(camera_line.positions, camera_line.depths);
        return AssignByDepth(line, MaxBaselinePairs(line));
      });
}

}  // namespace foa::plugins
