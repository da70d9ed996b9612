#include "foa/plugins/two_local/two_local_assigner.h"

#include <algorithm>
#include <chrono>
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
        slot_of_(candidates.size(), -1) {
    for (int id : packing_) owners_.Take(id);
  }

  const std::vector<int>& packing() const { return packing_; }

  void MakeMaximal() { ExtendGreedilyByError(candidates_, owners_, &packing_); }

  // One pass (steps 1-3 of the header); returns the number of swaps made.
  int Pass() {
    MakeMaximal();
    FillBuckets();
    int swaps = 0;
    const int num_slots = static_cast<int>(packing_.size());
    for (int slot = 0; slot < num_slots; ++slot) {
      const int out = packing_[slot];
      valid_.clear();
      for (int i = bucket_begin_[slot]; i < bucket_begin_[slot + 1]; ++i) {
        if (HeldOnlyBy(members_[i], out)) valid_.push_back(members_[i]);
      }
      int in[2];
      if (!pair_finder_.Find(valid_, in)) continue;
      owners_.Release(out);
      owners_.Take(in[0]);
      owners_.Take(in[1]);
      packing_[slot] = in[0];
      packing_.push_back(in[1]);
      ++swaps;
    }
    return swaps;
  }

 private:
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

  // Step 2: members_[bucket_begin_[slot] .. bucket_begin_[slot + 1]) are the
  // candidates whose only packed neighbour is packing_[slot], ascending in
  // (error, id): a counting sort by slot in id order (one sequential read of
  // the candidates), then a sort of each bucket.
  void FillBuckets() {
    const int num_slots = static_cast<int>(packing_.size());
    for (int slot = 0; slot < num_slots; ++slot) slot_of_[packing_[slot]] = slot;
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
      if (home_[id] >= 0) members_[cursor_[home_[id]]++] = id;
    }
    auto by_error_then_id = [this](int x, int y) {
      const double ex = candidates_[x].error;
      const double ey = candidates_[y].error;
      return ex < ey || (ex == ey && x < y);
    };
    for (int slot = 0; slot < num_slots; ++slot) {
      std::sort(members_.begin() + bucket_begin_[slot], members_.begin() + bucket_begin_[slot + 1],
                by_error_then_id);
    }
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
  std::vector<int> packing_;
  DisjointPairFinder pair_finder_;  // step 3
  // Scratch of a pass, kept to reuse the memory.
  std::vector<int> slot_of_;       // packed candidate -> its slot in packing_
  std::vector<int> home_;          // candidate -> its bucket's slot, or -1
  std::vector<int> bucket_begin_;  // CSR offsets of the buckets in members_
  std::vector<int> cursor_;
  std::vector<int> members_;
  std::vector<int> valid_;  // the still valid members of the bucket at hand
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
