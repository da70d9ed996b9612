// Ejection chains: the analogue, for pairs of sensors, of augmenting paths
// in matching — the count and error searches of the Lagrangian assigner.
//
// A chain: target k0 takes a candidate whose sensors are free, or its own
// (its old pair is released, less what the step before took), or held by
// ONE other track, whose target k1 is thus ejected; k1 takes a candidate
// the same way, ejecting k2; and so on, until a target takes a candidate
// over free and released sensors only (or over the start's released pair:
// a rotation).
//  * AugmentByChains: chains from untracked targets, each gaining a track,
//    the cheapest in added error first — successive shortest augmenting
//    paths, as in the Hungarian method. 2-local's 1-out-2-in swap is a
//    chain of two steps; what a chain cannot do is eject two tracks with one
//    candidate (3-local's 2-out-3-in does).
//  * DescendByChains: chains from tracked targets that keep the count and
//    lower the total error (the sum of the steps' error changes), such as
//    swaps and rotations of pairs among several targets, which
//    DescendError's two-track moves cannot reach.
// A search runs from all its starts at once, label-correcting over targets
// (a chain's cost is the sum of its steps' error changes), entering each
// target as ejected at most kMaxRelabels times with a chain of at most
// kMaxChainLength steps: O(N) per search. It applies every chain found
// that touches no target an applied chain touched, cheapest first; a chain
// whose steps would share a free sensor, or that no longer improves once
// applied, is skipped. Searches repeat until one applies nothing, or until
// `deadline`: a search reads the clock every few dozen targets it scans and,
// past the deadline, applies the chains it has found and stops, so that
// little more than one pass over the candidates follows the deadline.
//
//   long long added = foa::plugins::AugmentByChains(candidates, &packing);
//   long long moves = foa::plugins::DescendByChains(candidates, &packing);
//
// Warnings:
//  1. AugmentByChains keeps every tracked target tracked; DescendByChains
//     keeps the tracked targets and never raises the total error.
//  2. Deterministic: targets and candidates are tried in id order.
#pragma once

#include <chrono>
#include <vector>

#include "foa/candidate_set.h"

namespace foa::plugins {

// Adds chains to *packing until none is found from any untracked target, or
// the deadline; returns the tracks added.
long long AugmentByChains(
    const CandidateSet& candidates, std::vector<int>* packing,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

// Applies improving count-keeping chains until a search finds none,
// `max_searches` searches ran, or the deadline; returns the chains applied.
inline constexpr int kMaxDescentSearches = 1000;
long long DescendByChains(
    const CandidateSet& candidates, std::vector<int>* packing,
    int max_searches = kMaxDescentSearches,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

}  // namespace foa::plugins
