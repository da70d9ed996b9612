// LineTwoApproxAssigner ("line-2approx"): the paper's CamerasOnALine
// (Table 1) for bearing cameras on a line and the error Z / b — pair the
// i-th camera from the left with the (k+i)-th, then give the deepest target
// the longest of those baselines, and so on down (Lemma 4).
//
// Use it for cameras along a road, a corridor or a fence: wherever the
// cameras are collinear and the candidates are rated by "stereo-z-over-b".
//
//   foa::CandidateSet candidates =
//       foa::ValidTrackBuilder().Build(scene, beliefs, foa::plugins::StereoMetric(1));
//   foa::AssignmentResult result = foa::plugins::LineTwoApproxAssigner().Solve(
//       {.candidates = candidates, .objective = foa::Objective::kMinError,
//        .scene = &scene, .beliefs = beliefs});
//
// Guarantee (Theorem 7, Lemmas 5-6): with every pair a candidate, the
// answer's sum of Z / b is at most twice the optimum's, and so is its
// largest Z / b — both at once, each against its own optimum. The factor 2
// is tight (Fig. 4; line_two_approx_assigner_test.cc shows the ratio
// climbing towards 2). It holds for any number of cameras and targets, on
// the k = min(targets, floor(cameras / 2)) tracks chosen as
// line_assignment.h explains: the k shallowest targets on the 2k outermost
// cameras (spare and odd cameras idle).
//
// Running time: O(S + T) for S cameras and T targets after the O(S + T)
// fit — the three sorts are radix sorts (ascending_order.h); the paper's
// O(n log n) with comparison sorts. The candidate lookup adds
// O(candidates) (sensor_triple.h, warning 1).
//
// Warnings:
//  1. Preconditions (kPreconditionFailed, with the offender and the amount):
//     a scene; every sensor a bearing sensor; the cameras collinear within
//     kGeometryTolerance of their extent (camera_line.h).
//  2. The pairing comes from the geometry, not from the candidates. A triple
//     that is not a candidate — pruned by the threshold, an occluder, a field
//     of view or a maximum range — leaves its target untracked; the other
//     tracks are unchanged. What survives pruning: each returned track's
//     Z / b is still at most twice the least maximum Z / b of a full
//     assignment without pruning. No count is promised, which is why
//     kMaxTracks is not offered.
//  3. Targets at depth 0 (on the cameras' line) are left untracked.
//  4. A warm start (problem.initial) is ignored.
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class LineTwoApproxAssigner final : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
