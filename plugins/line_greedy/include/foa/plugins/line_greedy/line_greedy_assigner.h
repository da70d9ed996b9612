// LineGreedyAssigner ("line-greedy"): the greedy baseline of paper 3.2.1
// for cameras on a line — the farthest target takes the longest baseline
// still available, repeatedly. On a line the longest available pair is
// always the outermost free cameras, so the pairs nest: (c_1, c_2k),
// (c_2, c_2k-1), ..., for targets deepest first.
//
// A baseline to compare line-2approx against, not an algorithm to deploy:
// it has no ratio. In Fig. 3 (cameras at 0, 1, 1 + d, 2) it spends the
// widest pair on the deeper target and is left with the two middle cameras,
// baseline d, for the other — an error growing like 1 / d while the optimum
// crosses the pairs and stays bounded (line_greedy_assigner_test.cc).
//
//   foa::AssignmentResult result = foa::plugins::LineGreedyAssigner().Solve(
//       {.candidates = candidates, .objective = foa::Objective::kMinError,
//        .scene = &scene, .beliefs = beliefs});
//
// Counts: like every line assigner (line_assignment.h) it tracks the k
// shallowest targets on the 2k outermost cameras, k = min(targets,
// floor(cameras / 2)) — with spare targets the literal greedy would track the
// deepest ones and drop the shallow, but the objective ranks the count and
// then the total error, and the same choice keeps the baselines comparable.
//
// Running time: O(S + T), radix sorts (ascending_order.h), plus the
// candidate lookup. Preconditions and pruning as line-2approx
// (line_two_approx_assigner.h, warnings 1-4).
#pragma once

#include <vector>

#include "foa/assigner.h"
#include "foa/plugins/line/line_assignment.h"

namespace foa::plugins {

// The nested pairing of 2k sorted cameras: c_i with c_{2k+1-i}, outermost
// first, so the baselines descend.
std::vector<CameraPair> NestedPairs(int num_pairs);

class LineGreedyAssigner final : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
