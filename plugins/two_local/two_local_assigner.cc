#include "foa/plugins/two_local/two_local_assigner.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include "foa/plugins/greedy/greedy_assigner.h"
#include "two_local/disjoint_pair_finder.h"

namespace foa::plugins {
namespace {

// The search state: the packing, its owner index, and the scratch of a pass.
class LocalSearch {
 public:
  LocalSearch(const CandidateSet& candidates, std::vector<int> packing)
      : candidates_(candidates),
        owners_(candidates),
        packing_(std::move(packing)),
        pair_finder_(candidates),
        slot_of_(candidates.size(), -1),
        element_stamp_(owners_.num_elements(), 0),
        slot_stamp_(candidates.size() + 1, 0),
        candidate_stamp_(candidates.size(), 0) {
    for (int id : packing_) owners_.Take(id);
  }

  const std::vector<int>& packing() const { return packing_; }

  void MakeMaximal() {
    const std::size_t first_new = packing_.size();
    ExtendGreedilyByError(candidates_, owners_, &packing_);
    for (std::size_t slot = first_new; slot < packing_.size(); ++slot) Changed(packing_[slot]);
  }

  // One pass (steps 1-3 of the header); returns the number of swaps made.
  int Pass() {
    if (first_pass_) {
      MakeMaximal();
    } else {
      MakeMaximalAfterChanges();
    }
    const int num_slots = static_cast<int>(packing_.size());
    for (int slot = 0; slot < num_slots; ++slot) slot_of_[packing_[slot]] = slot;
    if (first_pass_) {
      FillEveryBucket();
      first_pass_ = false;
    } else {
      FillChangedBuckets();
    }
    changed_.clear();
    int swaps = 0;
    for (std::size_t k = 0; k < visit_.size(); ++k) {
      const int slot = visit_[k];
      const int out = packing_[slot];
      valid_.clear();
      for (int i = bucket_begin_[k]; i < bucket_begin_[k + 1]; ++i) {
        if (HeldOnlyBy(members_[i].id, out)) valid_.push_back(members_[i].id);
      }
      int in[2];
      if (!pair_finder_.Find(valid_, in)) continue;
      owners_.Release(out);
      owners_.Take(in[0]);
      owners_.Take(in[1]);
      for (int id : {out, in[0], in[1]}) Changed(id);
      packing_[slot] = in[0];
      packing_.push_back(in[1]);
      ++swaps;
    }
    return swaps;
  }

 private:
  struct Member {
    double error;
    int id;
  };
  static bool ByErrorThenId(const Member& x, const Member& y) {
    return x.error < y.error || (x.error == y.error && x.id < y.id);
  }

  // MakeMaximal() after a pass: a candidate can only be free now if it
  // holds an element that changed owner since the last fill (every other one
  // met a packed track then and still does), so only those are looked at,
  // and taken least error first as ExtendGreedilyByError() would.
  void MakeMaximalAfterChanges() {
    ++stamp_;
    free_.clear();
    for (int e : changed_) {
      for (int c : Holding(e)) {
        if (candidate_stamp_[c] == stamp_) continue;
        candidate_stamp_[c] = stamp_;
        if (owners_.IsFree(c)) free_.push_back({candidates_[c].error, c});
      }
    }
    std::sort(free_.begin(), free_.end(), ByErrorThenId);
    for (const Member& candidate : free_) {
      if (!owners_.IsFree(candidate.id)) continue;
      owners_.Take(candidate.id);
      packing_.push_back(candidate.id);
      Changed(candidate.id);
    }
  }

  // The elements of `id` changed owner since the buckets were filled.
  void Changed(int id) {
    for (int e : owners_.elements(id)) changed_.push_back(e);
  }

  // The one packed track holding elements of `id`, or -1 when `id` meets
  // none, two or three packed tracks, or is packed itself.
  int SoleOwner(int id) const {
    int sole = PackingOwners::kFree;
    for (int e : owners_.elements(id)) {
      const int owner = owners_.owner(e);
      if (owner == PackingOwners::kFree) continue;
      if (sole != PackingOwners::kFree && owner != sole) return -1;
      sole = owner;
    }
    return sole == id ? -1 : sole;
  }

  // True when every element of `id` is free or held by `out`.
  bool HeldOnlyBy(int id, int out) const {
    for (int e : owners_.elements(id)) {
      const int owner = owners_.owner(e);
      if (owner != PackingOwners::kFree && owner != out) return false;
    }
    return true;
  }

  // The candidates holding `element` (a sensor, or num_sensors + target).
  std::span<const std::int32_t> Holding(int element) const {
    return element < candidates_.num_sensors()
               ? candidates_.of_sensor(element)
               : candidates_.of_target(element - candidates_.num_sensors());
  }

  void SortBuckets() {
    for (std::size_t k = 0; k < visit_.size(); ++k) {
      std::sort(members_.begin() + bucket_begin_[k], members_.begin() + bucket_begin_[k + 1],
                ByErrorThenId);
    }
  }

