#include "foa/plugins/line_greedy/line_greedy_assigner.h"

#include "foa/plugins/line/camera_line.h"

namespace foa::plugins {

std::vector<CameraPair> NestedPairs(int num_pairs) {
  std::vector<CameraPair> pairs(num_pairs);
  for (int i = 0; i < num_pairs; ++i) pairs[i] = {i, 2 * num_pairs - 1 - i};
  return pairs;
}

AssignerTraits LineGreedyAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_min_error = true;
  traits.needs_scene = true;
  traits.summary =
      "3.2.1 baseline: cameras on a line, farthest target takes the longest free baseline; no "
      "ratio (Fig. 3); O(n) radix sorts";
  return traits;
}

std::vector<int> LineGreedyAssigner::Assign(const AssignmentProblem& problem,
                                            AssignmentResult* result) const {
  return AssignOnCameraLine(
      "line-greedy", problem, result, [](const CameraLine& camera_line, AssignmentResult*) {
        const SortedLine line = SortLine(camera_line.positions, camera_line.depths);
        // The nested baselines already descend, so Lemma 4 hands them out
        // exactly in greedy's order.
        return AssignByDepth(line, NestedPairs(line.num_pairs()));
      });
}

}  // namespace foa::plugins
