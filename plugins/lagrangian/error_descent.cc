#include "lagrangian/error_descent.h"

#include <algorithm>

#include "foa/plugins/greedy/greedy_assigner.h"

namespace foa::plugins {
namespace {

class Descent {
 public:
  Descent(const CandidateSet& candidates, const std::vector<int>& packing)
      : candidates_(candidates), owners_(candidates) {
    for (int id : packing) owners_.Take(id);
  }

  // One pass of the two moves; returns the moves applied.
  long long Pass() {
    long long moves = 0;
    for (int target = 0; target < candidates_.num_targets(); ++target) {
      const int held = owners_.owner(TargetElement(target));
      if (held == PackingOwners::kFree) {
        moves += ExchangeTarget(target);
      } else {
        moves += Repick(held);
      }
    }
    return moves;
  }

  // The packing, ordered by target.
  std::vector<int> packing() const {
    std::vector<int> ids;
    for (int target = 0; target < candidates_.num_targets(); ++target) {
      const int held = owners_.owner(TargetElement(target));
      if (held != PackingOwners::kFree) ids.push_back(held);
    }
    return ids;
  }

 private:
  int TargetElement(int target) const { return candidates_.num_sensors() + target; }

  // True when `sensor` is free or held by one of the `released` tracks.
  bool Available(int sensor, int released_1, int released_2 = PackingOwners::kFree) const {
    const int owner = owners_.owner(sensor);
    return owner == PackingOwners::kFree || owner == released_1 || owner == released_2;
  }

  // Move 1 for the track `held`.
  bool Repick(int held) {
    const CandidateTrack& current = candidates_[held];
    int best = held;
    for (int id : candidates_.of_target(current.target)) {
      const CandidateTrack& track = candidates_[id];
      if (track.error < candidates_[best].error && Available(track.sensor_a, held) &&
          Available(track.sensor_b, held)) {
        best = id;
      }
    }
    if (best == held) return false;
    owners_.Release(held);
    owners_.Take(best);
    return true;
  }

  // The other track holding a sensor of `id` when there is exactly one
  // (besides `self`, and with `id`'s other sensor free or held by `self`);
  // else kFree.
  int SoleOtherOwner(int id, int self) const {
    const CandidateTrack& track = candidates_[id];
    int other = PackingOwners::kFree;
    for (int sensor : {track.sensor_a, track.sensor_b}) {
      const int owner = owners_.owner(sensor);
      if (owner == PackingOwners::kFree || owner == self) continue;
      if (other != PackingOwners::kFree && owner != other) return PackingOwners::kFree;
      other = owner;
    }
    return other;
  }

  // Move 2 for the untracked `target`.
  bool ExchangeTarget(int target) {
    int best_in = -1, best_out = -1;
    double best_delta = 0.0;
    for (int id : candidates_.of_target(target)) {
      const int out = SoleOtherOwner(id, PackingOwners::kFree);
      if (out == PackingOwners::kFree) continue;  // free, or meets two tracks
      const double delta = candidates_[id].error - candidates_[out].error;
      if (delta < best_delta) {
        best_delta = delta;
        best_in = id;
        best_out = out;
      }
    }
    if (best_in < 0) return false;
    owners_.Release(best_out);
    owners_.Take(best_in);
    return true;
  }

  const CandidateSet& candidates_;
  PackingOwners owners_;
};

}  // namespace

long long DescendError(const CandidateSet& candidates, std::vector<int>* packing,
                       std::chrono::steady_clock::time_point deadline) {
  Descent descent(candidates, *packing);
  long long moves = 0;
  for (;;) {
    const long long made = descent.Pass();
    moves += made;
    if (made == 0 || std::chrono::steady_clock::now() >= deadline) break;
  }
  *packing = descent.packing();
  return moves;
}

}  // namespace foa::plugins
