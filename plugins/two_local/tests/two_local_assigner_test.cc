#include "foa/plugins/two_local/two_local_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa::plugins {
namespace {

// Runs 2-local and checks the result's figures; returns it.
AssignmentResult Solve(const CandidateSet& candidates, std::vector<int> initial = {}) {
  const AssignmentProblem problem{.candidates = candidates, .initial = std::move(initial)};
  AssignmentResult result = TwoLocalAssigner().Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kSolved) << result.message;
  testing::ExpectConsistentResult(problem, result);
  EXPECT_TRUE(result.stats.figures.Integer("improving_swaps").has_value());
  EXPECT_TRUE(result.stats.figures.Integer("passes").has_value());
  return result;
}

// The packing sorted by target, as Solve() orders its answer.
std::vector<int> ByTarget(const CandidateSet& candidates, std::vector<int> ids) {
  std::sort(ids.begin(), ids.end(),
            [&candidates](int x, int y) { return candidates[x].target < candidates[y].target; });
  return ids;
}

// The paper's Fig. 13: cameras c_1..c_10 at x = 1..10 (sensors 0..9),
// targets t_1..t_5 at depths z = 9, 7, 5, 3, 1 (targets 0..4), metric Z / b
// with b = x_j - x_i, delta_0 = 1: (t_k, c_i, c_j) is valid iff z_k <= b.
// That is 1 + 6 + 15 + 28 + 45 = 95 candidates (pairs with b >= 9, 7, 5, 3, 1).
CandidateSet Figure13() {
  const double depth[] = {9, 7, 5, 3, 1};
  std::vector<CandidateTrack> tracks;
  for (int target = 0; target < 5; ++target) {
    for (int i = 0; i < 10; ++i) {
      for (int j = i + 1; j < 10; ++j) {
        const double error = depth[target] / (j - i);  // camera x = index + 1
        if (error <= 1.0) tracks.push_back({i, j, target, error});
      }
    }
  }
  return CandidateSet(10, 5, std::move(tracks));
}

// (t_k, c_i, c_j) of the paper, 1-based, as a candidate id of Figure13().
int Fig13Id(const CandidateSet& candidates, int k, int i, int j) {
  return candidates.Find(i - 1, j - 1, k - 1);
}

// The instance behind ratio 2: packed a1, a2; the optimum p1, s1, s2, p2,
// where p1 meets only a1, p2 only a2, and s1, s2 meet both:
//   id 0  a1 = (0, 1, t0) 0.1     id 2  p1 = (0, 4, t2) 0.5
//   id 1  a2 = (2, 3, t1) 0.2     id 3  s1 = (1, 2, t3) 0.6
//                                 id 4  s2 = (3, 5, t0) 0.7
//                                 id 5  p2 = (6, 7, t1) 0.8
CandidateSet HalfOfTheOptimum() {
  return CandidateSet(8, 4,
                      {{0, 1, 0, 0.1},
                       {2, 3, 1, 0.2},
                       {0, 4, 2, 0.5},
                       {1, 2, 3, 0.6},
                       {3, 5, 0, 0.7},
                       {6, 7, 1, 0.8}});
}

