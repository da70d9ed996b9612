// FirstFitAssigner: the example plugin's assigner, "first-fit" — the
// smallest correct assigner, to show what an Assigner plugin implements.
//
// It keeps the warm start's tracks, then walks the candidates in id order
// and keeps each one that shares no sensor and no target with the tracks
// kept so far. The answer is a maximal packing, so for max-tracks it is
// within a factor 3 of the optimum: every optimal track meets a kept one
// (else it would have been kept), and a kept track, with its two sensors and
// one target, meets at most three optimal tracks, which are disjoint. O(N + S
// + T) for N candidates, S sensors and T targets. Unlike Table 3's greedy it
// ignores the errors: the input order is the priority. It reports one figure
// of its own, "skipped": the candidates left out because they meet a kept
// track.
//
//   foa::plugins::FirstFitAssigner assigner;
//   foa::AssignmentResult result = assigner.Solve({.candidates = candidates});
//   // result.stats.figures.Integer("skipped") == candidates.size() - result.num_tracks
//
// Warnings:
//  1. max-tracks only; min-error is reported as an unsupported objective.
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class FirstFitAssigner : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
