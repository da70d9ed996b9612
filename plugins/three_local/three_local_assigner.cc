#include "foa/plugins/three_local/three_local_assigner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include "foa/check.h"
#include "foa/plugins/greedy/greedy_assigner.h"
#include "two_local/disjoint_pair_finder.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

// How often, in groups of a pass, the deadline is read.
constexpr int kDeadlineStride = 256;

// A set of two or three slots of the packing, ascending; a pair ends in
// kNone. Sets sort as the slot tuples do.
using Slots = std::array<int, 3>;
constexpr int kNone = -1;

// Sorts the first `count` (<= 3) slots: a three-comparator network.
void SortSlots(Slots* slots, int count) {
  auto order = [slots](int i, int j) {
    if ((*slots)[i] > (*slots)[j]) std::swap((*slots)[i], (*slots)[j]);
  };
  if (count >= 2) order(0, 1);
  if (count == 3) {
    order(1, 2);
    order(0, 1);
  }
}

// Candidates grouped by the set of packed tracks (slots) they meet, each
// group in ascending (error, id): the buckets B2 or B3 of the header.
struct Groups {
  std::vector<Slots> keys;  // ascending, distinct
  std::vector<int> begin;   // CSR offsets into ids, keys.size() + 1
  std::vector<int> ids;

  std::span<const int> Members(int group) const {
    return std::span<const int>(ids).subspan(begin[group], begin[group + 1] - begin[group]);
  }
  // The group of `key`, or -1.
  int Find(const Slots& key) const {
    auto found = std::lower_bound(keys.begin(), keys.end(), key);
    return found != keys.end() && *found == key ? static_cast<int>(found - keys.begin()) : -1;
  }
};

// The search state: the packing, its owner index, and the scratch of a pass.
class LocalSearch {
 public:
  LocalSearch(const CandidateSet& candidates, std::vector<int> packing, int swap_size,
              Clock::time_point deadline)
      : candidates_(candidates),
        owners_(candidates),
        packing_(std::move(packing)),
        swap_size_(swap_size),
        deadline_(deadline),
        pair_finder_(candidates),
        slot_of_(candidates.size(), -1),
        mark_(owners_.num_elements(), 0) {
    for (int id : packing_) owners_.Take(id);
  }

  const std::vector<int>& packing() const { return packing_; }
  bool timed_out() const { return timed_out_; }

  void MakeMaximal() { ExtendGreedilyByError(candidates_, owners_, &packing_); }

  // One pass of the count search (steps 1-5 of the header); returns the
  // number of swaps made, each of which adds a track.
  int CountPass() {
    FillBuckets(swap_size_ - 1);
    if (const int swaps = OneOutTwoIn(); swaps > 0) return swaps;
    if (const int swaps = TwoOutThreeIn(); swaps > 0 || timed_out_) return swaps;
    return swap_size_ >= 4 ? ThreeOutFourIn() : 0;
  }

  // One round of error-decreasing 1-out-1-in swaps; returns their number.
  int ErrorPass() {
    FillBuckets(1);
    int swaps = 0;
    for (int slot = 0; slot < static_cast<int>(slot_count_); ++slot) {
      const int out = packing_[slot];
      for (int id : Bucket1(slot)) {
        if (candidates_[id].error >= candidates_[out].error) break;  // ascending errors
        if (!HeldOnlyBy(id, std::span<const int>(&slot, 1))) continue;
        owners_.Release(out);
        owners_.Take(id);
        packing_[slot] = id;
        ++swaps;
        break;
      }
    }
    return swaps;
  }

 private:
  // The distinct slots of the packed tracks holding elements of `id`,
  // ascending, in *slots; the count, or -1 when `id` is packed.
  int MetSlots(int id, Slots* slots) const {
    int count = 0;
    for (int e : owners_.elements(id)) {
      const int owner = owners_.owner(e);
      if (owner == PackingOwners::kFree) continue;
      if (owner == id) return -1;
      const int slot = slot_of_[owner];
      if (std::find(slots->begin(), slots->begin() + count, slot) == slots->begin() + count) {
        (*slots)[count++] = slot;
      }
    }
    SortSlots(slots, count);
    return count;
  }

  // True when every element of `id` is free or held by the track of one of
  // `slots` (the tracks a swap would take out).
  bool HeldOnlyBy(int id, std::span<const int> slots) const {
    for (int e : owners_.elements(id)) {
      const int owner = owners_.owner(e);
      if (owner == PackingOwners::kFree) continue;
      bool allowed = false;
      for (int slot : slots) allowed = allowed || owner == packing_[slot];
      if (!allowed) return false;
    }
    return true;
  }

