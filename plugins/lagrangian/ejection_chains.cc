#include "lagrangian/ejection_chains.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>

#include "foa/plugins/greedy/greedy_assigner.h"

namespace foa::plugins {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFree = PackingOwners::kFree;
constexpr int kMaxRelabels = 4;
constexpr int kMaxChainLength = 8;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A search reads the clock once per this many targets it scans: a scan
// (one target's candidates) costs far more than counting it, and 64 of them
// are a small fraction of a pass.
constexpr int kScansPerClockRead = 64;

// The packing, the deadline and the chain records shared by both searches:
// for each target entered as ejected, the target that ejected it and the
// candidate that did.
class Chains {
 public:
  Chains(const CandidateSet& candidates, const std::vector<int>& packing,
         Clock::time_point deadline)
      : candidates_(candidates),
        owners_(candidates),
        deadline_(deadline),
        parent_(candidates.num_targets(), -1),
        via_(candidates.num_targets(), -1) {
    for (int id : packing) owners_.Take(id);
  }

  int TrackOf(int target) const { return owners_.owner(candidates_.num_sensors() + target); }

  std::vector<int> packing() const {
    std::vector<int> ids;
    for (int target = 0; target < candidates_.num_targets(); ++target) {
      if (TrackOf(target) != kFree) ids.push_back(TrackOf(target));
    }
    return ids;
  }

 protected:
  // True once the deadline has passed; called before each target a search
  // scans, it reads the clock on the first call and every
  // kScansPerClockRead-th after.
  bool PastDeadline() {
    if (!past_deadline_ && scans_++ % kScansPerClockRead == 0) {
      past_deadline_ = Clock::now() >= deadline_;
    }
    return past_deadline_;
  }

  static bool Uses(const CandidateTrack& track, int sensor) {
    return track.sensor_a == sensor || track.sensor_b == sensor;
  }

  // Whether candidate `id` can be taken by a target whose old track `held`
  // is released but for the sensors of `incoming` (the candidate that
  // ejected it, -1 for none): its sensors must be free, released, or held
  // by one other track, returned in *ejected (kFree for none).
  bool Classify(int id, int held, int incoming, int* ejected) const {
    const CandidateTrack& track = candidates_[id];
    *ejected = kFree;
    for (int sensor : {track.sensor_a, track.sensor_b}) {
      const int owner = owners_.owner(sensor);
      if (owner == kFree) continue;
      if (owner == held) {
        if (incoming >= 0 && Uses(candidates_[incoming], sensor)) return false;
        continue;
      }
      if (*ejected != kFree && *ejected != owner) return false;
      *ejected = owner;
    }
    return true;
  }

  // The chain ending with `last` taking `id`, back to `start` through the
  // records: the targets, what each takes, and its old track. False when
  // the records (overwritten by a later, cheaper entry) no longer lead there.
  struct Step {
    int target, take, old_track;
  };
  bool Trace(int last, int id, int start) {
    chain_.clear();
    for (int target = last, take = id; chain_.size() <= kMaxChainLength;) {
      chain_.push_back({target, take, TrackOf(target)});
      if (target == start) return true;
      take = via_[target];
      target = parent_[target];
      if (target < 0) return false;
    }
    return false;
  }

  // Applies chain_: its old tracks go, its new candidates come. False, and
  // nothing changed, when they do not fit together.
  bool ApplyChain() {
    for (const Step& step : chain_) {
      if (step.old_track != kFree) owners_.Release(step.old_track);
    }
    std::size_t taken = 0;
    for (; taken < chain_.size() && owners_.IsFree(chain_[taken].take); ++taken) {
      owners_.Take(chain_[taken].take);
    }
    if (taken == chain_.size()) return true;
    for (std::size_t i = 0; i < taken; ++i) owners_.Release(chain_[i].take);
    UndoReleases();
    return false;
  }

