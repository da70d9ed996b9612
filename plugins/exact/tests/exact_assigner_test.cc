// ExactAssigner against the brute-force oracle, on hand-made instances, and
// under a time limit.
#include "foa/plugins/exact/exact_assigner.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "foa/plugins/lagrangian/lagrangian_assigner.h"
#include "foa/plugins/two_local/two_local_assigner.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa::plugins {
namespace {

AssignmentResult SolveExactly(const CandidateSet& candidates,
                              Objective objective = Objective::kMaxTracks) {
  return ExactAssigner().Solve({.candidates = candidates, .objective = objective});
}

void ExpectPacking(const CandidateSet& candidates, const AssignmentResult& result) {
  std::string why;
  EXPECT_TRUE(IsPacking(candidates, result.track_ids, &why)) << why;
}

void ExpectSolvedOptimally(const AssignmentResult& result) {
  EXPECT_EQ(result.status, SolveStatus::kSolved) << result.message;
  ASSERT_TRUE(result.stats.proven_optimal.has_value());
  EXPECT_TRUE(*result.stats.proven_optimal);
  EXPECT_TRUE(result.stats.figures.Integer("nodes").has_value());
}

TEST(ExactAssignerTest, TraitsClaimExactnessForBothObjectives) {
  const AssignerTraits traits = ExactAssigner().traits();
  EXPECT_TRUE(traits.Supports(Objective::kMaxTracks));
  EXPECT_TRUE(traits.Supports(Objective::kMinError));
  EXPECT_TRUE(traits.exact);
  EXPECT_EQ(traits.max_tracks_ratio, 1.0);
  EXPECT_EQ(traits.min_error_ratio, 1.0);
  EXPECT_FALSE(traits.needs_scene);
  EXPECT_NE(traits.summary.find("integer program (CBC)"), std::string::npos);
}

struct RandomFamily {
  int num_sensors;
  int num_targets;
  double density;
};

// Sparse to dense, few to many candidates per target, all small enough for
// the brute force (at most about 25 candidates per target, 6 targets).
constexpr RandomFamily kFamilies[] = {
    {4, 2, 0.5}, {6, 3, 0.4}, {8, 4, 0.3}, {9, 4, 0.6}, {10, 5, 0.15}, {12, 6, 0.08}, {7, 5, 0.3},
};

TEST(ExactAssignerTest, MatchesBruteForceOnRandomInstances) {
  int instances = 0;
  for (const RandomFamily& family : kFamilies) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      const CandidateSet candidates =
          testing::RandomCandidates(family.num_sensors, family.num_targets, family.density, seed);
      const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
      for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
        SCOPED_TRACE(::testing::Message()
                     << family.num_sensors << " sensors, " << family.num_targets << " targets, "
                     << "density " << family.density << ", seed " << seed << ", "
                     << ObjectiveName(objective));
        const AssignmentResult result = SolveExactly(candidates, objective);
        ExpectSolvedOptimally(result);
        ExpectPacking(candidates, result);
        EXPECT_EQ(result.num_tracks, optimum.num_tracks);
        EXPECT_NEAR(result.total_error, optimum.total_error, 1e-9 * optimum.total_error);
      }
      ++instances;
    }
  }
  EXPECT_EQ(instances, 7 * 30);
}

TEST(ExactAssignerTest, BeatsTheCheapestFirstChoiceOnCount) {
  // Greedy by error takes id 0 (error 0.1, sensors 1 and 2, target 0), which
  // conflicts with both others: 1 track. Ids 1 and 2 share nothing: sensors
  // {0, 1} and {2, 3}, targets 1 and 0, so the optimum is 2 tracks of total
  // error 0.5 + 0.6 = 1.1.
  const CandidateSet candidates(4, 2, {{1, 2, 0, 0.1}, {0, 1, 1, 0.5}, {2, 3, 0, 0.6}});
  for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
    const AssignmentResult result = SolveExactly(candidates, objective);
    ExpectSolvedOptimally(result);
    EXPECT_EQ(result.track_ids, (std::vector<int>{2, 1}));  // ordered by target
    EXPECT_DOUBLE_EQ(result.total_error, 1.1);
    EXPECT_TRUE(result.untracked_targets.empty());
  }
}