// An improvement of `packing` (0-out-1-in or 1-out-2-in), found through the
// sensor and target indices instead of over all pairs: only candidates
// meeting a packed track s and nothing else packed can replace s. Faster
// than the brute force, and independent of the assigner's buckets.
std::optional<testing::Improvement> FindImprovementLocally(const CandidateSet& candidates,
                                                           const std::vector<int>& packing) {
  std::vector<int> sensor_owner(candidates.num_sensors(), -1);
  std::vector<int> target_owner(candidates.num_targets(), -1);
  for (int p = 0; p < static_cast<int>(packing.size()); ++p) {
    const CandidateTrack& track = candidates[packing[p]];
    sensor_owner[track.sensor_a] = sensor_owner[track.sensor_b] = target_owner[track.target] = p;
  }
  // True when every element of `id` is free or held by packing[p] (p = -1: free).
  auto held_at_most_by = [&](int id, int p) {
    const CandidateTrack& track = candidates[id];
    for (int owner :
         {sensor_owner[track.sensor_a], sensor_owner[track.sensor_b], target_owner[track.target]}) {
      if (owner != -1 && owner != p) return false;
    }
    return true;
  };
  for (int id = 0; id < candidates.size(); ++id) {
    if (held_at_most_by(id, -1)) return testing::Improvement{-1, {id, -1}};
  }
  std::vector<int> replacements;
  for (int p = 0; p < static_cast<int>(packing.size()); ++p) {
    const CandidateTrack& out = candidates[packing[p]];
    replacements.clear();
    for (auto ids : {candidates.of_sensor(out.sensor_a), candidates.of_sensor(out.sensor_b),
                     candidates.of_target(out.target)}) {
      for (int id : ids) {
        if (id != packing[p] && held_at_most_by(id, p)) replacements.push_back(id);
      }
    }
    std::sort(replacements.begin(), replacements.end());
    replacements.erase(std::unique(replacements.begin(), replacements.end()), replacements.end());
    for (std::size_t i = 0; i < replacements.size(); ++i) {
      for (std::size_t j = i + 1; j < replacements.size(); ++j) {
        if (!candidates[replacements[i]].ConflictsWith(candidates[replacements[j]])) {
          return testing::Improvement{p, {replacements[i], replacements[j]}};
        }
      }
    }
  }
  return std::nullopt;
}

TEST(TwoLocalAssignerTest, SwapsTheMiddleOfAChainForItsEnds) {
  // A = (0, 1, t0) 0.5, M = (1, 2, t1) 0.1, C = (2, 3, t2) 0.6: M conflicts
  // with A and C, which are disjoint. Greedy takes M alone; pass 1 finds A
  // and C in M's bucket and swaps; pass 2 finds nothing.
  const CandidateSet candidates(4, 3, {{0, 1, 0, 0.5}, {1, 2, 1, 0.1}, {2, 3, 2, 0.6}});
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(result.total_error, 0.5 + 0.6);
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_EQ(result.stats.figures.Integer("passes"), 2);
}

TEST(TwoLocalAssignerTest, RecoversWhatGreedyLosesOnAStar) {
  // M = (1, 2, t1) 0.1 conflicts with A = (0, 1, t0) 0.5, C = (2, 3, t2) 0.6
  // and D = (4, 5, t1) 0.7, which are disjoint: greedy keeps M alone (1 of
  // 3). Pass 1 swaps M for the first disjoint pair of its bucket [A, C, D],
  // A and C; pass 2's maximal fill adds D and finds no swap.
  const CandidateSet candidates(6, 3,
                                {{0, 1, 0, 0.5}, {1, 2, 1, 0.1}, {2, 3, 2, 0.6}, {4, 5, 1, 0.7}});
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{0, 3, 2}));  // t0, t1, t2
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_EQ(result.stats.figures.Integer("passes"), 2);
}

TEST(TwoLocalAssignerTest, DropsBucketMembersMadeStaleByAnEarlierSwap) {
  // Greedy packs s1 = (0, 1, t0) and s2 = (2, 3, t1). Bucket of s1: b1 =
  // (0, 8, t2), c1 = (1, 9, t3); bucket of s2: b2 = (2, 8, t4), c2 = (3, 10,
  // t5). Swapping s1 for b1, c1 takes sensor 8, so b2 is stale when s2's
  // bucket comes up and s2 stays. The optimum is 3 as well.
  const CandidateSet candidates(11, 6,
                                {{0, 1, 0, 0.1},     // 0 s1
                                 {2, 3, 1, 0.2},     // 1 s2
                                 {0, 8, 2, 0.5},     // 2 b1
                                 {1, 9, 3, 0.6},     // 3 c1
                                 {2, 8, 4, 0.7},     // 4 b2
                                 {3, 10, 5, 0.8}});  // 5 c2
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 3);
}

