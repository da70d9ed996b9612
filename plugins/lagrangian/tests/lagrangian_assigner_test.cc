// The Lagrangian assigner against the exact optimum: its bounds hold, its
// gap never understates the true one, and the count never falls below
// 2-local's.
#include "foa/plugins/lagrangian/lagrangian_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "foa/plugins/exact/exact_assigner.h"
#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/plugins/two_local/two_local_assigner.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"
#include "lagrangian/ejection_chains.h"
#include "lagrangian/error_descent.h"

namespace foa::plugins {
namespace {

constexpr Objective kObjectives[] = {Objective::kMaxTracks, Objective::kMinError};

// Holds an answer's certificate to the optimum: the bounds bracket it and
// the gap is at least the true relative gap.
void ExpectCertifiedAgainst(const AssignmentResult& answer, const AssignmentResult& optimum,
                            Objective objective) {
  ASSERT_TRUE(answer.stats.upper_bound && answer.stats.gap);
  EXPECT_LE(answer.num_tracks, optimum.num_tracks);
  EXPECT_GE(*answer.stats.upper_bound, optimum.num_tracks);
  const double count_gap =
      optimum.num_tracks > 0
          ? static_cast<double>(optimum.num_tracks - answer.num_tracks) / optimum.num_tracks
          : 0.0;
  EXPECT_GE(*answer.stats.gap + 1e-12, count_gap);
  if (objective == Objective::kMinError && answer.num_tracks == optimum.num_tracks) {
    ASSERT_TRUE(answer.stats.lower_bound);
    const double slack = testing::ErrorSlack(optimum.total_error);
    EXPECT_LE(*answer.stats.lower_bound, optimum.total_error + slack);
    EXPECT_GE(answer.total_error + slack, optimum.total_error);
    if (answer.total_error > 0) {
      EXPECT_GE(*answer.stats.gap + 1e-9,
                (answer.total_error - optimum.total_error) / answer.total_error);
    }
  }
}

TEST(LagrangianAssignerTest, BoundsBracketTheExactOptimum) {
  // Cameras scattered in the square (the certified-assignment family),
  // small enough for the exact solver; with and without blocked views.
  const LagrangianAssigner lagrangian;
  const ExactAssigner exact;
  int proven = 0, instances = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    const testing::ScatteredCameraFamily family{.num_targets = 12,
                                                .num_cameras = 24 + 12 * static_cast<int>(seed % 2),
                                                .threshold = 0.12,
                                                .blocked_fraction = seed % 3 == 0 ? 0.3 : 0.0};
    const CandidateSet candidates = testing::ScatteredCameraCandidates(family, seed);
    for (Objective objective : kObjectives) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + ObjectiveName(objective));
      const AssignmentProblem problem{.candidates = candidates, .objective = objective};
      const AssignmentResult answer = lagrangian.Solve(problem);
      const AssignmentResult optimum = exact.Solve(problem);
      ASSERT_TRUE(optimum.stats.proven_optimal.value_or(false));
      testing::ExpectConsistentResult(problem, answer);
      ExpectCertifiedAgainst(answer, optimum, objective);
      ++instances;
      proven += *answer.stats.gap <= 1e-3;
    }
  }
  std::cout << "lagrangian: gap <= 1e-3 proven on " << proven << " of " << instances
            << " instances\n";
}

TEST(LagrangianAssignerTest, MatchesTheBruteForceOptimumOnTinyInstances) {
  const LagrangianAssigner lagrangian;
  int optimal = 0, proven = 0, instances = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(
        6 + static_cast<int>(seed % 4), 3 + static_cast<int>(seed % 2), 0.35, seed);
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
    const AssignmentResult answer =
        lagrangian.Solve({.candidates = candidates, .objective = Objective::kMinError});
    ++instances;
    optimal += answer.num_tracks == optimum.num_tracks &&
               answer.total_error <= optimum.total_error + testing::ErrorSlack(optimum.total_error);
    proven += *answer.stats.gap <= 1e-9;
  }
  std::cout << "lagrangian: optimal on " << optimal << ", gap <= 1e-9 on " << proven << " of "
            << instances << " tiny instances\n";
  // Every proven answer is optimal (the conformance kit checks each); most
  // tiny instances are solved outright by the local searches.
  EXPECT_GE(optimal, proven);
  EXPECT_GE(optimal, instances * 9 / 10);
}

