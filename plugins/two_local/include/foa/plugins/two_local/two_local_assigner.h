// TwoLocalAssigner: the paper's 2-LocalAssign (Table 4) — local search over
// packings of candidate tracks for kMaxTracks. Starting from a warm start
// (problem.initial) or else from greedy, it repeats passes until one makes no
// improvement. The answer is 2-locally optimal:
//   * maximal: no candidate conflicts with nothing in it (no 0-out-1-in), and
//   * no 1-out-2-in swap: no track can be replaced by two candidates that
//     conflict neither with each other nor with anything else in the answer.
//
//   foa::plugins::TwoLocalAssigner two_local;
//   foa::AssignmentResult result = two_local.Solve({.candidates = candidates});
//   // result.stats.figures: "improving_swaps", "passes"
//
// Guarantee: at least half the most tracks, max_tracks_ratio = 2. Proof, for
// k-set packing (k = 3 here: two sensors and a target): every optimal track
// meets the answer A (maximality); at most one optimal track meets a given
// a in A and nothing else in A (two would be a 1-out-2-in swap); an answer
// track has k elements, so it meets at most k optimal tracks. Counting the
// meetings, 2 |OPT| - |A| <= k |A|, so |OPT| <= (k + 1) / 2 |A| = 2 |A|.
// The paper states 5/3 for 2-local optimality, citing Halldorsson and
// Yu-Goldschmidt; we do not claim it. For 3-set packing, 5/3 = (k + 2) / 3
// is known for local search with swaps of up to Theta(log n) sets
// (Sviridenko-Ward 2013); swaps of a fixed size t approach k / 2 only as t
// grows (Hurkens-Schrijver 1989). two_local_assigner_test.cc
// builds a 2-locally optimal packing of FOA candidates holding exactly half
// the optimum, so 2 is the right ratio for this definition. On the paper's
// Fig. 13 instance (equidistant cameras, Z / b) the packing the paper calls
// 2-locally optimal is not — (t5, 8, 9) can go out for (t2, 1, 8) and
// (t5, 2, 4) — but other packings of 3 of the 5 are, so 5/3 is attained
// there all the same (both shown in the test).
//
// Running time: O(N) expected per pass for N candidates, plus the sorts of
// the (small) buckets (the paper quotes O(N^2) for Table 4 written
// directly). A pass
//  1. makes the packing maximal: ExtendGreedilyByError(), least error first;
//  2. buckets every other candidate whose held elements (sensors, target)
//     all belong to ONE packed track s into bucket[s] — the only candidates
//     that can come in when s goes out; candidates meeting two or three
//     packed tracks are skipped;
//  3. for each packed s, finds two disjoint candidates in bucket[s] in
//     O(|bucket|) expected (DisjointPairFinder): it counts how many bucket
//     members contain each element and each element pair (a hash of 64-bit
//     keys); by inclusion-exclusion, the members meeting b number
//     sum of b's element counts - sum of b's pair counts + 1 (no triple is a
//     candidate twice), so b has a disjoint partner iff that is below the
//     bucket size; then one scan finds the partner and s is swapped out.
// Members made stale by an earlier swap of the same pass (an element now
// held by another track) are dropped when their bucket is examined. After
// the first pass only the buckets of packed tracks that meet a candidate
// whose elements changed owner are filled again (through the candidates of
// each changed sensor and target) and examined: the others hold the bucket
// that had no disjoint pair before, so the swaps, and the answer, are those
// of filling every bucket. Step 1 after the first pass looks only at the
// candidates of the changed elements (no other can have become free), so a
// pass after the first costs O(what changed). Every
// pass but the last swaps at least once and each swap adds a track, so there
// are at most (tracks gained) + 1 passes: O(N min(T, S / 2)) worst case for S
// sensors and T targets, a few passes in practice. Memory O(N + S + T).
//
// Among equal counts it leans toward low error, without promising anything:
// greedy starts and maximality fills go least error first, buckets are
// scanned in ascending error, and the first valid pair found is taken.
//
// Warnings:
//  1. kMaxTracks only (traits): swaps count tracks, not errors.
//  2. A finite problem.time_limit_seconds is checked between passes; when it
//     runs out the packing is made maximal and returned with status
//     kTimeLimitReached, possibly not 2-locally optimal.
//  3. Deterministic: the answer depends only on the candidates and the warm
//     start.
#pragma once

#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class TwoLocalAssigner final : public Assigner {
 public:
  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;
};

}  // namespace foa::plugins
