// Brute-force oracles for tests: the exact optimum of a tiny instance by
// exhaustive search, and a check that a packing admits no 1-out-2-in swap.
//
// Exponential: meant for instances of a few targets and a few dozen
// candidates, where they are the ground truth every assigner is held to.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "foa/candidate_set.h"

namespace foa::testing {

struct BruteForceOptimum {
  int num_tracks = 0;
  double total_error = 0.0;  // least total error among the largest packings
  std::vector<int> track_ids;
};

// The lexicographic optimum: the most disjoint tracks, then the least total
// cost(id) (in total_error), for any cost, negative too. Searches target by
// target: skip the target, or give it any candidate whose sensors are free.
inline BruteForceOptimum SolveByBruteForce(const CandidateSet& candidates,
                                           const std::function<double(int)>& cost) {
  BruteForceOptimum best;
  best.total_error = std::numeric_limits<double>::infinity();
  std::vector<bool> busy(candidates.num_sensors(), false);
  std::vector<int> chosen;
  std::function<void(int, double)> search = [&](int target, double error) {
    if (target == candidates.num_targets()) {
      const int count = static_cast<int>(chosen.size());
      if (count > best.num_tracks || (count == best.num_tracks && error < best.total_error)) {
        best = {count, error, chosen};
      }
      return;
    }
    // Prune: even tracking every remaining target cannot beat the best count.
    const int bound = static_cast<int>(chosen.size()) + candidates.num_targets() - target;
    if (bound < best.num_tracks) return;
    for (int id : candidates.of_target(target)) {
      const CandidateTrack& track = candidates[id];
      if (busy[track.sensor_a] || busy[track.sensor_b]) continue;
      busy[track.sensor_a] = busy[track.sensor_b] = true;
      chosen.push_back(id);
      search(target + 1, error + cost(id));
      chosen.pop_back();
      busy[track.sensor_a] = busy[track.sensor_b] = false;
    }
    search(target + 1, error);
  };
  search(0, 0.0);
  return best;
}

// The optimum of both objectives: the most tracks, then the least total error.
inline BruteForceOptimum SolveByBruteForce(const CandidateSet& candidates) {
  return SolveByBruteForce(candidates, [&candidates](int id) { return candidates[id].error; });
}

// A 1-out-2-in improvement of `packing`: remove packing[out] and insert the
// two candidates `in`, which conflict neither with each other nor with
// anything left in the packing; or a 0-out-1-in one (out = -1, in[1] = -1): a candidate that
// conflicts with nothing in the packing. nullopt when there is none.
struct Improvement {
  int out = -1;
  int in[2] = {-1, -1};
};

inline std::optional<Improvement> FindImprovementByBruteForce(const CandidateSet& candidates,
                                                              std::span<const int> packing) {
  auto conflicts_with_packing_except = [&](int id, int except) {
    for (int p = 0; p < static_cast<int>(packing.size()); ++p) {
      if (p != except &&
          (packing[p] == id || candidates[packing[p]].ConflictsWith(candidates[id]))) {
        return true;
      }
    }
    return false;
  };
  for (int id = 0; id < candidates.size(); ++id) {
    if (!conflicts_with_packing_except(id, -1)) return Improvement{-1, {id, -1}};
  }
  for (int out = 0; out < static_cast<int>(packing.size()); ++out) {
    std::vector<int> free;
    for (int id = 0; id < candidates.size(); ++id) {
      if (id != packing[out] && !conflicts_with_packing_except(id, out)) free.push_back(id);
    }
    for (std::size_t i = 0; i < free.size(); ++i) {
      for (std::size_t j = i + 1; j < free.size(); ++j) {
        if (!candidates[free[i]].ConflictsWith(candidates[free[j]])) {
          return Improvement{out, {free[i], free[j]}};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace foa::testing
