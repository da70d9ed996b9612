#include "foa/plugins/greedy/greedy_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa::plugins {
namespace {

using Order = GreedyAssigner::Options::Order;

// Four candidates on six sensors and three targets: M conflicts with each of
// A (sensor 1), C (sensor 2) and D (target 1), which are pairwise disjoint.
//   id 0  A = (0, 1, t0)  0.5
//   id 1  M = (1, 2, t1)  0.1
//   id 2  C = (2, 3, t2)  0.6
//   id 3  D = (4, 5, t1)  0.7
CandidateSet StarOfThree() {
  return CandidateSet(6, 3, {{0, 1, 0, 0.5}, {1, 2, 1, 0.1}, {2, 3, 2, 0.6}, {4, 5, 1, 0.7}});
}

// No candidate is free of the packing: nothing can be added.
bool IsMaximal(const CandidateSet& candidates, const std::vector<int>& packing) {
  for (const CandidateTrack& track : candidates.tracks()) {
    bool conflicts = false;
    for (int id : packing) conflicts = conflicts || track.ConflictsWith(candidates[id]);
    if (!conflicts) return false;
  }
  return true;
}

// The rank of each candidate in ascending (error, id) order, by std::sort:
// an oracle independent of the bucketed scan.
std::vector<int> AscendingRanks(const CandidateSet& candidates) {
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&candidates](int x, int y) {
    if (candidates[x].error != candidates[y].error)
      return candidates[x].error < candidates[y].error;
    return x < y;
  });
  std::vector<int> rank(candidates.size());
  for (int i = 0; i < candidates.size(); ++i) rank[order[i]] = i;
  return rank;
}

// `packing` is THE greedy packing of the scan order given by `rank` iff it is
// a packing and every candidate left out conflicts with a packed candidate
// scanned before it (by induction over the scan, no other packing has both
// properties). The second property also makes it maximal. O(N).
void ExpectGreedyPackingOf(const CandidateSet& candidates, const std::vector<int>& rank,
                           const std::vector<int>& packing) {
  std::string why;
  ASSERT_TRUE(IsPacking(candidates, packing, &why)) << why;
  PackingOwners owners(candidates);
  for (int id : packing) owners.Take(id);
  for (int id = 0; id < candidates.size(); ++id) {
    bool blocked_earlier = false;
    for (int e : owners.elements(id)) {
      const int owner = owners.owner(e);
      if (owner == id) blocked_earlier = true;  // packed itself
      if (owner != PackingOwners::kFree && rank[owner] < rank[id]) blocked_earlier = true;
    }
    EXPECT_TRUE(blocked_earlier) << "candidate " << id << " was free at its turn";
  }
}

std::vector<int> Solve(const GreedyAssigner& greedy, const CandidateSet& candidates,
                       std::vector<int> initial = {}) {
  const AssignmentProblem problem{.candidates = candidates, .initial = std::move(initial)};
  AssignmentResult result = greedy.Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kSolved) << result.message;
  testing::ExpectConsistentResult(problem, result);
  return result.track_ids;
}

TEST(GreedyAssignerTest, TakesTheLeastErrorTrackFirstAndAttainsRatioThree) {
  const CandidateSet candidates = StarOfThree();
  const AssignmentResult result = GreedyAssigner().Solve({.candidates = candidates});
  // M (0.1) comes first and blocks A, C and D.
  EXPECT_EQ(result.track_ids, (std::vector<int>{1}));
  EXPECT_DOUBLE_EQ(result.total_error, 0.1);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 2}));
  // A, C and D are disjoint: the optimum is 3 tracks, exactly 3 times greedy's.
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 3);
}

TEST(GreedyAssignerTest, InputOrderScansByCandidateId) {
  const CandidateSet candidates = StarOfThree();
  // A (id 0) first blocks M (sensor 1); C and D are then free.
  EXPECT_EQ(Solve(GreedyAssigner({.order = Order::kInputOrder}), candidates),
            (std::vector<int>{0, 3, 2}));  // ordered by target: t0, t1, t2
}

