#include "two_local/two_local_assigner.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <string>

#include "greedy/greedy_assigner.h"

namespace foa::plugins {
namespace {

// How many members of the current bucket contain each element. Stamped, so
// starting a bucket costs O(1) rather than clearing all elements.
class ElementCounter {
 public:
  explicit ElementCounter(int num_elements) : cells_(num_elements) {}

  void StartBucket() { ++stamp_; }
  void Add(int element) {
    Cell& cell = cells_[element];
    if (cell.stamp != stamp_) cell = {stamp_, 0};
    ++cell.count;
  }
  int count(int element) const {
    const Cell& cell = cells_[element];
    return cell.stamp == stamp_ ? cell.count : 0;
  }

 private:
  struct Cell {
    std::uint64_t stamp = 0;
    int count = 0;
  };
  std::vector<Cell> cells_;
  std::uint64_t stamp_ = 0;
};

// How many members of the current bucket contain each element pair: open
// addressing with linear probing over 64-bit keys, sized for the bucket at
// load <= 1/2 and cleared in O(bucket).
class PairCounter {
 public:
  static std::uint64_t Key(int low, int high) {
    return (static_cast<std::uint64_t>(low) << 32) | static_cast<std::uint32_t>(high);
  }

  // Empties the table and sizes it for up to `max_keys` distinct keys.
  void StartBucket(std::size_t max_keys) {
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(4, 2 * max_keys));
    if (slots_.size() < capacity) slots_.resize(capacity);
    std::fill_n(slots_.begin(), capacity, Slot{});
    shift_ = 64 - std::countr_zero(capacity);
    mask_ = capacity - 1;
  }
  void Add(std::uint64_t key) {
    Slot& slot = slots_[Find(key)];
    slot.key = key;
    ++slot.count;
  }
  int count(std::uint64_t key) const { return slots_[Find(key)].count; }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // no element pair has this key
  struct Slot {
    std::uint64_t key = kEmpty;
    int count = 0;
  };

  // The slot holding `key`, or the empty slot where it would go.
  std::size_t Find(std::uint64_t key) const {
    // Fibonacci hashing: the top bits of key * 2^64 / golden ratio.
    std::size_t index = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    while (slots_[index].key != key && slots_[index].key != kEmpty) index = (index + 1) & mask_;
    return index;
  }

  std::vector<Slot> slots_;
  int shift_ = 62;
  std::size_t mask_ = 3;
};

// The search state: the packing, its owner index, and the scratch of a pass.
class LocalSearch {
 public:
  LocalSearch(const CandidateSet& candidates, std::vector<int> packing)
      : candidates_(candidates),
        owners_(candidates),
        packing_(std::move(packing)),
        elements_(owners_.num_elements()),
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
      if (!FindDisjointPair(valid_, in)) continue;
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

  // Step 3: the first member b (in the given order) that has a disjoint
  // partner, and its first such partner. O(|members|) expected.
  bool FindDisjointPair(const std::vector<int>& members, int in[2]) {
    if (members.size() < 2) return false;
    elements_.StartBucket();
    pairs_.StartBucket(3 * members.size());
    for (int id : members) {
      const std::array<int, 3> e = owners_.elements(id);  // ascending
      for (int x : e) elements_.Add(x);
      pairs_.Add(PairCounter::Key(e[0], e[1]));
      pairs_.Add(PairCounter::Key(e[0], e[2]));
      pairs_.Add(PairCounter::Key(e[1], e[2]));
    }
    const int size = static_cast<int>(members.size());
    for (int b : members) {
      const std::array<int, 3> e = owners_.elements(b);
      // Inclusion-exclusion over b's elements; b itself is counted once.
      const int meeting_b = elements_.count(e[0]) + elements_.count(e[1]) + elements_.count(e[2]) -
                            pairs_.count(PairCounter::Key(e[0], e[1])) -
                            pairs_.count(PairCounter::Key(e[0], e[2])) -
                            pairs_.count(PairCounter::Key(e[1], e[2])) + 1;
      if (meeting_b == size) continue;
      const CandidateTrack& track = candidates_[b];
      for (int c : members) {
        if (!track.ConflictsWith(candidates_[c])) {
          in[0] = b;
          in[1] = c;
          return true;
        }
      }
      FOA_CHECK(false) << "the counts promised a partner for candidate " << b;
    }
    return false;
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
  std::vector<int> packing_;
  ElementCounter elements_;
  PairCounter pairs_;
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
  result->stats.improving_swaps = swaps;
  result->stats.passes = passes;
  return search.packing();
}

}  // namespace foa::plugins