TEST(LagrangianAssignerTest, ProvesASmallGapWhereTheRelaxationIsTight) {
  // The 100-target instance of `foa bench assign` (seed 1): the LP optimum,
  // 0.53133, is within 0.04 % of the exact optimum, 0.53154 (`exact`), so
  // the exact LP duals prove nearly all of it and what gap remains is the
  // answer's; the LP dive and the polish reach 0.5336 (0.42 %). Price steps
  // alone stop at a bound near 0.514 and an answer near 0.630 (18 %).
  // At a gap of 1 % the support's rounding already meets it (0.5338,
  // 0.46 %), and the dive is skipped: the same bound, the answer within it.
  const CandidateSet candidates = testing::NearestSensorCandidates(100, 20, /*seed=*/1);
  for (double gap : {1e-3, 1e-2}) {
    const AssignmentResult answer =
        LagrangianAssigner({.gap = gap})
            .Solve({.candidates = candidates, .objective = Objective::kMinError});
    std::cout << "lagrangian on the nearest family, 100 targets, gap " << gap << ": "
              << answer.BriefReport() << "\n";
    EXPECT_EQ(answer.num_tracks, 100);
    ASSERT_TRUE(answer.stats.lower_bound && answer.stats.gap);
    EXPECT_GE(*answer.stats.lower_bound, 0.5313);
    EXPECT_LE(*answer.stats.lower_bound, 0.53155);
    EXPECT_LE(*answer.stats.gap, 0.01);
  }
}

TEST(LagrangianAssignerTest, NeverFewerTracksThanTwoLocalFromTheSameStart) {
  const LagrangianAssigner lagrangian;
  const TwoLocalAssigner two_local;
  const GreedyAssigner greedy;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CandidateSet candidates = testing::ScatteredCameraCandidates(
        {.num_targets = 40, .num_cameras = 60, .threshold = 0.05}, seed);
    const std::vector<int> start = greedy.Solve({.candidates = candidates}).track_ids;
    const AssignmentResult local = two_local.Solve({.candidates = candidates, .initial = start});
    const AssignmentResult answer = lagrangian.Solve({.candidates = candidates, .initial = start});
    EXPECT_GE(answer.num_tracks, local.num_tracks) << "seed " << seed;
  }
}

// Two copies of one instance side by side: sensors and targets of the
// second shifted past the first's.
CandidateSet TwoCopies(const CandidateSet& one) {
  std::vector<CandidateTrack> tracks(one.tracks().begin(), one.tracks().end());
  for (const CandidateTrack& t : one.tracks()) {
    tracks.push_back({t.sensor_a + one.num_sensors(), t.sensor_b + one.num_sensors(),
                      t.target + one.num_targets(), t.error});
  }
  return CandidateSet(2 * one.num_sensors(), 2 * one.num_targets(), std::move(tracks));
}

TEST(LagrangianAssignerTest, SolvesComponentsAloneWithTheSameAnswerForAnyThreadCount) {
  const CandidateSet one = testing::ScatteredCameraCandidates(
      {.num_targets = 30, .num_cameras = 60, .threshold = 0.06}, 5);
  const CandidateSet both = TwoCopies(one);
  const LagrangianAssigner lagrangian;
  const AssignmentResult single =
      lagrangian.Solve({.candidates = one, .objective = Objective::kMinError});
  std::vector<AssignmentResult> answers;
  for (int threads : {1, 2, 3}) {
    answers.push_back(lagrangian.Solve(
        {.candidates = both, .objective = Objective::kMinError, .num_threads = threads}));
  }
  for (const AssignmentResult& answer : answers) {
    EXPECT_EQ(answer.track_ids, answers[0].track_ids);
    EXPECT_EQ(answer.stats.lower_bound, answers[0].stats.lower_bound);
  }
  const AssignmentResult& answer = answers[0];
  ASSERT_TRUE(answer.stats.components && answer.stats.largest_component);
  EXPECT_GE(*answer.stats.components, 2);
  EXPECT_EQ(answer.num_tracks, 2 * single.num_tracks);
  EXPECT_NEAR(answer.total_error, 2 * single.total_error, 1e-9 * single.total_error);
  EXPECT_EQ(*answer.stats.upper_bound, 2 * *single.stats.upper_bound);
}