TEST(GreedyAssignerTest, CompletesAWarmStart) {
  const CandidateSet candidates = StarOfThree();
  // A is kept; the scan then skips M (blocked by A) and adds C and D.
  EXPECT_EQ(Solve(GreedyAssigner(), candidates, {0}), (std::vector<int>{0, 3, 2}));
}

TEST(GreedyAssignerTest, EqualErrorsGoToTheLowerId) {
  // Both pairs use sensor 1; -0.0 == +0.0, so id 0 comes first — even though
  // -0.0's raw bits (sign set) would sort after every positive error.
  const CandidateSet candidates(3, 2, {{1, 2, 0, -0.0}, {0, 1, 1, 0.0}});
  EXPECT_EQ(Solve(GreedyAssigner(), candidates), (std::vector<int>{0}));
  const CandidateSet tie(3, 2, {{1, 2, 0, 0.25}, {0, 1, 1, 0.25}});
  EXPECT_EQ(Solve(GreedyAssigner(), tie), (std::vector<int>{0}));
}

TEST(GreedyAssignerTest, BucketedScanIsTheGreedyPackingOverTheWholeDoubleRange) {
  // Errors over the whole double range with many ties, so that the error
  // buckets range from the first to the last and equal errors must keep id
  // order; 40 sensors leave room for up to 20 tracks. 150 targets make about
  // 5,850 candidates, above the 4,096 below which one plain sort replaces
  // the buckets (the small instances of the other tests take that path).
  const double special[] = {0.0, -0.0,  std::numeric_limits<double>::denorm_min(), 1e-300, 0.5,
                            1.0, 1e299, kMaxTrackError};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<CandidateTrack> tracks;
    for (int target = 0; target < 150; ++target) {
      for (int a = 0; a < 40; ++a) {
        for (int b = a + 1; b < 40; ++b) {
          if (testing::Uniform01(rng) > 0.05) continue;
          const double u = testing::Uniform01(rng);
          const double error =
              u < 0.3 ? special[rng() % 8] : std::ldexp(u, static_cast<int>(rng() % 600) - 300);
          tracks.push_back({a, b, target, error});
        }
      }
    }
    const CandidateSet candidates(40, 150, std::move(tracks));
    ASSERT_GE(candidates.size(), 4096);
    ExpectGreedyPackingOf(candidates, AscendingRanks(candidates),
                          Solve(GreedyAssigner(), candidates));
  }
}

TEST(GreedyAssignerTest, AnswerIsTheGreedyPackingOfItsOrder) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(10, 6, 0.2, seed);
    std::vector<int> id_rank(candidates.size());
    std::iota(id_rank.begin(), id_rank.end(), 0);
    const std::vector<int> ascending = Solve(GreedyAssigner(), candidates);
    const std::vector<int> by_id = Solve(GreedyAssigner({.order = Order::kInputOrder}), candidates);
    ExpectGreedyPackingOf(candidates, AscendingRanks(candidates), ascending);
    ExpectGreedyPackingOf(candidates, id_rank, by_id);
    EXPECT_TRUE(IsMaximal(candidates, ascending)) << "seed " << seed;
    EXPECT_TRUE(IsMaximal(candidates, by_id)) << "seed " << seed;
  }
}

TEST(GreedyAssignerTest, StaysWithinThreeOfTheOptimum) {
  double worst = 1.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const int num_sensors = 6 + static_cast<int>(seed % 5);  // 6..10
    const int num_targets = 3 + static_cast<int>(seed % 3);  // 3..5
    const double density = 0.1 + 0.05 * static_cast<double>(seed % 4);
    const CandidateSet candidates =
        testing::RandomCandidates(num_sensors, num_targets, density, seed);
    const int optimum = testing::SolveByBruteForce(candidates).num_tracks;
    for (Order order : {Order::kAscendingError, Order::kInputOrder}) {
      const int count =
          static_cast<int>(Solve(GreedyAssigner({.order = order}), candidates).size());
      ASSERT_LE(optimum, 3 * count) << "seed " << seed;
      if (count > 0) worst = std::max(worst, static_cast<double>(optimum) / count);
    }
  }
  std::cout << "greedy: worst OPT / greedy over 200 instances = " << worst << "\n";
  ::testing::Test::RecordProperty("worst_ratio", std::to_string(worst));
}