TEST(ExactAssignerTest, AmongEqualCountsTheErrorDecides) {
  // Two packings of 2 tracks: {(0, 1, 0), (2, 3, 1)} with 0.2 + 0.3 = 0.5 and
  // {(0, 2, 0), (1, 3, 1)} with 0.1 + 0.1 = 0.2. (0, 1, 1) alone (0.05) is
  // cheaper but tracks one target: it conflicts with all four others (sensor
  // 0 or 1, or target 1). Given in both orders, so that the answer cannot
  // come from the order of the candidates.
  const std::vector<CandidateTrack> dearer_first = {
      {0, 1, 0, 0.2}, {2, 3, 1, 0.3}, {0, 2, 0, 0.1}, {1, 3, 1, 0.1}, {0, 1, 1, 0.05}};
  const std::vector<CandidateTrack> cheaper_first = {
      {0, 2, 0, 0.1}, {1, 3, 1, 0.1}, {0, 1, 0, 0.2}, {2, 3, 1, 0.3}, {0, 1, 1, 0.05}};
  for (const std::vector<CandidateTrack>& tracks : {dearer_first, cheaper_first}) {
    const CandidateSet candidates(4, 2, tracks);
    for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
      const AssignmentResult result = SolveExactly(candidates, objective);
      ExpectSolvedOptimally(result);
      ASSERT_EQ(result.num_tracks, 2);
      for (int id : result.track_ids) EXPECT_EQ(candidates[id].error, 0.1);
      EXPECT_DOUBLE_EQ(result.total_error, 0.2);
    }
  }
}

TEST(ExactAssignerTest, AllConflictingCandidatesGiveTheCheapestSingleTrack) {
  // All share sensor 0: one row holds them all.
  const CandidateSet star(4, 3, {{0, 1, 0, 0.3}, {0, 2, 1, 0.2}, {0, 3, 2, 0.4}});
  // Pairwise conflicting with no common sensor or target: {0, 1}, {1, 2} and
  // {0, 2} form a triangle, which no single row of the program sees.
  const CandidateSet triangle(3, 3, {{0, 1, 0, 0.3}, {1, 2, 1, 0.2}, {0, 2, 2, 0.4}});
  for (const CandidateSet* candidates : {&star, &triangle}) {
    const AssignmentResult result = SolveExactly(*candidates, Objective::kMinError);
    ExpectSolvedOptimally(result);
    EXPECT_EQ(result.track_ids, (std::vector<int>{1}));
    EXPECT_DOUBLE_EQ(result.total_error, 0.2);
    EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 2}));
  }
}

TEST(ExactAssignerTest, AFractionalRelaxationBoundsTheCountByItsFloor) {
  // Five candidates on the sensors of a 5-cycle, candidate i on sensors i
  // and i + 1 (mod 5): the count relaxation's optimum is x = 1/2
  // everywhere, 2.5 tracks, where a packing has at most 2 (two edges that
  // share no sensor); the floor of the bound proves 2. With errors 1..5 the
  // least error of 2 tracks is {0, 2}, 1 + 3; with the last candidate
  // nearly free it is that one and one of the two edges it misses.
  for (const std::vector<double>& errors :
       {std::vector<double>{1, 2, 3, 4, 5}, std::vector<double>{1, 1, 1, 1, 1e-3}}) {
    std::vector<CandidateTrack> tracks;
    for (int i = 0; i < 5; ++i) {
      tracks.push_back({std::min(i, (i + 1) % 5), std::max(i, (i + 1) % 5), i, errors[i]});
    }
    const CandidateSet cycle(5, 5, tracks);
    const AssignmentResult result = SolveExactly(cycle, Objective::kMinError);
    ExpectSolvedOptimally(result);
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(cycle);
    EXPECT_EQ(result.num_tracks, 2);
    EXPECT_EQ(result.track_ids, optimum.track_ids);
    EXPECT_DOUBLE_EQ(result.total_error, optimum.total_error);
  }
}

TEST(ExactAssignerTest, ConflictFreeCandidatesAreAllTaken) {
  // No two candidates share a sensor or a target, so the program has no row
  // at all; every candidate is a track.
  const CandidateSet candidates(6, 3, {{0, 1, 0, 0.5}, {2, 3, 1, 0.25}, {4, 5, 2, 0.0}});
  const AssignmentResult result = SolveExactly(candidates);
  ExpectSolvedOptimally(result);
  EXPECT_EQ(result.track_ids, (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(result.total_error, 0.75);
}

TEST(ExactAssignerTest, ZeroErrorsStillGiveTheMostTracks) {
  // Every error 0: phase 2 has nothing to rank. Ids 1 and 2 (sensors {0, 1},
  // {2, 3}) beat id 0 (sensors {1, 2}), which blocks both.
  const CandidateSet candidates(4, 2, {{1, 2, 0, 0.0}, {0, 1, 1, 0.0}, {2, 3, 0, 0.0}});
  const AssignmentResult result = SolveExactly(candidates);
  ExpectSolvedOptimally(result);
  EXPECT_EQ(result.num_tracks, 2);
  EXPECT_EQ(result.total_error, 0.0);
}

TEST(ExactAssignerTest, EmptyCandidateSetGivesAnEmptyAnswer) {
  const CandidateSet candidates(4, 2, {});
  const AssignmentResult result = SolveExactly(candidates);
  ExpectSolvedOptimally(result);
  EXPECT_TRUE(result.track_ids.empty());
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{0, 1}));
  EXPECT_EQ(*result.stats.figures.Integer("nodes"), 0);
}