  // Step 2 for every slot: members_[bucket_begin_[slot] ..
  // bucket_begin_[slot + 1]) are the candidates whose only packed neighbour
  // is packing_[slot], ascending in (error, id): a counting sort by slot in
  // id order (one sequential read of the candidates), then a sort of each
  // bucket on its own copy of the errors.
  void FillEveryBucket() {
    const int num_slots = static_cast<int>(packing_.size());
    visit_.resize(num_slots);
    for (int slot = 0; slot < num_slots; ++slot) visit_[slot] = slot;
    home_.resize(candidates_.size());
    bucket_begin_.assign(num_slots + 1, 0);
    for (int id = 0; id < candidates_.size(); ++id) {
      const int owner = SoleOwner(id);
      home_[id] = owner < 0 ? -1 : slot_of_[owner];
      if (home_[id] >= 0) ++bucket_begin_[home_[id] + 1];
    }
    for (int slot = 0; slot < num_slots; ++slot) bucket_begin_[slot + 1] += bucket_begin_[slot];
    members_.resize(bucket_begin_[num_slots]);
    cursor_.assign(bucket_begin_.begin(), bucket_begin_.end() - 1);
    for (int id = 0; id < candidates_.size(); ++id) {
      if (home_[id] >= 0) members_[cursor_[home_[id]]++] = {candidates_[id].error, id};
    }
    SortBuckets();
  }

  // Step 2 after the first pass, for the slots whose bucket may have
  // changed: a slot whose packed track meets no candidate holding an element
  // that changed owner since the last pass has the bucket it had then, all
  // of it still valid, and that bucket held no disjoint pair; swaps only
  // shrink a bucket's valid members within a pass, so such a slot would
  // swap nothing again. Leaving it out makes the same swaps as filling
  // every bucket, in O(what changed) rather than O(N).
  void FillChangedBuckets() {
    ++stamp_;
    visit_.clear();
    for (int e : changed_) {
      if (element_stamp_[e] == stamp_) continue;
      element_stamp_[e] = stamp_;
      for (int c : Holding(e)) {
        for (int f : owners_.elements(c)) {
          const int owner = owners_.owner(f);
          if (owner == PackingOwners::kFree || slot_stamp_[owner] == stamp_) continue;
          slot_stamp_[owner] = stamp_;
          visit_.push_back(slot_of_[owner]);
        }
      }
    }
    std::sort(visit_.begin(), visit_.end());
    bucket_begin_.assign(1, 0);
    members_.clear();
    for (int slot : visit_) {
      const int out = packing_[slot];
      const std::size_t first = members_.size();
      for (int e : owners_.elements(out)) {
        for (int c : Holding(e)) {
          if (SoleOwner(c) == out) members_.push_back({candidates_[c].error, c});
        }
      }
      // A candidate meeting `out` in two elements was listed twice.
      std::sort(members_.begin() + first, members_.end(),
                [](const Member& x, const Member& y) { return x.id < y.id; });
      members_.erase(std::unique(members_.begin() + first, members_.end(),
                                 [](const Member& x, const Member& y) { return x.id == y.id; }),
                     members_.end());
      bucket_begin_.push_back(static_cast<int>(members_.size()));
    }
    SortBuckets();
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
  std::vector<int> packing_;
  DisjointPairFinder pair_finder_;  // step 3
  bool first_pass_ = true;
  // Elements whose owner changed since the buckets were last filled.
  std::vector<int> changed_;
  // Scratch of a pass, kept to reuse the memory.
  std::vector<int> slot_of_;       // packed candidate -> its slot in packing_
  std::vector<int> visit_;         // the slots of this pass, ascending
  std::vector<int> home_;          // candidate -> its bucket's slot, or -1
  std::vector<int> bucket_begin_;  // CSR offsets of visit_'s buckets in members_
  std::vector<int> cursor_;
  std::vector<Member> members_;
  std::vector<int> valid_;  // the still valid members of the bucket at hand
  // Stamps of the last FillChangedBuckets that saw an element, or a packed
  // candidate's slot.
  std::uint64_t stamp_ = 0;
  std::vector<std::uint64_t> element_stamp_;
  std::vector<std::uint64_t> slot_stamp_;
  std::vector<std::uint64_t> candidate_stamp_;
  std::vector<Member> free_;  // MakeMaximalAfterChanges' free candidates
};

}  // namespace

AssignerTraits TwoLocalAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.max_tracks_ratio = 2.0;
  traits.summary =
      "Table 4: 1-out-2-in local search from greedy or a warm start; within 2 of the most "
      "tracks; O(N) expected per pass";
  return traits;
}

std::vector<int> TwoLocalAssigner::Assign(const AssignmentProblem& problem,
                                          AssignmentResult* result) const {
  const auto start = std::chrono::steady_clock::now();
  // An empty warm start makes the first pass's maximal fill the greedy start.
  LocalSearch search(problem.candidates, problem.initial);
  long long swaps = 0;
  long long passes = 0;
  for (;;) {
    ++passes;
    const int made = search.Pass();
    swaps += made;
    if (made == 0) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed >= problem.time_limit_seconds) {
      search.MakeMaximal();
      result->status = SolveStatus::kTimeLimitReached;
      result->message = "time limit reached after " + std::to_string(passes) + " passes";
      break;
    }
  }
  result->stats.figures.Set("improving_swaps", swaps);
  result->stats.figures.Set("passes", passes);
  return search.packing();
}

}  // namespace foa::plugins
