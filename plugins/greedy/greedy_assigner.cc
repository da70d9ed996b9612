#include "greedy/greedy_assigner.h"

#include <bit>
#include <cstdint>
#include <numeric>

namespace foa::plugins {
namespace {

// LSD radix sort over the 64 bits of the error: for finite doubles >= +0 the
// IEEE bit patterns, read as unsigned integers, are ordered like the values.
// Each pass is a stable counting sort on one digit, and the records start in
// id order, so equal errors stay in id order.
constexpr int kDigitBits = 11;  // 2048 counters per pass stay in L1 cache
constexpr int kDigits = 1 << kDigitBits;
constexpr int kPasses = (64 + kDigitBits - 1) / kDigitBits;

struct SortRecord {
  std::uint64_t key;
  std::int32_t id;
};

int Digit(std::uint64_t key, int pass) {
  return static_cast<int>((key >> (pass * kDigitBits)) & (kDigits - 1));
}

}  // namespace

std::vector<int> AscendingErrorOrder(const CandidateSet& candidates) {
  const int n = candidates.size();
  std::vector<SortRecord> records(n);
  std::vector<SortRecord> scratch(n);
  // counts[pass][digit], all passes counted in one read of the records.
  std::vector<std::array<std::uint32_t, kDigits>> counts(kPasses);
  for (auto& row : counts) row.fill(0);
  for (int id = 0; id < n; ++id) {
    // "+ 0.0" turns a -0.0 error (allowed: it is >= 0) into +0.0, whose bits
    // are all zero; -0.0's sign bit would sort it last.
    const std::uint64_t key = std::bit_cast<std::uint64_t>(candidates[id].error + 0.0);
    records[id] = {key, id};
    for (int pass = 0; pass < kPasses; ++pass) ++counts[pass][Digit(key, pass)];
  }
  for (int pass = 0; pass < kPasses; ++pass) {
    std::array<std::uint32_t, kDigits>& next = counts[pass];
    // A digit shared by every record leaves the order as it is.
    if (n == 0 || next[Digit(records[0].key, pass)] == static_cast<std::uint32_t>(n)) continue;
    std::exclusive_scan(next.begin(), next.end(), next.begin(), std::uint32_t{0});
    for (const SortRecord& record : records) scratch[next[Digit(record.key, pass)]++] = record;
    records.swap(scratch);
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = records[i].id;
  return order;
}

void ExtendGreedily(std::span<const int> order, PackingOwners& owners, std::vector<int>* packing) {
  for (int id : order) {
    if (owners.IsFree(id)) {
      owners.Take(id);
      packing->push_back(id);
    }
  }
}

AssignerTraits GreedyAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_max_tracks = true;
  traits.supports_min_error = true;
  traits.max_tracks_ratio = 3.0;
  traits.summary =
      options_.order == Options::Order::kAscendingError
          ? "Table 3: maximal packing, least error first; within 3 of the most tracks; O(N)"
          : "Table 3: maximal packing in input order; within 3 of the most tracks; O(N)";
  return traits;
}

std::vector<int> GreedyAssigner::Assign(const AssignmentProblem& problem,
                                        AssignmentResult* /*result*/) const {
  const CandidateSet& candidates = problem.candidates;
  PackingOwners owners(candidates);
  std::vector<int> packing = problem.initial;
  for (int id : packing) owners.Take(id);
  std::vector<int> order;
  if (options_.order == Options::Order::kAscendingError) {
    order = AscendingErrorOrder(candidates);
  } else {
    order.resize(candidates.size());
    std::iota(order.begin(), order.end(), 0);
  }
  ExtendGreedily(order, owners, &packing);
  return packing;
}

}  // namespace foa::plugins
