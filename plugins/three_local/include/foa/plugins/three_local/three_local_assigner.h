// ThreeLocalAssigner: local search over packings of candidate tracks with
// swaps of up to three (or four) tracks in — 2-local's moves and larger ones.
// Starting from a warm start (problem.initial) or else from greedy (least
// error first), it repeats passes until none improves. The answer is
// t-locally optimal for t = Options::swap_size: no q-out-(q+1)-in swap with
// q + 1 <= t raises the count, i.e.
//   * maximal (0-out-1-in), no 1-out-2-in swap (as 2-local), and
//   * no 2-out-3-in swap: no two tracks can be replaced by three candidates
//     that conflict with nothing else in the answer nor with each other;
//   * with swap_size 4, also no 3-out-4-in swap.
// Then, as a tie-break for kMaxTracks and as the second key of kMinError,
// it makes error-decreasing 1-out-1-in swaps: a packed track goes out for
// one candidate of lower error that conflicts with it alone (the same
// target moving to a cheaper pair is one of them); a swap that frees room
// for a count-raising swap hands back to the count search.
//
//   foa::plugins::ThreeLocalAssigner three_local;                // swap size 3
//   foa::plugins::ThreeLocalAssigner four({.swap_size = 4});
//   foa::AssignmentResult result = three_local.Solve({.candidates = candidates});
//   // result.stats.figures: "improving_swaps", "passes"
//
// Guarantee, for kMaxTracks: OPT count / our count <= 9/5 with swap size 3
// and <= 5/3 with swap size 4 (max_tracks_ratio). Source: Hurkens and
// Schrijver (1989), "On the size of systems of sets every t of which have an
// SDR, with an application to the worst-case ratio of heuristics for packing
// problems", SIAM J. Discrete Math. 2(1). For sets of at most k elements
// (k = 3 here: two sensors and a target) and a packing A such that no t or
// fewer candidates can come in for fewer tracks of A, they prove, for
// t = 2r - 1 and t = 2r,
//   |OPT| / |A| <= (k (k - 1)^r - k) / (2 (k - 1)^r - k),
//   |OPT| / |A| <= (k (k - 1)^r - 2) / (2 (k - 1)^r - 2).
// Here t counts the candidates that come IN, so a q-out-(q+1)-in search has
// t = q + 1 (any swap of p in for fewer than p out contains a
// q-out-(q+1)-in one: keep q + 1 of the p). For k = 3: t = 1 (maximal) gives
// 3, greedy's ratio; t = 2 (1-out-2-in) gives 2, 2-local's ratio and proof
// (two_local_assigner.h); t = 3 (this default) gives 9/5; t = 4 gives 5/3,
// the ratio the paper claims for 2-local (section 3.5). The bounds are the
// worst case over set systems; three_local_assigner_test.cc checks them on
// seeded instances against the brute-force optimum. kMinError has no ratio
// (inapproximable, paper 3.1): the 1-out-1-in swaps only lower the error.
//
// Running time. The search starts from greedy (ExtendGreedilyByError(),
// least error first, around the warm start). A pass
//  1. makes the packing maximal: the candidates found free in step 2 are
//     taken least error first (what ExtendGreedilyByError() would take, as
//     no other candidate can become free), and step 2 starts again;
//  2. buckets every other candidate by the packed tracks it meets: B1[s]
//     for those meeting s alone, B2[{s, s'}] for those meeting exactly s and
//     s' (the "bridging" candidates), B3[{s, s', s''}] with swap size 4;
//     candidates meeting more tracks than a swap removes are skipped. O(N),
//     plus a counting sort of B2 and B3 by their lowest track and sorts of
//     the (small) groups by error;
//  3. tries 1-out-2-in swaps, as 2-local: two disjoint members of B1[s]
//     (DisjointPairFinder, O(|B1[s]|) expected);
//  4. only if step 3 swapped nothing: 2-out-3-in swaps. The packing then
//     admits no 1-out-2-in swap, so three candidates that may replace s and
//     s' hold at most one member of B1[s] and one of B1[s'] (two of one
//     bucket would be a 1-out-2-in swap): at least one is a bridging
//     candidate b of B2[{s, s'}]. So only pairs {s, s'} that some candidate
//     bridges are tried, and for each b of the pair's bridging ones (least
//     error first), two disjoint members of B1[s] + B1[s'] + B2[{s, s'}]
//     that avoid b. A pool is skipped at once unless it holds 3 distinct
//     targets and 6 distinct sensors (2 and 4 once b is fixed). O(sum over
//     bridged pairs of |B2| * pool size), in practice a fraction of step 2;
//  5. only if step 4 swapped nothing, and with swap size 4: 3-out-4-in swaps
//     on triples {s, s', s''} joined by one B3 candidate or by two bridged
//     pairs (the only shapes a swap that contains no smaller one can have),
//     one or two of their joining candidates fixed, then a disjoint pair.
// Members made stale by an earlier swap of the same pass are dropped when
// their bucket is read, and a group whose tracks a swap replaced waits for
// the next pass. A pass that swaps nothing saw one packing throughout, so
// it proves t-local optimality. Each count swap adds a track: at most
// (tracks gained) + 1 count passes between error rounds. An error pass
// buckets B1 again and, per track, swaps in the least-error valid member of
// its B1 when that is lower; error passes repeat until one swaps nothing,
// then one count pass checks that no count swap opened (else the count
// search resumes). Each error swap lowers the total error at equal count,
// so this ends. On the benchmark family (docs/PERFORMANCE.md) the whole
// solve at 10^6 candidates is a few passes, 11 to 14 times 2-local's time
// with swap size 3; swap size 4 is far slower. Memory O(N + S + T).
//
// Warnings:
//  1. The worst case of step 4 is quadratic in a pair's pool (a sensor in
//     very many candidates); the benchmark's instances are far from it.
//  2. A finite problem.time_limit_seconds is checked between passes and
//     every few hundred groups inside one; when it runs out the packing is
//     made maximal and returned with status kTimeLimitReached, possibly not
//     t-locally optimal.
//  3. Deterministic: the answer depends only on the candidates, the warm
//     start and the options.
//  4. The figure "improving_swaps" counts both kinds of swap (count and error);
//     "passes" both kinds of pass.
#pragma once

#include <string>
#include <vector>

#include "foa/assigner.h"

namespace foa::plugins {

class ThreeLocalAssigner final : public Assigner {
 public:
  struct Options {
    // The most candidates one swap brings in: 3 (q-out-(q+1)-in for q <= 2,
    // ratio 9/5) or 4 (also 3-out-4-in, ratio 5/3, slower).
    int swap_size = 3;

    bool IsValid(std::string* why) const;
  };

  ThreeLocalAssigner() = default;
  // Options must be valid (FOA_CHECK): validate user input with IsValid().
  explicit ThreeLocalAssigner(Options options);

  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;

 private:
  Options options_;
};

}  // namespace foa::plugins