TEST(LagrangianAssignerTest, ATimeLimitKeepsTheGreedyStart) {
  const CandidateSet candidates = testing::ScatteredCameraCandidates(
      {.num_targets = 100, .num_cameras = 200, .threshold = 0.02}, 3);
  const GreedyAssigner greedy;
  const LagrangianAssigner lagrangian;
  const AssignmentResult start = greedy.Solve({.candidates = candidates});
  const AssignmentResult answer = lagrangian.Solve(
      {.candidates = candidates, .objective = Objective::kMinError, .time_limit_seconds = 1e-9});
  EXPECT_EQ(answer.status, SolveStatus::kTimeLimitReached);
  EXPECT_FALSE(answer.message.empty());
  EXPECT_GE(answer.num_tracks, start.num_tracks);
  ASSERT_TRUE(answer.stats.upper_bound);  // the prices at 0 prove something still
  EXPECT_GE(*answer.stats.upper_bound, answer.num_tracks);
}

TEST(LagrangianAssignerTest, ATimeLimitKeepsTheWarmStart) {
  // A warm start better than greedy's (an unlimited run's answer) survives a
  // limit that has passed before the first search: every search from it
  // keeps its count and never raises its error at that count.
  const CandidateSet candidates = testing::ScatteredCameraCandidates(
      {.num_targets = 100, .num_cameras = 200, .threshold = 0.02}, 3);
  const LagrangianAssigner lagrangian;
  for (Objective objective : kObjectives) {
    SCOPED_TRACE(ObjectiveName(objective));
    const AssignmentResult warm =
        lagrangian.Solve({.candidates = candidates, .objective = objective});
    const AssignmentResult answer = lagrangian.Solve({.candidates = candidates,
                                                      .objective = objective,
                                                      .initial = warm.track_ids,
                                                      .time_limit_seconds = 1e-9});
    EXPECT_EQ(answer.status, SolveStatus::kTimeLimitReached);
    std::string why;
    EXPECT_TRUE(IsPacking(candidates, answer.track_ids, &why)) << why;
    EXPECT_GE(answer.num_tracks, warm.num_tracks);
    if (answer.num_tracks == warm.num_tracks) {
      EXPECT_LE(answer.total_error, warm.total_error + 1e-12 * warm.total_error);
    }
  }
}

TEST(LagrangianAssignerTest, SpareSensorsUntrackableTargetsAndHugeErrors) {
  // Sensors 6, 7 see nothing; target 3 has no candidate; target 1 can only
  // use sensors 0 and 1, so target 0 must take its pair of the largest
  // error allowed.
  const CandidateSet candidates(
      8, 4, {{0, 1, 0, 1.0}, {2, 3, 0, kMaxTrackError}, {0, 1, 1, 2.0}, {4, 5, 2, 0.5}});
  const LagrangianAssigner lagrangian;
  for (Objective objective : kObjectives) {
    const AssignmentProblem problem{.candidates = candidates, .objective = objective};
    testing::ExpectAssignerConformance(lagrangian, problem);
    const AssignmentResult answer = lagrangian.Solve(problem);
    EXPECT_EQ(answer.num_tracks, 3);
    EXPECT_EQ(answer.untracked_targets, std::vector<int>{3});
    EXPECT_EQ(*answer.stats.upper_bound, 3);
    EXPECT_EQ(answer.total_error, kMaxTrackError + 2.5);
    EXPECT_TRUE(std::isfinite(*answer.stats.gap));
  }
}