TEST(GreedyAssignerTest, LargeInstanceIsTheGreedyPacking) {
  // 2000 targets, 4000 sensors, all pairs of the 8 nearest: 56,000 candidates.
  const CandidateSet candidates = testing::NearestSensorCandidates(2000, 8, /*seed=*/5);
  ExpectGreedyPackingOf(candidates, AscendingRanks(candidates),
                        Solve(GreedyAssigner(), candidates));
}

TEST(GreedyAssignerTest, ServesMinErrorWithTheSameScan) {
  const CandidateSet candidates = StarOfThree();
  const AssignmentResult result =
      GreedyAssigner().Solve({.candidates = candidates, .objective = Objective::kMinError});
  EXPECT_EQ(result.status, SolveStatus::kSolved);
  EXPECT_EQ(result.track_ids, (std::vector<int>{1}));
}

TEST(GreedyAssignerTest, EmptyCandidateSet) {
  const CandidateSet candidates(4, 2, {});
  const AssignmentResult result = GreedyAssigner().Solve({.candidates = candidates});
  EXPECT_EQ(result.status, SolveStatus::kSolved);
  EXPECT_EQ(result.num_tracks, 0);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 1}));
  EXPECT_TRUE(GreedyAssigner().Solve({.candidates = CandidateSet()}).track_ids.empty());
}

TEST(GreedyAssignerTest, TraitsDeclareBothObjectivesAndRatioThree) {
  const AssignerTraits traits = GreedyAssigner().traits();
  EXPECT_TRUE(traits.supports_max_tracks);
  EXPECT_TRUE(traits.supports_min_error);
  EXPECT_FALSE(traits.exact);
  EXPECT_EQ(traits.max_tracks_ratio, 3.0);
  EXPECT_FALSE(traits.min_error_ratio.has_value());
  EXPECT_FALSE(traits.needs_scene);
}

TEST(PackingOwnersTest, TracksWhoHoldsEachSensorAndTarget) {
  const CandidateSet candidates = StarOfThree();
  PackingOwners owners(candidates);
  EXPECT_EQ(owners.num_elements(), 6 + 3);
  // M = (1, 2, t1): sensors 1 and 2, target 1 is element 6 + 1.
  EXPECT_EQ(owners.elements(1), (std::array<int, 3>{1, 2, 7}));
  owners.Take(1);
  EXPECT_EQ(owners.owner(1), 1);
  EXPECT_EQ(owners.owner(7), 1);
  EXPECT_EQ(owners.owner(0), PackingOwners::kFree);
  EXPECT_FALSE(owners.IsFree(0));  // A shares sensor 1
  EXPECT_FALSE(owners.IsFree(3));  // D shares target 1
  owners.Release(1);
  EXPECT_TRUE(owners.IsFree(0));
  EXPECT_EQ(owners.owner(7), PackingOwners::kFree);
}

TEST(PackingOwnersTest, ExtendGreedilyAddsOnlyWhatIsFreeAtItsTurn) {
  const CandidateSet candidates = StarOfThree();
  PackingOwners owners(candidates);
  owners.Take(2);  // C holds sensors 2, 3 and target 2
  std::vector<int> packing = {2};
  const std::vector<int> order = {1, 3, 0};
  // M is blocked by C (sensor 2); D and A are then free.
  ExtendGreedily(order, owners, &packing);
  EXPECT_EQ(packing, (std::vector<int>{2, 3, 0}));
  EXPECT_EQ(owners.owner(4), 3);
  EXPECT_EQ(owners.owner(0), 0);
}

}  // namespace
}  // namespace foa::plugins