  // Sorts every unpacked candidate by the packed tracks it meets: free_ (none),
  // the counts of B1 (in bucket_begin_[slot + 1]), the entries of B2 and B3.
  void Classify(int max_met) {
    slot_count_ = packing_.size();
    for (std::size_t slot = 0; slot < slot_count_; ++slot) slot_of_[packing_[slot]] = slot;
    changed_.assign(slot_count_, false);
    bucket_begin_.assign(slot_count_ + 1, 0);
    home_.resize(candidates_.size());
    pair_entries_.clear();
    triple_entries_.clear();
    free_.clear();
    for (int id = 0; id < candidates_.size(); ++id) {
      Slots slots = {kNone, kNone, kNone};
      const int met = MetSlots(id, &slots);
      home_[id] = met == 1 ? slots[0] : -1;
      if (met == 0) {
        free_.push_back(id);
      } else if (met == 1) {
        ++bucket_begin_[slots[0] + 1];
      } else if (met == 2 && max_met >= 2) {
        pair_entries_.push_back({slots, id, candidates_[id].error});
      } else if (met == 3 && max_met >= 3) {
        triple_entries_.push_back({slots, id, candidates_[id].error});
      }
    }
  }

  // Steps 1 and 2: makes the packing maximal, then lays out the buckets B1
  // (CSR by slot) and, up to `max_met` packed tracks met (1, 2 or 3), the
  // groups B2 and B3, all in ascending (error, id).
  void FillBuckets(int max_met) {
    auto by_error_then_id = [this](int x, int y) {
      const double ex = candidates_[x].error;
      const double ey = candidates_[y].error;
      return ex < ey || (ex == ey && x < y);
    };
    // Candidates that meet no packed track are free: taken least error
    // first, as ExtendGreedilyByError() would (no other candidate can become
    // free), then the classification starts again.
    for (;;) {
      Classify(max_met);
      if (free_.empty()) break;
      std::sort(free_.begin(), free_.end(), by_error_then_id);
      ExtendGreedily(free_, owners_, &packing_);
    }
    for (std::size_t slot = 0; slot < slot_count_; ++slot) {
      bucket_begin_[slot + 1] += bucket_begin_[slot];
    }
    members_.resize(bucket_begin_[slot_count_]);
    cursor_.assign(bucket_begin_.begin(), bucket_begin_.end() - 1);
    for (int id = 0; id < candidates_.size(); ++id) {
      if (home_[id] >= 0) members_[cursor_[home_[id]]++] = id;
    }
    for (std::size_t slot = 0; slot < slot_count_; ++slot) {
      std::sort(members_.begin() + bucket_begin_[slot], members_.begin() + bucket_begin_[slot + 1],
                by_error_then_id);
    }
    Group(pair_entries_, &pairs_);
    Group(triple_entries_, &triples_);
  }

  struct Entry {
    Slots key;
    int id;
    double error;
  };

  // Lays `entries` out as groups in (key, error, id) order: a counting sort
  // by the lowest slot, then a sort of each (small) range.
  void Group(const std::vector<Entry>& entries, Groups* groups) {
    entry_begin_.assign(slot_count_ + 1, 0);
    for (const Entry& entry : entries) ++entry_begin_[entry.key[0] + 1];
    for (std::size_t slot = 0; slot < slot_count_; ++slot) {
      entry_begin_[slot + 1] += entry_begin_[slot];
    }
    sorted_entries_.resize(entries.size());
    cursor_.assign(entry_begin_.begin(), entry_begin_.end() - 1);
    for (const Entry& entry : entries) sorted_entries_[cursor_[entry.key[0]]++] = entry;
    auto by_key_error_id = [](const Entry& x, const Entry& y) {
      if (x.key != y.key) return x.key < y.key;
      return x.error < y.error || (x.error == y.error && x.id < y.id);
    };
    for (std::size_t slot = 0; slot < slot_count_; ++slot) {
      std::sort(sorted_entries_.begin() + entry_begin_[slot],
                sorted_entries_.begin() + entry_begin_[slot + 1], by_key_error_id);
    }
    groups->keys.clear();
    groups->begin.clear();
    groups->ids.resize(entries.size());
    for (std::size_t i = 0; i < sorted_entries_.size(); ++i) {
      if (i == 0 || sorted_entries_[i].key != sorted_entries_[i - 1].key) {
        groups->keys.push_back(sorted_entries_[i].key);
        groups->begin.push_back(static_cast<int>(i));
      }
      groups->ids[i] = sorted_entries_[i].id;
    }
    groups->begin.push_back(static_cast<int>(entries.size()));
  }

