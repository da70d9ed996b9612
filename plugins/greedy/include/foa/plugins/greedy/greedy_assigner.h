// GreedyAssigner: the paper's GreedyAssign (Table 3) — scan the candidate
// tracks in a fixed order and take every one that conflicts with nothing
// taken so far. The answer is a maximal packing: no candidate can be added.
//
// Use it when speed matters more than the last few tracks, or as the start of
// a local search (TwoLocalAssigner). In the default order, "best remaining
// track first" (ascending error), it serves both objectives.
//
//   foa::plugins::GreedyAssigner greedy;
//   foa::AssignmentResult result = greedy.Solve({.candidates = candidates});
//
// Guarantee (paper 3.5): any maximal packing of 3-sets holds at least a third
// of the most tracks — each optimal track shares an element (a sensor or the
// target) with a taken one, and a taken track has only three elements — so
// max_tracks_ratio = 3, and the instance in greedy_assigner_test.cc shows 3
// is attained. For kMinError there is no ratio: FOA with arbitrary costs is
// inapproximable (paper 3.1).
//
// Running time: O(N) for N candidates plus small sorts — the candidates are
// bucketed by error, and in each bucket, in ascending order, those already
// in conflict are dropped before the rest are sorted and scanned
// (ExtendGreedilyByError()); O(1) work per candidate against owner arrays
// over sensors and targets. The sorts are small when errors spread over more
// than a few sixteenths of a binade, and skipped for equal errors; the worst
// case, many distinct errors within a relative 1/16 of each other, is
// O(N log N). The paper's input order is O(N) outright.
//
// The pieces are public because local searches need them too:
// PackingOwners is the owner index of a packing, ExtendGreedily() and
// ExtendGreedilyByError() the scan ("make the packing maximal").
//
// Warnings:
//  1. A warm start (problem.initial) is kept and completed greedily, so the
//     answer is the warm start plus what the scan can add to it.
//  2. Ties in error are broken by candidate id, so the answer is a function
//     of the candidate set alone.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "foa/assigner.h"
#include "foa/candidate_set.h"
#include "foa/check.h"

namespace foa::plugins {

// The owner index of a packing: for each element — sensor s is element s,
// target k is element num_sensors + k — the id of the packed candidate that
// holds it, or kFree. Flat arrays, O(1) per query.
class PackingOwners {
 public:
  static constexpr int kFree = -1;

  // Every element free.
  explicit PackingOwners(const CandidateSet& candidates)
      : candidates_(&candidates),
        owner_(static_cast<std::size_t>(candidates.num_sensors()) + candidates.num_targets(),
               kFree) {}

  int num_elements() const { return static_cast<int>(owner_.size()); }

  // The three elements of candidate `id`, ascending: sensor a < sensor b <
  // the target's element.
  std::array<int, 3> elements(int id) const {
    const CandidateTrack& track = (*candidates_)[id];
    return {track.sensor_a, track.sensor_b, candidates_->num_sensors() + track.target};
  }

  int owner(int element) const { return owner_[element]; }

  // True when no packed candidate holds a sensor or the target of `id`.
  bool IsFree(int id) const {
    const std::array<int, 3> e = elements(id);
    return owner_[e[0]] == kFree && owner_[e[1]] == kFree && owner_[e[2]] == kFree;
  }

  // Packs `id`, whose elements must be free.
  void Take(int id) {
    FOA_DCHECK(IsFree(id)) << "candidate " << id << " conflicts with the packing";
    for (int e : elements(id)) owner_[e] = id;
  }

  // Unpacks `id`, which must be packed.
  void Release(int id) {
    for (int e : elements(id)) {
      FOA_DCHECK(owner_[e] == id) << "candidate " << id << " is not packed";
      owner_[e] = kFree;
    }
  }

 private:
  const CandidateSet* candidates_;
  std::vector<int> owner_;
};

// Table 3's scan: visits the candidates in `order` and packs (into `owners`,
// appending to *packing) every one that is free at its turn. Afterwards no
// candidate of `order` can be added. O(|order|).
void ExtendGreedily(std::span<const int> order, PackingOwners& owners, std::vector<int>* packing);

// ExtendGreedily() over the candidates in ascending (error, id) order, with
// the same result, faster: only the candidates free at the start can be
// taken, so a non-empty packing's are found first (one scan) and the rest
// left out. Those are bucketed by error (a sixteenth of a binade per
// bucket), and a bucket's candidates that already conflict with the packing
// when its turn comes are dropped before the exact (error, id) sort of the
// rest. O(N) plus the sorts of the surviving candidates. Below 4,096 free candidates one
// plain (error, id) sort replaces the 2^15 buckets, whose fixed cost (about
// 0.05 ms) would dominate: O(N + F log F) for F free, the cost of making a
// nearly maximal packing maximal again.
void ExtendGreedilyByError(const CandidateSet& candidates, PackingOwners& owners,
                           std::vector<int>* packing);

class GreedyAssigner final : public Assigner {
 public:
  struct Options {
    enum class Order {
      kAscendingError,  // least error first, ties by id: "best remaining track first"
      kInputOrder       // candidate id order, as Table 3 reads its input
    };
    // The scan order. kInputOrder skips the sort and ignores the errors: the
    // ratio 3 for kMaxTracks still holds, but for kMinError it is a poor
    // choice (both objectives are accepted either way).
    Order order = Order::kAscendingError;
  };

  GreedyAssigner() = default;
  explicit GreedyAssigner(Options options) : options_(options) {}

  AssignerTraits traits() const override;

 protected:
  std::vector<int> Assign(const AssignmentProblem& problem,
                          AssignmentResult* result) const override;

 private:
  Options options_;
};

}  // namespace foa::plugins