  // Undoes an applied chain_.
  void UndoChain() {
    for (const Step& step : chain_) owners_.Release(step.take);
    UndoReleases();
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
  Clock::time_point deadline_;
  long long scans_ = 0;
  bool past_deadline_ = false;
  std::vector<int> parent_;  // the target that ejected each, -1 for none
  std::vector<int> via_;     // the candidate that ejected each, -1 for none
  std::vector<Step> chain_;

 private:
  void UndoReleases() {
    for (const Step& step : chain_) {
      if (step.old_track != kFree) owners_.Take(step.old_track);
    }
  }
};

// The breadth-first count search: shortest chains from one untracked
// target, whatever their error; it finds chains the cheapest-first search
// misses when that one's records get overwritten. As in the Hungarian
// forest, targets a failed search entered are not entered again until a
// chain changes the packing: the failed searches of a round cost O(N)
// together.
class ShortestChains : public Chains {
 public:
  using Chains::Chains;

  // One search from the untracked `start`; applies the first chain that
  // fits. True when a track was added; false also past the deadline.
  bool Augment(int start) {
    if (stamp_of_.empty()) stamp_of_.assign(candidates_.num_targets(), 0);
    if (stamp_of_[start] == stamp_) return false;  // entered by a failed search
    queue_.assign(1, start);
    stamp_of_[start] = stamp_;
    via_[start] = -1;
    for (std::size_t head = 0; head < queue_.size() && !PastDeadline(); ++head) {
      const int target = queue_[head];
      for (int id : candidates_.of_target(target)) {
        int ejected;
        if (!Classify(id, TrackOf(target), via_[target], &ejected)) continue;
        if (ejected == kFree) {
          if (Trace(target, id, start) && ApplyChain()) {
            ++stamp_;  // the packing changed: every target may be entered again
            return true;
          }
          continue;
        }
        const int next = candidates_[ejected].target;
        if (stamp_of_[next] == stamp_) continue;
        stamp_of_[next] = stamp_;
        parent_[next] = target;
        via_[next] = id;
        queue_.push_back(next);
      }
    }
    return false;
  }

 private:
  std::uint64_t stamp_ = 1;
  std::vector<std::uint64_t> stamp_of_;  // the search that entered each target
  std::vector<int> queue_;
};

// The search of both: from every start at once, a chain's cost the sum of
// its steps' error changes (a start without a track adds its new error).
class ChainSearch : public Chains {
 public:
  using Chains::Chains;

  // One search from every untracked target (augment) or every tracked one;
  // applies the chains found — any that adds a track, or any that lowers
  // the error — cheapest first, each touching no target an applied one
  // touched. Past the deadline it scans no more targets and applies the
  // chains found so far.
  long long Search(bool augment) {
    const int num_targets = candidates_.num_targets();
    cost_.assign(num_targets, kInfinity);
    relabels_.assign(num_targets, 0);
    length_.assign(num_targets, 0);
    start_of_.assign(num_targets, -1);
    parent_.assign(num_targets, -1);
    ends_.clear();
    // Starts: each untracked target, or each tracked one moving of its own
    // accord, at cost 0.
    augment_ = augment;
    for (int target = 0; target < num_targets && !PastDeadline(); ++target) {
      if ((TrackOf(target) == kFree) == augment) Expand(target, /*start=*/true);
    }
    for (std::size_t head = 0; head < queue_.size() && !PastDeadline(); ++head) {
      Expand(queue_[head], false);
    }
    queue_.clear();

    std::sort(ends_.begin(), ends_.end(),
              [](const End& x, const End& y) { return x.cost < y.cost; });
    touched_.assign(num_targets, false);
    long long applied = 0;
    for (const End& end : ends_) {
      if (!Trace(end.target, end.take, end.start)) continue;
      const bool fresh = std::none_of(chain_.begin(), chain_.end(),
                                      [this](const Step& step) { return touched_[step.target]; });
      if (!fresh) continue;
      double change = 0.0;
      for (const Step& step : chain_) change += StepCost(step.take, step.old_track);
      if ((!augment && !(change < 0)) || !ApplyChain()) continue;
      for (const Step& step : chain_) touched_[step.target] = true;
      ++applied;
    }
    return applied;
  }