TEST(ExactAssignerTest, AWarmStartDoesNotChangeTheOptimum) {
  // The warm start {0} (1 track) is a poor seed; the optimum is {1, 2}.
  const CandidateSet candidates(4, 2, {{1, 2, 0, 0.1}, {0, 1, 1, 0.5}, {2, 3, 0, 0.6}});
  const AssignmentResult result = ExactAssigner().Solve({.candidates = candidates, .initial = {0}});
  ExpectSolvedOptimally(result);
  EXPECT_EQ(result.track_ids, (std::vector<int>{2, 1}));
}

// The size of the greedy packing of paper Table 3, scanning the candidates
// by ascending error: what the assigner seeds CBC with when given no warm
// start, hence a floor on its count even when the time limit stops it.
int CheapestFirstCount(const CandidateSet& candidates) {
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return candidates[x].error < candidates[y].error; });
  std::vector<int> packing;
  for (int id : order) {
    packing.push_back(id);
    if (!IsPacking(candidates, packing, nullptr)) packing.pop_back();
  }
  return static_cast<int>(packing.size());
}

TEST(ExactAssignerTest, TinyTimeLimitStillGivesAConsistentPacking) {
  // 300 targets, 600 sensors, every pair of each target's 6 nearest sensors:
  // 4,500 candidates, far more than CBC settles in a millisecond; and a small
  // instance it may well settle. Whichever way each race goes, the answer is
  // a packing no smaller than the greedy seed, and the status, message and
  // proven_optimal agree; a proven answer is the optimum.
  const CandidateSet large = testing::NearestSensorCandidates(300, 6, /*seed=*/3);
  const CandidateSet small = testing::RandomCandidates(8, 4, 0.3, /*seed=*/5);
  for (const CandidateSet* candidates : {&large, &small}) {
    const AssignmentResult result =
        ExactAssigner().Solve({.candidates = *candidates, .time_limit_seconds = 1e-3});
    ExpectPacking(*candidates, result);
    EXPECT_GE(result.num_tracks, CheapestFirstCount(*candidates));
    ASSERT_TRUE(result.stats.proven_optimal.has_value());
    EXPECT_TRUE(result.stats.figures.Integer("nodes").has_value());
    if (*result.stats.proven_optimal) {
      EXPECT_EQ(result.status, SolveStatus::kSolved);
      EXPECT_TRUE(result.message.empty());
    } else {
      EXPECT_EQ(result.status, SolveStatus::kTimeLimitReached);
      EXPECT_NE(result.message.find("time limit reached"), std::string::npos);
    }
    if (candidates == &small && *result.stats.proven_optimal) {
      const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(small);
      EXPECT_EQ(result.num_tracks, optimum.num_tracks);
      EXPECT_NEAR(result.total_error, optimum.total_error, 1e-9 * optimum.total_error);
    }
  }
}

TEST(ExactAssignerTest, PrintsNothing) {
  // The command line writes JSON on stdout: CBC must not add a line, neither
  // when it proves the optimum nor when the time limit stops it.
  const CandidateSet small = testing::RandomCandidates(9, 4, 0.6, /*seed=*/11);
  const CandidateSet large = testing::NearestSensorCandidates(200, 6, /*seed=*/2);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const AssignmentResult proven = SolveExactly(small, Objective::kMinError);
  const AssignmentResult limited =
      ExactAssigner().Solve({.candidates = large, .time_limit_seconds = 1e-3});
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  EXPECT_GT(proven.num_tracks, 0);
  EXPECT_GT(limited.num_tracks, 0);
}