// True when removing packing[out] and adding `in` leaves a packing one larger.
bool IsOneOutTwoIn(const CandidateSet& candidates, std::vector<int> packing, int out,
                   std::vector<int> in) {
  packing.erase(packing.begin() + out);
  packing.insert(packing.end(), in.begin(), in.end());
  return IsPacking(candidates, packing, nullptr);
}

TEST(TwoLocalAssignerTest, PaperFigure13PackingIsNotTwoLocalButFiveThirdsIsAttained) {
  const CandidateSet candidates = Figure13();
  ASSERT_EQ(candidates.size(), 95);
  // The optimum (t1, 1, 10), (t2, 2, 9), (t3, 3, 8), (t4, 4, 7), (t5, 5, 6).
  const std::vector<int> paper_optimum = {
      Fig13Id(candidates, 1, 1, 10), Fig13Id(candidates, 2, 2, 9), Fig13Id(candidates, 3, 3, 8),
      Fig13Id(candidates, 4, 4, 7), Fig13Id(candidates, 5, 5, 6)};
  std::string why;
  EXPECT_TRUE(IsPacking(candidates, paper_optimum, &why)) << why;
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 5);

  // The paper's "2-local" solution (t4, 3, 6), (t5, 8, 9), (t3, 5, 10):
  // valid (errors 3 / 3, 1 / 1, 5 / 5, all at delta_0 = 1) and a packing,
  // but NOT 2-locally optimal: with (t5, 8, 9) out, cameras 1, 2, 4, 7, 8, 9
  // and targets t1, t2, t5 are free, and (t2, 1, 8) (b = 7 = z_2) and
  // (t5, 2, 4) (b = 2 > z_5) go in.
  const std::vector<int> paper_local = {Fig13Id(candidates, 4, 3, 6), Fig13Id(candidates, 5, 8, 9),
                                        Fig13Id(candidates, 3, 5, 10)};
  for (int id : paper_local) {
    ASSERT_NE(id, -1);
    EXPECT_EQ(candidates[id].error, 1.0);
  }
  EXPECT_TRUE(IsPacking(candidates, paper_local, &why)) << why;
  EXPECT_TRUE(IsOneOutTwoIn(candidates, paper_local, 1,
                            {Fig13Id(candidates, 2, 1, 8), Fig13Id(candidates, 5, 2, 4)}));
  const AssignmentResult improved = Solve(candidates, paper_local);
  EXPECT_GE(improved.num_tracks, 4);
  EXPECT_GE(*improved.stats.figures.Integer("improving_swaps"), 1);

  // Another packing of 3 is 2-locally optimal, so 5 / 3 is attained all the
  // same: (t3, 1, 10), (t4, 2, 8), (t5, 3, 9) leave cameras 4..7 free, whose
  // baselines (<= 3) serve neither t1 (z = 9) nor t2 (z = 7); and taking any
  // track out frees too little for two (the brute force checks all swaps).
  const std::vector<int> local = {Fig13Id(candidates, 3, 1, 10), Fig13Id(candidates, 4, 2, 8),
                                  Fig13Id(candidates, 5, 3, 9)};
  EXPECT_TRUE(IsPacking(candidates, local, &why)) << why;
  EXPECT_FALSE(testing::FindImprovementByBruteForce(candidates, local).has_value());
  // As a warm start it is kept as it is: one pass, no swap.
  const AssignmentResult warm = Solve(candidates, local);
  EXPECT_EQ(warm.track_ids, ByTarget(candidates, local));
  EXPECT_EQ(warm.stats.figures.Integer("improving_swaps"), 0);
  EXPECT_EQ(warm.stats.figures.Integer("passes"), 1);

  // From greedy, the answer is 2-locally optimal too, so within 2 of 5.
  const AssignmentResult cold = Solve(candidates);
  EXPECT_GE(2 * cold.num_tracks, 5);
  EXPECT_FALSE(testing::FindImprovementByBruteForce(candidates, cold.track_ids).has_value());
}