 private:
  struct End {
    double cost;
    int target, take, start;
  };

  // The error change of a target moving from `old_track` (kFree: none) to
  // candidate `take`.
  double StepCost(int take, int old_track) const {
    return candidates_[take].error - (old_track == kFree ? 0.0 : candidates_[old_track].error);
  }

  // Scans the candidates of `target`, entered as a start or as ejected.
  void Expand(int target, bool start) {
    const int held = TrackOf(target);
    const int incoming = start ? -1 : via_[target];
    const double so_far = start ? 0.0 : cost_[target];
    const int first = start ? target : start_of_[target];
    const int length = start ? 0 : length_[target];
    for (int id : candidates_.of_target(target)) {
      if (id == held) continue;
      int ejected;
      if (!Classify(id, held, incoming, &ejected)) continue;
      const double cost = so_far + StepCost(id, held);
      const int next = ejected == kFree ? -1 : candidates_[ejected].target;
      if (ejected == kFree || next == first) {  // ends on free sensors, or rotates
        if (augment_ || cost < 0) ends_.push_back({cost, target, id, first});
        continue;
      }
      if (length + 1 >= kMaxChainLength || !(cost < cost_[next]) ||
          relabels_[next] >= kMaxRelabels || OnChain(target, first, next)) {
        continue;
      }
      cost_[next] = cost;
      ++relabels_[next];
      parent_[next] = target;
      via_[next] = id;
      start_of_[next] = first;
      length_[next] = length + 1;
      queue_.push_back(next);
    }
  }

  // True when `target` is on the chain from `start` to `last`.
  bool OnChain(int last, int start, int target) const {
    for (int t = last, steps = 0; t >= 0 && steps <= kMaxChainLength; t = parent_[t], ++steps) {
      if (t == target) return true;
      if (t == start) return false;
    }
    return false;
  }

  bool augment_ = false;
  std::vector<double> cost_;  // least chain cost that ejects each target
  std::vector<int> relabels_;
  std::vector<int> length_;
  std::vector<int> start_of_;
  std::vector<int> queue_;
  std::vector<End> ends_;
  std::vector<bool> touched_;
};

}  // namespace

long long AugmentByChains(const CandidateSet& candidates, std::vector<int>* packing,
                          Clock::time_point deadline) {
  long long added = 0;
  for (bool grew = true; grew && Clock::now() < deadline;) {
    ChainSearch cheapest(candidates, *packing, deadline);
    long long made = 0;
    for (long long round = 1; round > 0; made += round) {
      round = Clock::now() < deadline ? cheapest.Search(/*augment=*/true) : 0;
    }
    *packing = cheapest.packing();
    // Then the shortest chains, from each target still untracked.
    ShortestChains shortest(candidates, *packing, deadline);
    for (int target = 0; target < candidates.num_targets() && Clock::now() < deadline; ++target) {
      if (shortest.TrackOf(target) == kFree && !candidates.of_target(target).empty() &&
          shortest.Augment(target)) {
        ++made;
      }
    }
    *packing = shortest.packing();
    grew = made > 0;
    added += made;
  }
  return added;
}

long long DescendByChains(const CandidateSet& candidates, std::vector<int>* packing,
                          int max_searches, Clock::time_point deadline) {
  ChainSearch search(candidates, *packing, deadline);
  long long applied = 0;
  for (int round = 0; round < max_searches && Clock::now() < deadline; ++round) {
    const long long made = search.Search(/*augment=*/false);
    if (made == 0) break;
    applied += made;
  }
  *packing = search.packing();
  return applied;
}

}  // namespace foa::plugins