TEST(ExactAssignerTest, MatchesBruteForceOnScatteredCameras) {
  // The certified-assignment family at brute-force size: 5 targets, 8-10
  // cameras, a delta_0 loose enough for a few dozen candidates and some
  // conflicts, with and without blocked views.
  int instances = 0, fixed = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (double blocked : {0.0, 0.3}) {
      const CandidateSet candidates =
          testing::ScatteredCameraCandidates({.num_targets = 5,
                                              .num_cameras = 8 + static_cast<int>(seed % 3),
                                              .threshold = 0.3,
                                              .blocked_fraction = blocked},
                                             seed);
      const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
      for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << ", blocked " << blocked << ", "
                                          << ObjectiveName(objective));
        const AssignmentResult result = SolveExactly(candidates, objective);
        ExpectSolvedOptimally(result);
        ExpectPacking(candidates, result);
        EXPECT_EQ(result.num_tracks, optimum.num_tracks);
        EXPECT_NEAR(result.total_error, optimum.total_error, 1e-9 * optimum.total_error);
        fixed += *result.stats.figures.Integer("error_program_candidates") < candidates.size();
      }
      ++instances;
    }
  }
  EXPECT_EQ(instances, 40);
  // Reduced-cost fixing left candidates out of every one of these 80 error
  // programs, and the optima above are brute force's all the same.
  EXPECT_EQ(fixed, 80);
}

