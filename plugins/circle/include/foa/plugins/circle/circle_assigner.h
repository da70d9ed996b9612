// CircleAssigner ("circle-1.42"): the paper's algorithm for range sensors
// equally spaced on a circle and the error 1 / sin(angle at the target)
// (section 3.3, Theorem 16): pair each sensor with the one a quarter turn
// away, assign the targets arbitrarily, then swap targets or pairs within
// each group of four sensors until no target is in its pair's defective
// region (circle_assignment.h).
//
// Use it for a ring of range beacons around a work area, with candidates
// rated by "range-gdop".
//
//   foa::CandidateSet candidates =
//       foa::ValidTrackBuilder().Build(scene, beliefs, foa::plugins::RangeGdopMetric());
//   foa::AssignmentResult result = foa::plugins::CircleAssigner().Solve(
//       {.candidates = candidates, .objective = foa::Objective::kMinError,
//        .scene = &scene, .beliefs = beliefs});
//
// Guarantee: every tracked target's error is at most sqrt 2 = 1.41421...
// (1 / sin(3 pi / 4)), and no pair can give a target less than 1. So the
// answer is within sqrt 2 of the least total error AND of the least largest
// error (Theorem 16's "1.42-approximation" for both), target by target
// even. The declared min_error_ratio, 1.42, is the paper's rounding up of
// sqrt 2 and bounds total error / optimal total error. The bound holds for
// any number of targets (the first 4n / 2 = 2n by index are tracked when
// there are more) and fails only for two targets of a group on one sensor.
//
// Running time: O(N + T) for N sensors and T targets (the paper's O(n)),
// one atan2 per sensor; plus the candidate lookup.
//
// Warnings:
//  1. Preconditions (kPreconditionFailed, naming the offender and by how
//     much): a scene; every sensor a range sensor; 4n of them, n >= 1,
//     equally spaced on a circle within kGeometryTolerance of its radius
//     (sensor_circle.h); every target within that tolerance of the inside.
//  2. The pairs come from the geometry. A triple that is not a candidate
//     (threshold below sqrt 2, occluders, a maximum range) leaves its target
//     untracked and the others as they are: each returned track is still
//     within sqrt 2, but no count is promised — so kMaxTracks is not offered.
//  3. The guarantee is for "range-gdop"; with candidates rated by another
//     metric the choice is the same and the reported errors are theirs.
//  4. A warm start (problem.initial), such as the previous step's answer
//     (AttentionPlanner's WarmStart::kPrevious), keeps its targets' groups
//     and arrangements: a pair changes only when its target has entered
//     the pair's defective region (circle_assignment.h, "Warm start"; the
//     restricted variant of the paper's experiment, 3.3.1). The bound holds
//     with or without one.
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class CircleAssigner final : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