TEST(TwoLocalAssignerTest, RatioTwoIsAttainedSoThePapersFiveThirdsDoesNotHold) {
  // Greedy packs a1 and a2 (the least errors); every other candidate meets
  // both or, for p1 and p2, only one, alone in its bucket. So 2-local stays
  // at 2 tracks while p1, s1, s2, p2 are 4 disjoint candidates.
  const CandidateSet candidates = HalfOfTheOptimum();
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{0, 1}));
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 0);
  EXPECT_FALSE(testing::FindImprovementByBruteForce(candidates, result.track_ids).has_value());
  std::string why;
  EXPECT_TRUE(IsPacking(candidates, std::vector<int>{2, 3, 4, 5}, &why)) << why;
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 4);
}

TEST(TwoLocalAssignerTest, RandomInstancesAreLocallyOptimalAndWithinTwo) {
  double worst_two_local = 1.0;
  double worst_greedy = 1.0;
  long long total_swaps = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const int num_sensors = 6 + static_cast<int>(seed % 5);  // 6..10
    const int num_targets = 3 + static_cast<int>(seed % 3);  // 3..5
    const double density = 0.1 + 0.05 * static_cast<double>(seed % 5);
    const CandidateSet candidates =
        testing::RandomCandidates(num_sensors, num_targets, density, seed);
    const int optimum = testing::SolveByBruteForce(candidates).num_tracks;
    const int greedy = GreedyAssigner().Solve({.candidates = candidates}).num_tracks;
    const AssignmentResult result = Solve(candidates);
    total_swaps += *result.stats.figures.Integer("improving_swaps");
    ASSERT_FALSE(testing::FindImprovementByBruteForce(candidates, result.track_ids).has_value())
        << "seed " << seed;
    ASSERT_LE(optimum, 2 * result.num_tracks) << "seed " << seed;
    ASSERT_GE(result.num_tracks, greedy) << "seed " << seed;
    EXPECT_LE(*result.stats.figures.Integer("passes"),
              *result.stats.figures.Integer("improving_swaps") + 1);
    if (result.num_tracks > 0) {
      worst_two_local = std::max(worst_two_local, static_cast<double>(optimum) / result.num_tracks);
      worst_greedy = std::max(worst_greedy, static_cast<double>(optimum) / greedy);
    }
  }
  EXPECT_GT(total_swaps, 0) << "no instance exercised a swap";
  std::cout << "2-local: worst OPT / 2-local " << worst_two_local << ", OPT / greedy "
            << worst_greedy << ", " << total_swaps << " swaps over 300 instances\n";
  ::testing::Test::RecordProperty("worst_ratio", std::to_string(worst_two_local));
  ::testing::Test::RecordProperty("worst_greedy_ratio", std::to_string(worst_greedy));
}

TEST(TwoLocalAssignerTest, ImprovesAWarmStart) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(9, 5, 0.25, seed);
    // A poor warm start: a single track.
    const std::vector<int> initial =
        candidates.empty() ? std::vector<int>{} : std::vector<int>{candidates.size() - 1};
    const AssignmentResult result = Solve(candidates, initial);
    EXPECT_GE(result.num_tracks, static_cast<int>(initial.size()));
    EXPECT_FALSE(testing::FindImprovementByBruteForce(candidates, result.track_ids).has_value())
        << "seed " << seed;
  }
}

TEST(TwoLocalAssignerTest, KeepsAnOptimalWarmStart) {
  // A maximum packing admits no improvement, so no pass changes it.
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(9, 5, 0.25, seed);
    const std::vector<int> optimum = testing::SolveByBruteForce(candidates).track_ids;
    const AssignmentResult result = Solve(candidates, optimum);
    EXPECT_EQ(result.track_ids, ByTarget(candidates, optimum)) << "seed " << seed;
    EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 0);
    EXPECT_EQ(result.stats.figures.Integer("passes"), 1);
  }
}

TEST(TwoLocalAssignerTest, IsDeterministic) {
  const CandidateSet candidates = testing::NearestSensorCandidates(300, 8, /*seed=*/2);
  const CandidateSet copy = candidates;
  EXPECT_EQ(Solve(candidates).track_ids, Solve(copy).track_ids);
}