TEST(ExactAssignerTest, FixingLeavesADenseProgramAFewHundredCandidates) {
  // The dense instance of docs/PERFORMANCE.md: 80 targets, 160 cameras,
  // 293,535 candidates, where the `cbc` program takes minutes. Every camera
  // is needed for 80 tracks, which the Lagrangian seed reaches, so phase 1
  // is skipped; its prices leave phase 2 a program of a few hundred
  // candidates. The optimum lies between the certificate's bound and the
  // Lagrangian answer.
  const CandidateSet candidates = testing::ScatteredCameraCandidates(
      {.num_targets = 80, .num_cameras = 160, .threshold = 0.21}, /*seed=*/9);
  ASSERT_EQ(candidates.size(), 293'535);
  const AssignmentResult lagrangian =
      LagrangianAssigner().Solve({.candidates = candidates, .objective = Objective::kMinError});
  const AssignmentResult result = SolveExactly(candidates, Objective::kMinError);
  ExpectSolvedOptimally(result);
  EXPECT_EQ(result.num_tracks, 80);
  EXPECT_EQ(*result.stats.figures.Integer("count_program_candidates"), 0);
  EXPECT_LT(*result.stats.figures.Integer("error_program_candidates"), candidates.size() / 100);
  ASSERT_TRUE(lagrangian.stats.lower_bound.has_value());
  EXPECT_GE(result.total_error, *lagrangian.stats.lower_bound);
  EXPECT_LE(result.total_error, lagrangian.total_error);
}

// 200 targets and 600 cameras of the certified-assignment family, delta_0 =
// 0.008: 77,140 candidates, whose LP relaxation alone takes CBC about a
// second and whose proof takes it ten or more.
CandidateSet HardScatteredInstance() {
  return testing::ScatteredCameraCandidates(
      {.num_targets = 200, .num_cameras = 600, .threshold = 0.008}, /*seed=*/7);
}

TEST(ExactAssignerTest, TheTimeLimitHolds) {
  // A user-set time limit is a contract, so it is asserted, unlike speed.
  // The margin is generous, 2 s over a 1 s limit: what the limit can
  // legitimately overrun by is CBC finishing a step under way that is no
  // simplex iteration (the LP solver's presolve, a preprocessing pass, a cut
  // generator; the LP solves stop at the deadline) plus copying out the
  // answer, each well under a second here, more when the tests run side by
  // side on two cores; a broken limit overruns by the whole search, ten
  // seconds or more.
  const CandidateSet candidates = HardScatteredInstance();
  const AssignmentResult result =
      ExactAssigner().Solve({.candidates = candidates, .time_limit_seconds = 1.0});
  ExpectPacking(candidates, result);
  EXPECT_LE(result.seconds, 3.0);
  if (result.status == SolveStatus::kTimeLimitReached) {
    EXPECT_FALSE(*result.stats.proven_optimal);
  }
}

TEST(ExactAssignerTest, AStoppedSearchKeepsTheBestCheapAnswer) {
  // Stopped early, the answer is never worse than the seed it was given: the
  // 2-local packing (and the greedy one): no fewer tracks, and at equal count
  // no more total error. Several limits, so that the stop falls before CBC
  // starts, in its LP relaxation and in its preprocessing or search.
  const CandidateSet candidates = HardScatteredInstance();
  const AssignmentResult two_local = TwoLocalAssigner().Solve({.candidates = candidates});
  for (double limit : {1e-4, 0.05, 0.5}) {
    SCOPED_TRACE(::testing::Message() << "time limit " << limit << " s");
    const AssignmentResult result =
        ExactAssigner().Solve({.candidates = candidates, .time_limit_seconds = limit});
    ExpectPacking(candidates, result);
    EXPECT_GE(result.num_tracks, CheapestFirstCount(candidates));
    EXPECT_GE(result.num_tracks, two_local.num_tracks);
    if (result.num_tracks == two_local.num_tracks) {
      EXPECT_LE(result.total_error, two_local.total_error);
    }
  }
}

TEST(ExactAssignerTest, AStoppedSearchClaimsNoProofItDidNotMake) {
  // Every LP solve stops at the deadline, and one cut short may make CBC
  // prune a node it should not, so such a search proves nothing. Stopped
  // anywhere in either phase (limits at fractions of the time the proof
  // takes), an answer claimed optimal is the optimum, and one whose count is
  // claimed optimal has the optimum's count.
  const CandidateSet candidates = testing::ScatteredCameraCandidates(
      {.num_targets = 100, .num_cameras = 200, .threshold = 0.02}, /*seed=*/3);
  const AssignmentResult optimum = SolveExactly(candidates, Objective::kMinError);
  ExpectSolvedOptimally(optimum);
  for (double fraction : {0.6, 0.9}) {
    const double limit = fraction * optimum.seconds;
    SCOPED_TRACE(::testing::Message() << "time limit " << limit << " s");
    const AssignmentResult result = ExactAssigner().Solve(
        {.candidates = candidates, .objective = Objective::kMinError, .time_limit_seconds = limit});
    ExpectPacking(candidates, result);
    ASSERT_TRUE(result.stats.proven_optimal.has_value());
    if (*result.stats.proven_optimal) {
      EXPECT_EQ(result.num_tracks, optimum.num_tracks);
      EXPECT_NEAR(result.total_error, optimum.total_error, 1e-9 * optimum.total_error);
    } else if (result.message.find("the track count is proven optimal") != std::string::npos) {
      EXPECT_EQ(result.num_tracks, optimum.num_tracks);
    }
  }
}

TEST(ExactAssignerTest, TheAnswerProvesAtLeastWhatItsSeedProved) {
  // 100 targets of the nearest family. Whether the search ends or the limit
  // stops it, the answer's certificate is the Lagrangian seed's prices, so
  // its bounds are at least as tight as the Lagrangian assigner's own. The
  // generic certificate that --bound would make otherwise (PriceAscent's
  // steps from y = 0, with whatever time is left) proves less here.
  const CandidateSet candidates = testing::NearestSensorCandidates(100, 20, /*seed=*/1);
  const AssignmentResult lagrangian = LagrangianAssigner().Solve(
      {.candidates = candidates, .objective = Objective::kMinError, .bound = true});
  const AssignmentResult result = ExactAssigner().Solve({.candidates = candidates,
                                                         .objective = Objective::kMinError,
                                                         .time_limit_seconds = 3.0,
                                                         .bound = true});
  ExpectPacking(candidates, result);
  ASSERT_EQ(result.num_tracks, lagrangian.num_tracks);  // every target
  ASSERT_TRUE(result.stats.lower_bound && lagrangian.stats.lower_bound);
  ASSERT_TRUE(result.stats.gap && lagrangian.stats.gap);
  EXPECT_GE(*result.stats.lower_bound, *lagrangian.stats.lower_bound * (1 - 1e-12));
  EXPECT_LE(*result.stats.gap, *lagrangian.stats.gap + 1e-12);
  EXPECT_LT(*result.stats.gap, 0.01);
}

TEST(ExactAssignerTest, AStoppedSearchKeepsAGoodWarmStart) {
  // A warm start better than anything cheap (here the optimum of a small
  // instance, as an earlier run would give) survives a stop at once.
  const CandidateSet candidates = testing::RandomCandidates(12, 6, 0.08, /*seed=*/4);
  const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
  const AssignmentResult result = ExactAssigner().Solve(
      {.candidates = candidates, .initial = optimum.track_ids, .time_limit_seconds = 1e-6});
  ExpectPacking(candidates, result);
  EXPECT_EQ(result.num_tracks, optimum.num_tracks);
  EXPECT_NEAR(result.total_error, optimum.total_error, 1e-9 * optimum.total_error);
}

}  // namespace
}  // namespace foa::plugins
