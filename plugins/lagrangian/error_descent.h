// DescendError: lowers the total error of a packing without losing a
// track, by the two cheapest count-keeping moves — the second half of the
// lexicographic objective (most tracks, then least error):
//  1. re-pick: a tracked target moves to another of its candidates whose
//     sensors are free or its own (this replaces a sensor by a free one);
//  2. target exchange: an untracked target takes a candidate that meets
//     exactly one track, whose target is dropped, for less error.
// Passes repeat until one applies no move (every move lowers the error, so
// it ends) or until the deadline, checked after each pass: past it one pass
// runs. A pass is O(N). Moves among several tracks (swaps, re-pairings,
// rotations) are DescendByChains' (ejection_chains.h).
//
//   std::vector<int> packing = ...;  // from greedy, 2-local, ...
//   foa::plugins::DescendError(candidates, &packing);
//
// Warnings:
//  1. The result is locally optimal for these moves only; it keeps the
//     count and never raises the error.
//  2. Deterministic: targets and candidates are scanned in id order.
#pragma once

#include <chrono>
#include <vector>

#include "foa/candidate_set.h"

namespace foa::plugins {

// Improves *packing in place; returns the number of moves applied.
long long DescendError(
    const CandidateSet& candidates, std::vector<int>* packing,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

}  // namespace foa::plugins
