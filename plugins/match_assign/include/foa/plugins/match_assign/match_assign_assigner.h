// MatchAssignAssigner ("match-assign"): the Match-Assign heuristic of paper
// 3.2.1 for cameras on a line — a perfect matching of the cameras with the
// largest total baseline (LEMON's blossom algorithm, lemon_matching.h), then
// Lemma 4: the deepest target takes the longest matched baseline.
//
// A baseline to compare line-2approx against; it has no ratio. On a line the
// maximum matchings are exactly the ways of joining each of the k left
// cameras to one of the k right ones — all have total baseline
// (sum of the right positions) - (sum of the left ones) — and which one the
// matching library returns decides the error. Table 1's pairing is one of
// them, and so is greedy's nested pairing, which Fig. 3 makes arbitrarily
// bad; LEMON 1.3.1 returns the nested one there
// (match_assign_assigner_test.cc). The paper's own example of 3.2.1 does not
// show this: see docs/paper-notes.md.
//
//   foa::AssignmentResult result = foa::plugins::MatchAssignAssigner().Solve(
//       {.candidates = candidates, .objective = foa::Objective::kMinError,
//        .scene = &scene, .beliefs = beliefs});
//
// Counts: the matching is over the 2k outermost cameras, k = min(targets,
// floor(cameras / 2)), and the k shallowest targets are tracked
// (line_assignment.h) — a matching of k pairs of the largest total baseline
// over all the cameras is one over those 2k.
//
// Running time: O(k^3 log k) for the matching on the complete graph of 2k
// cameras (4 k^2 weights in memory), plus the radix sorts and the candidate
// lookup. Preconditions and pruning as line-2approx
// (line_two_approx_assigner.h, warnings 1-4).
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class MatchAssignAssigner final : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