TEST(LagrangianAssignerTest, OptionsAreChecked) {
  std::string why;
  EXPECT_TRUE(LagrangianAssigner::Options{}.IsValid(&why));
  EXPECT_FALSE(LagrangianAssigner::Options{.gap = 1.0}.IsValid(&why));
  EXPECT_NE(why.find("gap"), std::string::npos);
  EXPECT_FALSE(LagrangianAssigner::Options{.max_iterations = -1}.IsValid(&why));
}

TEST(ErrorDescentTest, KeepsTheCountAndLowersTheErrorToALocalOptimum) {
  // Two targets, four sensors: the start (0,1)->t0 e=2, (2,3)->t1 e=2
  // re-pairs to (0,2)->t0 e=0.5, (1,3)->t1 e=0.5 by a chain of two steps.
  const CandidateSet candidates(
      4, 2, {{0, 1, 0, 2.0}, {2, 3, 1, 2.0}, {0, 2, 0, 0.5}, {1, 3, 1, 0.5}, {0, 2, 1, 9.0}});
  std::vector<int> packing = {0, 1};
  EXPECT_EQ(DescendError(candidates, &packing), 0);  // a two-track move
  EXPECT_GE(DescendByChains(candidates, &packing), 1);
  EXPECT_EQ(packing, (std::vector<int>{2, 3}));
  // A re-pick: target 0 alone moves from (0, 1) to the free (0, 2).
  std::vector<int> alone = {0};
  EXPECT_EQ(DescendError(candidates, &alone), 1);
  EXPECT_EQ(alone, std::vector<int>{2});
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const CandidateSet random = testing::RandomCandidates(8, 4, 0.3, seed);
    std::vector<int> ids = GreedyAssigner({.order = GreedyAssigner::Options::Order::kInputOrder})
                               .Solve({.candidates = random})
                               .track_ids;
    double before = 0.0;
    for (int id : ids) before += random[id].error;
    const std::size_t count = ids.size();
    DescendError(random, &ids);
    double after = 0.0;
    for (int id : ids) after += random[id].error;
    std::string why;
    EXPECT_TRUE(IsPacking(random, ids, &why)) << why;
    EXPECT_EQ(ids.size(), count);
    EXPECT_LE(after, before);
    // No re-pick remains: no tracked target has a cheaper candidate over
    // free sensors and its own.
    for (int id : ids) {
      for (int other : random.of_target(random[id].target)) {
        std::vector<int> swapped = ids;
        std::replace(swapped.begin(), swapped.end(), id, other);
        if (IsPacking(random, swapped, nullptr)) {
          EXPECT_GE(random[other].error, random[id].error) << "seed " << seed;
        }
      }
    }
  }
}

TEST(ErrorDescentTest, PastTheDeadlineOnePassRuns) {
  // Target 1's re-pick to (4, 5) frees sensor 2 for target 0's re-pick to
  // (2, 3), which the second pass makes (target 0 is scanned first).
  const CandidateSet candidates(6, 2,
                                {{0, 1, 0, 2.0}, {2, 3, 0, 1.0}, {2, 4, 1, 2.0}, {4, 5, 1, 1.0}});
  std::vector<int> packing = {0, 2};
  EXPECT_EQ(DescendError(candidates, &packing), 2);
  EXPECT_EQ(packing, (std::vector<int>{1, 3}));
  packing = {0, 2};
  EXPECT_EQ(DescendError(candidates, &packing, std::chrono::steady_clock::now()), 1);
  EXPECT_EQ(packing, (std::vector<int>{0, 3}));
}