  std::span<const int> Bucket1(int slot) const {
    return std::span<const int>(members_).subspan(bucket_begin_[slot],
                                                  bucket_begin_[slot + 1] - bucket_begin_[slot]);
  }

  // Appends to *out the members of `ids` that are still valid for a swap
  // taking out the tracks of `slots`.
  void AppendValid(std::span<const int> ids, std::span<const int> slots,
                   std::vector<int>* out) const {
    for (int id : ids) {
      if (HeldOnlyBy(id, slots)) out->push_back(id);
    }
  }

  // Fills *out with the members of `pool` other than `id` that share no
  // element with it.
  void Avoiding(std::span<const int> pool, int id, std::vector<int>* out) const {
    out->clear();
    const CandidateTrack& track = candidates_[id];
    for (int other : pool) {
      if (other != id && !track.ConflictsWith(candidates_[other])) out->push_back(other);
    }
  }

  // A cheap necessary condition for `count` pairwise disjoint members:
  // they hold `count` distinct targets and 2 `count` distinct sensors.
  bool MayHoldDisjoint(std::span<const int> members, int count) {
    if (static_cast<int>(members.size()) < count) return false;
    ++mark_stamp_;
    int sensors = 0;
    int targets = 0;
    for (int id : members) {
      const std::array<int, 3> e = owners_.elements(id);
      for (int i = 0; i < 3; ++i) {
        if (mark_[e[i]] == mark_stamp_) continue;
        mark_[e[i]] = mark_stamp_;
        ++(i < 2 ? sensors : targets);
      }
    }
    return targets >= count && sensors >= 2 * count;
  }

  bool AnyChanged(std::span<const int> slots) const {
    for (int slot : slots) {
      if (changed_[slot]) return true;
    }
    return false;
  }

  // Reads the clock after every kDeadlineStride steps of a pass.
  bool PastDeadline(int step) {
    if ((step + 1) % kDeadlineStride == 0 && Clock::now() >= deadline_) timed_out_ = true;
    return timed_out_;
  }

  // Takes out the tracks of `slots` and brings in `in` (one more): the first
  // ones take the slots over, the last is appended.
  void Swap(std::span<const int> slots, std::span<const int> in) {
    FOA_DCHECK(in.size() == slots.size() + 1) << "a swap brings in one track more";
    for (int slot : slots) owners_.Release(packing_[slot]);
    for (int id : in) owners_.Take(id);
    for (std::size_t i = 0; i < slots.size(); ++i) {
      packing_[slots[i]] = in[i];
      changed_[slots[i]] = true;
    }
    packing_.push_back(in.back());
  }

  // Step 3.
  int OneOutTwoIn() {
    int swaps = 0;
    for (int slot = 0; slot < static_cast<int>(slot_count_); ++slot) {
      const std::span<const int> out(&slot, 1);
      pool_.clear();
      AppendValid(Bucket1(slot), out, &pool_);
      int in[2];
      if (!pair_finder_.Find(pool_, in)) continue;
      Swap(out, in);
      ++swaps;
    }
    return swaps;
  }

  // Step 4.
  int TwoOutThreeIn() {
    int swaps = 0;
    for (int group = 0; group < static_cast<int>(pairs_.keys.size()); ++group) {
      if (PastDeadline(group)) break;
      const std::span<const int> out(pairs_.keys[group].data(), 2);
      if (AnyChanged(out)) continue;
      bridging_.clear();
      AppendValid(pairs_.Members(group), out, &bridging_);
      if (bridging_.empty()) continue;
      pool_.assign(bridging_.begin(), bridging_.end());
      for (int slot : out) AppendValid(Bucket1(slot), out, &pool_);
      if (!MayHoldDisjoint(pool_, 3)) continue;
      for (int b : bridging_) {
        Avoiding(pool_, b, &avoiding_first_);
        int pair[2];
        if (!MayHoldDisjoint(avoiding_first_, 2) || !pair_finder_.Find(avoiding_first_, pair)) {
          continue;
        }
        const int in[3] = {b, pair[0], pair[1]};
        Swap(out, in);
        ++swaps;
        break;
      }
    }
    return swaps;
  }

