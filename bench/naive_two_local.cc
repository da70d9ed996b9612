#include "naive_two_local.h"

namespace foa::bench {

NaiveTwoLocalResult NaiveTwoLocal(const CandidateSet& candidates, std::vector<int> initial) {
  NaiveTwoLocalResult result;
  std::vector<int>& solution = result.track_ids;
  solution = std::move(initial);
  // owner[e]: position in `solution` of the track using element e (sensors
  // first, then targets), or -1.
  const int num_sensors = candidates.num_sensors();
  std::vector<int> owner(num_sensors + candidates.num_targets(), -1);
  std::vector<bool> in_solution(candidates.size(), false);
  auto elements = [&](int id) {
    const CandidateTrack& t = candidates[id];
    return std::array<int, 3>{t.sensor_a, t.sensor_b, num_sensors + t.target};
  };
  auto set_owner = [&](int position, int value) {
    for (int e : elements(solution[position])) owner[e] = value;
  };
  for (int p = 0; p < static_cast<int>(solution.size()); ++p) {
    set_owner(p, p);
    in_solution[solution[p]] = true;
  }
  // True when candidate `id` conflicts with no solution track but `except`.
  auto free_except = [&](int id, int except) {
    for (int e : elements(id)) {
      if (owner[e] != -1 && owner[e] != except) return false;
    }
    return true;
  };

  std::vector<int> freed;
  for (bool improved = true; improved;) {
    improved = false;
    for (int a = 0; a < static_cast<int>(solution.size()); ++a) {
      freed.clear();
      for (int id = 0; id < candidates.size(); ++id) {
        if (!in_solution[id] && free_except(id, a)) freed.push_back(id);
      }
      for (std::size_t i = 0; i < freed.size() && !improved; ++i) {
        for (std::size_t j = i + 1; j < freed.size(); ++j) {
          if (candidates[freed[i]].ConflictsWith(candidates[freed[j]])) continue;
          // S <- S \ {a} + {b, c}: b takes a's place, c goes at the end.
          set_owner(a, -1);
          in_solution[solution[a]] = false;
          solution[a] = freed[i];
          solution.push_back(freed[j]);
          set_owner(a, a);
          set_owner(static_cast<int>(solution.size()) - 1, static_cast<int>(solution.size()) - 1);
          in_solution[freed[i]] = in_solution[freed[j]] = true;
          ++result.improving_swaps;
          improved = true;
          break;
        }
      }
    }
    // A swap can free elements: keep the packing maximal, as Table 4's
    // definition of 2-local optimality requires.
    for (int id = 0; id < candidates.size(); ++id) {
      if (!in_solution[id] && free_except(id, -1)) {
        solution.push_back(id);
        set_owner(static_cast<int>(solution.size()) - 1, static_cast<int>(solution.size()) - 1);
        in_solution[id] = true;
        improved = true;
      }
    }
  }
  return result;
}

}  // namespace foa::bench
