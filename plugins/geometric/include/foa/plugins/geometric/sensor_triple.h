// SensorTriple: one track chosen by a geometric assigner — two sensors and
// a target, by index — before it is looked up among the candidates.
//
// The geometric assigners (line-2approx, line-greedy, match-assign,
// line-ptas, circle-1.42) decide from positions alone which pair tracks
// which target. Their answer must still be candidate ids, so each triple is
// looked up in the CandidateSet; a triple that is not a candidate (pruned by
// the threshold, by occlusion or by a field of view, or of infinite error)
// leaves its target untracked.
//
//   std::vector<foa::plugins::SensorTriple> triples = {{0, 3, 1}, {1, 2, 0}};
//   std::vector<int> ids = foa::plugins::CandidateIdsOf(candidates, triples);
//
// Warnings:
//  1. CandidateIdsOf costs O(candidates of the target) per triple
//     (CandidateSet::Find): with every pair a candidate that is O(S^2) for S
//     sensors, so it is the lookup, not the geometry, that bounds the size of
//     instance an assigner can take through AssignmentProblem.
#pragma once

#include <span>
#include <vector>

#include "foa/candidate_set.h"

namespace foa::plugins {

struct SensorTriple {
  int sensor_a = 0;  // either order: the lookup sorts the pair
  int sensor_b = 0;
  int target = 0;

  bool operator==(const SensorTriple&) const = default;
};

// The candidate id of every triple that is a candidate, in triple order;
// triples that are not candidates are skipped.
std::vector<int> CandidateIdsOf(const CandidateSet& candidates,
                                std::span<const SensorTriple> triples);

}  // namespace foa::plugins