  // Step 5: the triples of slots joined by a B3 candidate or by two bridged
  // pairs sharing a slot, ascending and distinct.
  void JoinedTriples() {
    triple_keys_ = triples_.keys;
    // Each slot's partners in bridged pairs, ascending (the pair keys are).
    partners_begin_.assign(slot_count_ + 1, 0);
    for (const Slots& pair : pairs_.keys) {
      ++partners_begin_[pair[0] + 1];
      ++partners_begin_[pair[1] + 1];
    }
    for (std::size_t slot = 0; slot < slot_count_; ++slot) {
      partners_begin_[slot + 1] += partners_begin_[slot];
    }
    partners_.resize(partners_begin_[slot_count_]);
    cursor_.assign(partners_begin_.begin(), partners_begin_.end() - 1);
    for (const Slots& pair : pairs_.keys) {
      partners_[cursor_[pair[0]]++] = pair[1];
      partners_[cursor_[pair[1]]++] = pair[0];
    }
    for (std::size_t middle = 0; middle < slot_count_; ++middle) {
      for (int i = partners_begin_[middle]; i < partners_begin_[middle + 1]; ++i) {
        for (int j = i + 1; j < partners_begin_[middle + 1]; ++j) {
          Slots slots = {partners_[i], static_cast<int>(middle), partners_[j]};
          SortSlots(&slots, 3);
          triple_keys_.push_back(slots);
        }
      }
    }
    std::sort(triple_keys_.begin(), triple_keys_.end());
    triple_keys_.erase(std::unique(triple_keys_.begin(), triple_keys_.end()), triple_keys_.end());
  }

  // Step 5. With no smaller swap left, four candidates that may replace
  // three tracks include one meeting all three (a B3 member) or two bridging
  // ones of different pairs: `joining_` lists the B3 members, then the B2
  // ones; the first candidate in is a joining one, the second any member
  // (after a B3 one) or a later joining one (after a B2 one).
  int ThreeOutFourIn() {
    JoinedTriples();
    int swaps = 0;
    for (int index = 0; index < static_cast<int>(triple_keys_.size()); ++index) {
      if (PastDeadline(index)) break;
      const Slots& slots = triple_keys_[index];
      const std::span<const int> out(slots.data(), 3);
      if (AnyChanged(out)) continue;
      joining_.clear();
      if (const int group = triples_.Find(slots); group >= 0) {
        AppendValid(triples_.Members(group), out, &joining_);
      }
      const std::size_t num_triple_members = joining_.size();
      for (int i = 0; i < 3; ++i) {
        for (int j = i + 1; j < 3; ++j) {
          if (const int group = pairs_.Find({slots[i], slots[j], kNone}); group >= 0) {
            AppendValid(pairs_.Members(group), out, &joining_);
          }
        }
      }
      if (joining_.empty()) continue;
      pool_.assign(joining_.begin(), joining_.end());
      for (int slot : out) AppendValid(Bucket1(slot), out, &pool_);
      if (!MayHoldDisjoint(pool_, 4)) continue;
      if (FindFourIn(num_triple_members, out)) ++swaps;
    }
    return swaps;
  }