TEST(TwoLocalAssignerTest, LargeInstanceIsLocallyOptimal) {
  // 2000 targets, 4000 sensors, all pairs of the 8 nearest: 56,000 candidates.
  const CandidateSet candidates = testing::NearestSensorCandidates(2000, 8, /*seed=*/5);
  const AssignmentResult greedy = GreedyAssigner().Solve({.candidates = candidates});
  const AssignmentResult result = Solve(candidates);
  std::cout << "greedy " << greedy.num_tracks << " tracks, 2-local " << result.num_tracks
            << " tracks after " << *result.stats.figures.Integer("improving_swaps") << " swaps in "
            << *result.stats.figures.Integer("passes") << " passes\n";
  EXPECT_GT(*result.stats.figures.Integer("improving_swaps"), 0);
  // Each swap adds a track, and so may each pass's maximal fill.
  EXPECT_GE(result.num_tracks,
            greedy.num_tracks + *result.stats.figures.Integer("improving_swaps"));
  const std::optional<testing::Improvement> improvement =
      FindImprovementLocally(candidates, result.track_ids);
  EXPECT_FALSE(improvement.has_value())
      << "out " << improvement->out << ", in " << improvement->in[0] << ", " << improvement->in[1];
}

TEST(TwoLocalAssignerTest, LocalCheckerAgreesWithTheBruteForce) {
  // The large test's oracle, checked against the brute force on packings
  // that do and do not admit an improvement.
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(9, 5, 0.2, seed);
    const std::vector<int> greedy = GreedyAssigner().Solve({.candidates = candidates}).track_ids;
    const std::vector<int> partial(greedy.begin(), greedy.begin() + greedy.size() / 2);
    for (const std::vector<int>& packing : {greedy, partial}) {
      EXPECT_EQ(FindImprovementLocally(candidates, packing).has_value(),
                testing::FindImprovementByBruteForce(candidates, packing).has_value())
          << "seed " << seed;
    }
  }
}

TEST(TwoLocalAssignerTest, StopsAtTheTimeLimitWithAMaximalPacking) {
  // The star of RecoversWhatGreedyLosesOnAStar: pass 1 swaps M for A and C;
  // the limit is then past, and D, now free, is added before returning.
  const CandidateSet candidates(6, 3,
                                {{0, 1, 0, 0.5}, {1, 2, 1, 0.1}, {2, 3, 2, 0.6}, {4, 5, 1, 0.7}});
  const AssignmentResult result =
      TwoLocalAssigner().Solve({.candidates = candidates, .time_limit_seconds = 1e-12});
  EXPECT_EQ(result.status, SolveStatus::kTimeLimitReached);
  EXPECT_FALSE(result.message.empty());
  EXPECT_EQ(result.track_ids, (std::vector<int>{0, 3, 2}));
  EXPECT_EQ(result.stats.figures.Integer("passes"), 1);
}

TEST(TwoLocalAssignerTest, EmptyCandidateSet) {
  const CandidateSet candidates(4, 2, {});
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.num_tracks, 0);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 1}));
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 0);
  EXPECT_EQ(result.stats.figures.Integer("passes"), 1);
}

TEST(TwoLocalAssignerTest, SupportsMaxTracksOnly) {
  const AssignerTraits traits = TwoLocalAssigner().traits();
  EXPECT_TRUE(traits.supports_max_tracks);
  EXPECT_FALSE(traits.supports_min_error);
  EXPECT_FALSE(traits.exact);
  EXPECT_EQ(traits.max_tracks_ratio, 2.0);
  const CandidateSet candidates(3, 1, {{0, 1, 0, 0.5}});
  const AssignmentResult result =
      TwoLocalAssigner().Solve({.candidates = candidates, .objective = Objective::kMinError});
  EXPECT_EQ(result.status, SolveStatus::kUnsupportedObjective);
  EXPECT_TRUE(result.track_ids.empty());
}

}  // namespace
}  // namespace foa::plugins
