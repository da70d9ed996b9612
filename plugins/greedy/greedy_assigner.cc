#include "foa/plugins/greedy/greedy_assigner.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <numeric>

namespace foa::plugins {

void ExtendGreedily(std::span<const int> order, PackingOwners& owners, std::vector<int>* packing) {
  for (int id : order) {
    if (owners.IsFree(id)) {
      owners.Take(id);
      packing->push_back(id);
    }
  }
}

void ExtendGreedilyByError(const CandidateSet& candidates, PackingOwners& owners,
                           std::vector<int>* packing) {
  struct Survivor {
    double error;
    std::int32_t id;
  };
  auto by_error_then_id = [](const Survivor& x, const Survivor& y) {
    return x.error < y.error || (x.error == y.error && x.id < y.id);
  };
  auto take_in_order = [&owners, packing](const std::vector<Survivor>& survivors) {
    for (const Survivor& survivor : survivors) {
      if (owners.IsFree(survivor.id)) {
        owners.Take(survivor.id);
        packing->push_back(survivor.id);
      }
    }
  };
  // Only a candidate free now can be taken. Into an empty packing all are;
  // a packing that is nearly maximal, a local search's at every pass, leaves
  // few, and then they alone are ordered. for_each_id visits those ids.
  const bool all_free = packing->empty();
  std::vector<std::int32_t> free_ids;
  if (!all_free) {
    for (int id = 0; id < candidates.size(); ++id) {
      if (owners.IsFree(id)) free_ids.push_back(id);
    }
  }
  const std::size_t count = all_free ? candidates.size() : free_ids.size();
  auto for_each_id = [&](auto visit) {
    if (all_free) {
      for (int id = 0; id < candidates.size(); ++id) visit(id);
    } else {
      for (std::int32_t id : free_ids) visit(id);
    }
  };
  // Below this many candidates one sort is cheaper than zeroing and scanning
  // the 2^15 buckets (about 0.05 ms); the order, so the packing, is the same.
  constexpr std::size_t kDirectSortSize = 4096;
  if (count < kDirectSortSize) {
    std::vector<Survivor> all;
    all.reserve(count);
    for_each_id([&](int id) { all.push_back({candidates[id].error, id}); });
    std::sort(all.begin(), all.end(), by_error_then_id);
    take_in_order(all);
    return;
  }

  // The top 16 bits of an error >= +0 (sign 0, 11 exponent bits, 4 mantissa
  // bits) number its bucket; buckets ascend with the error. (CandidateSet
  // stores -0.0 as +0.0, whose bits are all zero.)
  constexpr int kShift = 48;
  constexpr int kBuckets = 1 << 15;
  auto bucket_of = [](double error) {
    return static_cast<int>(std::bit_cast<std::uint64_t>(error) >> kShift);
  };
  struct Entry {
    std::int32_t sensor_a, sensor_b, target, id;
  };
  std::vector<std::uint32_t> begin(kBuckets + 1, 0);
  for_each_id([&](int id) { ++begin[bucket_of(candidates[id].error) + 1]; });
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<Entry> entries(count);
  {
    std::vector<std::uint32_t> next(begin.begin(), begin.end() - 1);
    for_each_id([&](int id) {
      const CandidateTrack& t = candidates[id];
      entries[next[bucket_of(t.error)]++] = {t.sensor_a, t.sensor_b, t.target, id};
    });
  }
  const int target_base = candidates.num_sensors();
  auto is_free = [&owners, target_base](const Entry& entry) {
    return owners.owner(entry.sensor_a) == PackingOwners::kFree &&
           owners.owner(entry.sensor_b) == PackingOwners::kFree &&
           owners.owner(target_base + entry.target) == PackingOwners::kFree;
  };
  std::vector<Survivor> survivors;
  for (int bucket = 0; bucket < kBuckets; ++bucket) {
    survivors.clear();
    for (std::uint32_t i = begin[bucket]; i < begin[bucket + 1]; ++i) {
      const Entry& entry = entries[i];
      if (is_free(entry)) survivors.push_back({candidates[entry.id].error, entry.id});
    }
    // Survivors come in id order, so a bucket of equal errors is in order
    // already: only buckets of distinct errors are sorted.
    if (!std::is_sorted(survivors.begin(), survivors.end(), by_error_then_id)) {
      std::sort(survivors.begin(), survivors.end(), by_error_then_id);
    }
    take_in_order(survivors);
  }
}

AssignerTraits GreedyAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  traits.max_tracks_ratio = 3.0;
  traits.summary =
      options_.order == Options::Order::kAscendingError
          ? "Table 3: maximal packing, least error first; within 3 of the most tracks; "
            "O(N) typical, O(N log N) worst"
          : "Table 3: maximal packing in input order; within 3 of the most tracks; O(N)";
  return traits;
}

std::vector<int> GreedyAssigner::Assign(const AssignmentProblem& problem,
                                        AssignmentResult* /*result*/) const {
  const CandidateSet& candidates = problem.candidates;
  PackingOwners owners(candidates);
  std::vector<int> packing = problem.initial;
  for (int id : packing) owners.Take(id);
  if (options_.order == Options::Order::kAscendingError) {
    ExtendGreedilyByError(candidates, owners, &packing);
  } else {
    std::vector<int> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    ExtendGreedily(order, owners, &packing);
  }
  return packing;
}

}  // namespace foa::plugins