TEST(EjectionChainsTest, AugmentingChainThroughTwoTracks) {
  // Target 2 is untracked: its only candidate (0, 1) is held by target 0,
  // whose other candidate (2, 3) is held by target 1, whose other candidate
  // (4, 5) is free. No 1-out-2-in swap exists (two steps are not enough);
  // the chain 2 -> 0 -> 1 adds a track.
  const CandidateSet candidates(
      6, 3, {{0, 1, 0, 1.0}, {2, 3, 0, 1.0}, {2, 3, 1, 1.0}, {4, 5, 1, 1.0}, {0, 1, 2, 1.0}});
  std::vector<int> packing = {0, 2};
  EXPECT_FALSE(testing::FindImprovementByBruteForce(candidates, packing).has_value());
  EXPECT_EQ(AugmentByChains(candidates, &packing), 1);
  EXPECT_EQ(packing, (std::vector<int>{1, 3, 4}));
}

TEST(EjectionChainsTest, RotationOfThreePairsLowersTheError) {
  // Three targets on three pairs, each holding its second-best pair: only
  // rotating all three (no two-track move) reaches the best 3 x 1.0.
  const CandidateSet candidates(6, 3,
                                {{0, 1, 0, 2.0},
                                 {2, 3, 0, 1.0},  // target 0: best on (2,3)
                                 {2, 3, 1, 2.0},
                                 {4, 5, 1, 1.0},  // target 1: best on (4,5)
                                 {4, 5, 2, 2.0},
                                 {0, 1, 2, 1.0}});  // target 2: best on (0,1)
  std::vector<int> packing = {0, 2, 4};
  std::vector<int> two_track = packing;
  EXPECT_EQ(DescendError(candidates, &two_track), 0);
  EXPECT_EQ(DescendByChains(candidates, &packing), 1);
  EXPECT_EQ(packing, (std::vector<int>{1, 3, 5}));
}

TEST(EjectionChainsTest, AnExpiredDeadlineStopsTheSearches) {
  // The instances above, whose chains the searches find without a deadline
  // (tests above), with one that has passed: no search runs.
  const auto expired = std::chrono::steady_clock::now();
  const CandidateSet augmentable(
      6, 3, {{0, 1, 0, 1.0}, {2, 3, 0, 1.0}, {2, 3, 1, 1.0}, {4, 5, 1, 1.0}, {0, 1, 2, 1.0}});
  std::vector<int> packing = {0, 2};
  EXPECT_EQ(AugmentByChains(augmentable, &packing, expired), 0);
  EXPECT_EQ(packing, (std::vector<int>{0, 2}));
  const CandidateSet rotatable(6, 3,
                               {{0, 1, 0, 2.0},
                                {2, 3, 0, 1.0},
                                {2, 3, 1, 2.0},
                                {4, 5, 1, 1.0},
                                {4, 5, 2, 2.0},
                                {0, 1, 2, 1.0}});
  packing = {0, 2, 4};
  EXPECT_EQ(DescendByChains(rotatable, &packing, kMaxDescentSearches, expired), 0);
  EXPECT_EQ(packing, (std::vector<int>{0, 2, 4}));
}

TEST(EjectionChainsTest, KeepTheInvariantsOnRandomInstances) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const CandidateSet candidates = testing::ScatteredCameraCandidates(
        {.num_targets = 25, .num_cameras = 50, .threshold = 0.08}, seed);
    std::vector<int> packing = GreedyAssigner().Solve({.candidates = candidates}).track_ids;
    const std::size_t start_count = packing.size();
    AugmentByChains(candidates, &packing);
    std::string why;
    ASSERT_TRUE(IsPacking(candidates, packing, &why)) << why;
    EXPECT_GE(packing.size(), start_count);
    std::vector<int> tracked_before;
    double before = 0.0;
    for (int id : packing) {
      tracked_before.push_back(candidates[id].target);
      before += candidates[id].error;
    }
    DescendByChains(candidates, &packing);
    ASSERT_TRUE(IsPacking(candidates, packing, &why)) << why;
    std::vector<int> tracked_after;
    double after = 0.0;
    for (int id : packing) {
      tracked_after.push_back(candidates[id].target);
      after += candidates[id].error;
    }
    EXPECT_EQ(tracked_after, tracked_before) << "seed " << seed;
    EXPECT_LE(after, before + 1e-12 * before) << "seed " << seed;
  }
}

}  // namespace
}  // namespace foa::plugins