  // The search of step 5 on the triple `out`, whose joining_ and pool_ are
  // filled; swaps and returns true when it finds four disjoint candidates.
  bool FindFourIn(std::size_t num_triple_members, std::span<const int> out) {
    for (std::size_t first = 0; first < joining_.size(); ++first) {
      const int w = joining_[first];
      Avoiding(pool_, w, &avoiding_first_);
      if (!MayHoldDisjoint(avoiding_first_, 3)) continue;
      std::span<const int> seconds(avoiding_first_);
      if (first >= num_triple_members) {
        // Only later joining candidates: an earlier one was tried as the first.
        later_joining_.clear();
        for (std::size_t i = first + 1; i < joining_.size(); ++i) {
          if (!candidates_[w].ConflictsWith(candidates_[joining_[i]])) {
            later_joining_.push_back(joining_[i]);
          }
        }
        seconds = later_joining_;
      }
      for (int x : seconds) {
        Avoiding(avoiding_first_, x, &avoiding_second_);
        int pair[2];
        if (!MayHoldDisjoint(avoiding_second_, 2) || !pair_finder_.Find(avoiding_second_, pair)) {
          continue;
        }
        const int in[4] = {w, x, pair[0], pair[1]};
        Swap(out, in);
        return true;
      }
    }
    return false;
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
  std::vector<int> packing_;
  const int swap_size_;
  const Clock::time_point deadline_;
  bool timed_out_ = false;
  DisjointPairFinder pair_finder_;
  // Scratch of a pass, kept to reuse the memory.
  std::size_t slot_count_ = 0;     // packing_.size() when the buckets were filled
  std::vector<int> slot_of_;       // packed candidate -> its slot in packing_
  std::vector<bool> changed_;      // slot -> its track was swapped out this pass
  std::vector<int> free_;          // candidates meeting no packed track
  std::vector<int> home_;          // candidate -> its B1 slot, or -1
  std::vector<int> bucket_begin_;  // CSR offsets of B1 in members_
  std::vector<int> cursor_;
  std::vector<int> members_;
  std::vector<Entry> pair_entries_;
  std::vector<Entry> triple_entries_;
  std::vector<Entry> sorted_entries_;
  std::vector<int> entry_begin_;  // CSR offsets of the entries by lowest slot
  Groups pairs_;                  // B2
  Groups triples_;                // B3
  std::vector<Slots> triple_keys_;
  std::vector<int> partners_begin_;
  std::vector<int> partners_;
  std::vector<int> bridging_;  // the valid joining candidates of a group
  std::vector<int> joining_;
  std::vector<int> later_joining_;
  std::vector<int> pool_;  // every valid candidate of a group's swap
  std::vector<int> avoiding_first_;
  std::vector<int> avoiding_second_;
  std::vector<std::uint64_t> mark_;  // element -> mark_stamp_ when seen (MayHoldDisjoint)
  std::uint64_t mark_stamp_ = 0;
};

}  // namespace

bool ThreeLocalAssigner::Options::IsValid(std::string* why) const {
  if (swap_size == 3 || swap_size == 4) return true;
  if (why != nullptr) *why = "swap-size must be 3 or 4, got " + std::to_string(swap_size);
  return false;
}

ThreeLocalAssigner::ThreeLocalAssigner(Options options) : options_(options) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
}

AssignerTraits ThreeLocalAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  const bool four = options_.swap_size == 4;
  traits.max_tracks_ratio = four ? 5.0 / 3.0 : 9.0 / 5.0;
  traits.summary =
      four ? "local search with swaps of up to 4 in (3-out-4-in), then error-lowering 1-out-1-in; "
             "within 5/3 of the most tracks (Hurkens-Schrijver 1989); a pass O(N) plus the "
             "bridged groups"
           : "local search with swaps of up to 3 in (2-out-3-in), then error-lowering 1-out-1-in; "
             "within 9/5 of the most tracks (Hurkens-Schrijver 1989); a pass O(N) plus the "
             "bridged pairs";
  return traits;
}

std::vector<int> ThreeLocalAssigner::Assign(const AssignmentProblem& problem,
                                            AssignmentResult* result) const {
  // Limits beyond kLongestLimit (about 30 years) are no limit: converting
  // them to the clock's nanoseconds would overflow.
  constexpr double kLongestLimit = 1e9;
  const Clock::time_point deadline =
      problem.time_limit_seconds < kLongestLimit
          ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(problem.time_limit_seconds))
          : Clock::time_point::max();
  // An empty warm start makes the first pass's maximal fill the greedy start.
  LocalSearch search(problem.candidates, problem.initial, options_.swap_size, deadline);
  search.MakeMaximal();
  long long swaps = 0;
  long long passes = 0;
  bool timed_out = false;
  for (;;) {
    // The count search, until a pass proves t-local optimality.
    for (;;) {
      ++passes;
      const int made = search.CountPass();
      swaps += made;
      timed_out = search.timed_out() || (made > 0 && Clock::now() >= deadline);
      if (made == 0 || timed_out) break;
    }
    if (timed_out) break;
    // At equal count, lower the error until no 1-out-1-in swap is left; a
    // change may open count swaps, for which the count search runs again.
    long long error_swaps = 0;
    for (;;) {
      ++passes;
      const int made = search.ErrorPass();
      error_swaps += made;
      timed_out = made > 0 && Clock::now() >= deadline;
      if (made == 0 || timed_out) break;
    }
    swaps += error_swaps;
    if (error_swaps == 0 || timed_out) break;
  }
  if (timed_out) {
    search.MakeMaximal();
    result->status = SolveStatus::kTimeLimitReached;
    result->message = "time limit reached after " + std::to_string(passes) + " passes";
  }
  result->stats.figures.Set("improving_swaps", swaps);
  result->stats.figures.Set("passes", passes);
  return search.packing();
}

}  // namespace foa::plugins
