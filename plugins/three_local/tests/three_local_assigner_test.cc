#include "foa/plugins/three_local/three_local_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/plugins/two_local/two_local_assigner.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/brute_force.h"
#include "foa/testing/random_instances.h"

namespace foa::plugins {
namespace {

// Runs 3-local and checks the result's figures; returns it.
AssignmentResult Solve(const CandidateSet& candidates, int swap_size = 3,
                       std::vector<int> initial = {}, Objective objective = Objective::kMaxTracks) {
  const AssignmentProblem problem{
      .candidates = candidates, .objective = objective, .initial = std::move(initial)};
  AssignmentResult result = ThreeLocalAssigner({.swap_size = swap_size}).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kSolved) << result.message;
  testing::ExpectConsistentResult(problem, result);
  EXPECT_TRUE(result.stats.figures.Integer("improving_swaps").has_value());
  EXPECT_TRUE(result.stats.figures.Integer("passes").has_value());
  return result;
}

// A count-raising swap of `packing` found by exhaustive search: `out` (ids
// of packed tracks, possibly none) can be replaced by `in`, one more.
struct Swap {
  std::vector<int> out;
  std::vector<int> in;
};

// The first q-out-(q+1)-in swap with q + 1 <= max_in: every set of q packed
// tracks, every q + 1 pairwise disjoint candidates that conflict with
// nothing else packed. Exponential: tiny instances only.
std::optional<Swap> FindSwapByBruteForce(const CandidateSet& candidates,
                                         const std::vector<int>& packing, int max_in) {
  const int size = static_cast<int>(packing.size());
  std::optional<Swap> found;
  std::vector<int> out;
  // For the chosen `out`: candidates clear of the rest of the packing, then
  // q + 1 pairwise disjoint ones among them.
  auto try_out = [&]() {
    std::vector<int> kept;
    for (int id : packing) {
      if (std::find(out.begin(), out.end(), id) == out.end()) kept.push_back(id);
    }
    std::vector<int> clear;
    for (int id = 0; id < candidates.size(); ++id) {
      bool ok = std::find(kept.begin(), kept.end(), id) == kept.end();
      for (int k : kept) ok = ok && !candidates[k].ConflictsWith(candidates[id]);
      if (ok) clear.push_back(id);
    }
    const std::size_t wanted = out.size() + 1;
    std::vector<int> in;
    std::function<bool(std::size_t)> pick = [&](std::size_t from) {
      if (in.size() == wanted) return true;
      for (std::size_t i = from; i < clear.size(); ++i) {
        bool ok = true;
        for (int id : in) ok = ok && !candidates[id].ConflictsWith(candidates[clear[i]]);
        if (!ok) continue;
        in.push_back(clear[i]);
        if (pick(i + 1)) return true;
        in.pop_back();
      }
      return false;
    };
    if (pick(0)) found = Swap{out, in};
    return found.has_value();
  };
  std::function<bool(int)> choose = [&](int from) {
    if (try_out()) return true;
    if (static_cast<int>(out.size()) + 1 == max_in) return false;
    for (int p = from; p < size; ++p) {
      out.push_back(packing[p]);
      if (choose(p + 1)) return true;
      out.pop_back();
    }
    return false;
  };
  choose(0);
  return found;
}

// A packed track and a candidate of lower error that conflicts with it alone
// (or with nothing): an error-lowering 1-out-1-in swap, by exhaustive search.
std::optional<Swap> FindErrorSwapByBruteForce(const CandidateSet& candidates,
                                              const std::vector<int>& packing) {
  for (int out : packing) {
    for (int id = 0; id < candidates.size(); ++id) {
      if (candidates[id].error >= candidates[out].error) continue;
      bool clear = true;
      for (int kept : packing) {
        clear = clear &&
                (kept == out || (kept != id && !candidates[kept].ConflictsWith(candidates[id])));
      }
      if (clear) return Swap{{out}, {id}};
    }
  }
  return std::nullopt;
}

std::string Describe(const std::optional<Swap>& swap) {
  if (!swap) return "none";
  std::string text = "out";
  for (int id : swap->out) text += " " + std::to_string(id);
  text += ", in";
  for (int id : swap->in) text += " " + std::to_string(id);
  return text;
}

// The instance behind 2-local's ratio 2 (two_local_assigner_test.cc): packed
// a1, a2; p1 meets only a1, p2 only a2, s1 and s2 meet both:
//   id 0  a1 = (0, 1, t0) 0.1     id 2  p1 = (0, 4, t2) 0.5
//   id 1  a2 = (2, 3, t1) 0.2     id 3  s1 = (1, 2, t3) 0.6
//                                 id 4  s2 = (3, 5, t0) 0.7
//                                 id 5  p2 = (6, 7, t1) 0.8
std::vector<CandidateTrack> HalfOfTheOptimumTracks() {
  return {{0, 1, 0, 0.1}, {2, 3, 1, 0.2}, {0, 4, 2, 0.5},
          {1, 2, 3, 0.6}, {3, 5, 0, 0.7}, {6, 7, 1, 0.8}};
}

TEST(ThreeLocalAssignerTest, TwoOutThreeInFreesWhatTwoLocalCannot) {
  // Without p2, the optimum is p1, s1, s2: 3. Greedy packs a1, a2; a1's
  // bucket holds p1 alone and a2's nothing, so 2-local stays at 2. a1 and
  // a2 are bridged by s1 and s2: out a1, a2; in s1 (the least-error
  // bridging candidate) and the disjoint pair s2, p1.
  std::vector<CandidateTrack> tracks = HalfOfTheOptimumTracks();
  tracks.pop_back();
  const CandidateSet candidates(8, 4, tracks);
  const AssignmentResult two_local = TwoLocalAssigner().Solve({.candidates = candidates});
  EXPECT_EQ(two_local.track_ids, (std::vector<int>{0, 1}));
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{4, 2, 3}));  // t0, t2, t3
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 3);
}

TEST(ThreeLocalAssignerTest, ReachesTheOptimumWhereTwoLocalHasHalf) {
  // With p2: the 2-out-3-in swap above, then the next pass's maximal fill
  // adds p2: all 4 of the optimum, where 2-local stops at 2.
  const CandidateSet candidates(8, 4, HalfOfTheOptimumTracks());
  EXPECT_EQ(TwoLocalAssigner().Solve({.candidates = candidates}).num_tracks, 2);
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.track_ids, (std::vector<int>{4, 5, 2, 3}));  // t0, t1, t2, t3
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_FALSE(FindSwapByBruteForce(candidates, result.track_ids, 4).has_value());
}

// Packed a1, a2, a3 (least errors); w meets all three, x_i meets a_i alone;
// w, x1, x2, x3 are disjoint:
//   id 0  a1 = (0, 1, t0) 0.1     id 3  w  = (0, 2, t2) 0.5
//   id 1  a2 = (2, 3, t1) 0.2     id 4  x1 = (1, 6, t3) 0.6
//   id 2  a3 = (4, 5, t2) 0.3     id 5  x2 = (3, 7, t4) 0.7
//                                 id 6  x3 = (4, 8, t5) 0.8
CandidateSet ThreeOutFourInInstance() {
  return CandidateSet(9, 6,
                      {{0, 1, 0, 0.1},
                       {2, 3, 1, 0.2},
                       {4, 5, 2, 0.3},
                       {0, 2, 2, 0.5},
                       {1, 6, 3, 0.6},
                       {3, 7, 4, 0.7},
                       {4, 8, 5, 0.8}});
}

TEST(ThreeLocalAssignerTest, SwapSizeFourFindsAThreeOutFourInSwap) {
  // Each bucket B1[a_i] holds x_i alone and no pair of a's is bridged, so
  // no swap of up to 3 in exists: swap size 3 stays at 3. Swap size 4
  // takes a1, a2, a3 out for w, x1, x2, x3.
  const CandidateSet candidates = ThreeOutFourInInstance();
  const AssignmentResult three = Solve(candidates, 3);
  EXPECT_EQ(three.track_ids, (std::vector<int>{0, 1, 2}));
  EXPECT_FALSE(FindSwapByBruteForce(candidates, three.track_ids, 3).has_value());
  EXPECT_TRUE(FindSwapByBruteForce(candidates, three.track_ids, 4).has_value());
  const AssignmentResult four = Solve(candidates, 4);
  EXPECT_EQ(four.track_ids, (std::vector<int>{3, 4, 5, 6}));  // t2, t3, t4, t5
  EXPECT_EQ(four.stats.figures.Integer("improving_swaps"), 1);
  EXPECT_EQ(testing::SolveByBruteForce(candidates).num_tracks, 4);
}

// The small seeded instances of the random tests: RandomCandidates and
// ScatteredCameraCandidates, alternating.
CandidateSet SmallInstance(std::uint64_t seed) {
  if (seed % 2 == 0) {
    const int num_sensors = 6 + static_cast<int>(seed / 2 % 5);  // 6..10
    const int num_targets = 3 + static_cast<int>(seed / 2 % 3);  // 3..5
    const double density = 0.1 + 0.05 * static_cast<double>(seed / 2 % 5);
    return testing::RandomCandidates(num_sensors, num_targets, density, seed);
  }
  return testing::ScatteredCameraCandidates({.num_targets = 3 + static_cast<int>(seed / 2 % 3),
                                             .num_cameras = 6 + static_cast<int>(seed / 2 % 4),
                                             .threshold = 0.1,
                                             .blocked_fraction = 0.3},
                                            seed);
}

TEST(ThreeLocalAssignerTest, RandomInstancesAreLocallyOptimalAndWithinTheRatio) {
  for (int swap_size : {3, 4}) {
    const double ratio = *ThreeLocalAssigner({.swap_size = swap_size}).traits().max_tracks_ratio;
    double worst = 1.0;
    double worst_two_local = 1.0;
    long long swaps = 0;
    int above_two_local = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      SCOPED_TRACE("swap size " + std::to_string(swap_size) + ", seed " + std::to_string(seed));
      const CandidateSet candidates = SmallInstance(seed);
      const int optimum = testing::SolveByBruteForce(candidates).num_tracks;
      const AssignmentResult result = Solve(candidates, swap_size);
      swaps += *result.stats.figures.Integer("improving_swaps");
      const std::optional<Swap> swap =
          FindSwapByBruteForce(candidates, result.track_ids, swap_size);
      ASSERT_FALSE(swap.has_value()) << Describe(swap);
      const std::optional<Swap> error_swap =
          FindErrorSwapByBruteForce(candidates, result.track_ids);
      ASSERT_FALSE(error_swap.has_value()) << Describe(error_swap);
      ASSERT_LE(optimum, ratio * result.num_tracks);
      // From the same start (greedy's packing) 3-local makes 2-local's swaps
      // first, then more: never fewer tracks.
      const std::vector<int> greedy = GreedyAssigner().Solve({.candidates = candidates}).track_ids;
      const int two_local =
          TwoLocalAssigner().Solve({.candidates = candidates, .initial = greedy}).num_tracks;
      const int three_local = Solve(candidates, swap_size, greedy).num_tracks;
      ASSERT_GE(three_local, two_local);
      above_two_local += three_local > two_local;
      if (result.num_tracks > 0) {
        worst = std::max(worst, static_cast<double>(optimum) / result.num_tracks);
      }
      if (two_local > 0) {
        worst_two_local = std::max(worst_two_local, static_cast<double>(optimum) / two_local);
      }
    }
    EXPECT_GT(swaps, 0) << "no instance exercised a swap";
    std::cout << "swap size " << swap_size << ": worst OPT / 3-local " << worst << " (ratio "
              << ratio << "), worst OPT / 2-local " << worst_two_local << ", above 2-local on "
              << above_two_local << " of 300, " << swaps << " swaps\n";
    ::testing::Test::RecordProperty("worst_ratio_swap_size_" + std::to_string(swap_size),
                                    std::to_string(worst));
  }
}

// The most tracks with the MOST total error: the brute force on errors
// mirrored to 1 - error (errors of RandomCandidates are in [0, 1)).
std::vector<int> WorstMaximumPacking(const CandidateSet& candidates) {
  std::vector<CandidateTrack> mirrored(candidates.tracks().begin(), candidates.tracks().end());
  for (CandidateTrack& track : mirrored) track.error = 1.0 - track.error;
  const CandidateSet flipped(candidates.num_sensors(), candidates.num_targets(), mirrored);
  std::vector<int> ids;
  for (int id : testing::SolveByBruteForce(flipped).track_ids) {
    const CandidateTrack& track = flipped[id];
    ids.push_back(candidates.Find(track.sensor_a, track.sensor_b, track.target));
  }
  return ids;
}

TEST(ThreeLocalAssignerTest, MinErrorLowersTheErrorOfAMaximumPacking) {
  // From a maximum packing of the most error, the count search can swap
  // nothing, so what follows is the error search alone: same count, no
  // more error, no error-lowering 1-out-1-in swap left.
  int lowered = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CandidateSet candidates = testing::RandomCandidates(9, 5, 0.25, seed);
    const std::vector<int> worst = WorstMaximumPacking(candidates);
    double worst_error = 0.0;
    for (int id : worst) worst_error += candidates[id].error;
    const AssignmentResult result = Solve(candidates, 3, worst, Objective::kMinError);
    EXPECT_EQ(result.num_tracks, static_cast<int>(worst.size()));
    EXPECT_LE(result.total_error, worst_error + testing::ErrorSlack(worst_error));
    lowered += result.total_error < worst_error;
    const std::optional<Swap> error_swap = FindErrorSwapByBruteForce(candidates, result.track_ids);
    ASSERT_FALSE(error_swap.has_value()) << Describe(error_swap);
  }
  EXPECT_GT(lowered, 0) << "no instance exercised an error swap";
}

TEST(ThreeLocalAssignerTest, MovesATargetToACheaperPair) {
  // Warm start (0, 1, t0) 0.9; (0, 2, t0) 0.4 conflicts with it alone.
  const CandidateSet candidates(3, 1, {{0, 1, 0, 0.9}, {0, 2, 0, 0.4}});
  const AssignmentResult result = Solve(candidates, 3, {0}, Objective::kMinError);
  EXPECT_EQ(result.track_ids, (std::vector<int>{1}));
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 1);
}

TEST(ThreeLocalAssignerTest, BothObjectivesGiveTheSameAnswer) {
  // The error search is kMaxTracks's tie-break and kMinError's second key.
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CandidateSet candidates = SmallInstance(seed);
    EXPECT_EQ(Solve(candidates).track_ids,
              Solve(candidates, 3, {}, Objective::kMinError).track_ids);
  }
}

TEST(ThreeLocalAssignerTest, KeepsAnOptimalWarmStart) {
  // The lexicographic optimum admits no swap of either kind.
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const CandidateSet candidates = testing::RandomCandidates(9, 5, 0.25, seed);
    const testing::BruteForceOptimum optimum = testing::SolveByBruteForce(candidates);
    const AssignmentResult result = Solve(candidates, 4, optimum.track_ids);
    EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 0) << "seed " << seed;
    EXPECT_EQ(result.num_tracks, optimum.num_tracks);
    EXPECT_NEAR(result.total_error, optimum.total_error, testing::ErrorSlack(optimum.total_error));
  }
}

TEST(ThreeLocalAssignerTest, IsDeterministic) {
  const CandidateSet candidates = testing::NearestSensorCandidates(300, 8, /*seed=*/2);
  const CandidateSet copy = candidates;
  for (int swap_size : {3, 4}) {
    const AssignmentResult first = Solve(candidates, swap_size);
    const AssignmentResult second = Solve(copy, swap_size);
    EXPECT_EQ(first.track_ids, second.track_ids);
    EXPECT_EQ(first.stats.figures.Integer("improving_swaps"),
              second.stats.figures.Integer("improving_swaps"));
  }
}

TEST(ThreeLocalAssignerTest, LargeInstanceGainsOverTwoLocal) {
  // 2000 targets, 4000 sensors, all pairs of the 8 nearest: 56,000 candidates.
  const CandidateSet candidates = testing::NearestSensorCandidates(2000, 8, /*seed=*/5);
  const AssignmentResult two_local = TwoLocalAssigner().Solve({.candidates = candidates});
  const AssignmentResult three = Solve(candidates, 3);
  const AssignmentResult four = Solve(candidates, 4);
  std::cout << "2-local " << two_local.num_tracks << " tracks, 3-local " << three.num_tracks << " ("
            << *three.stats.figures.Integer("improving_swaps") << " swaps, "
            << *three.stats.figures.Integer("passes") << " passes), swap size 4 " << four.num_tracks
            << "\n";
  EXPECT_GE(three.num_tracks, two_local.num_tracks);
  EXPECT_GE(four.num_tracks, three.num_tracks - three.num_tracks / 100);
}

TEST(ThreeLocalAssignerTest, StopsAtTheTimeLimitWithAMaximalPacking) {
  // The first pass swaps (2-out-3-in); the limit is then past, and p2, now
  // free, is added before returning.
  const CandidateSet candidates(8, 4, HalfOfTheOptimumTracks());
  const AssignmentResult result =
      ThreeLocalAssigner().Solve({.candidates = candidates, .time_limit_seconds = 1e-12});
  EXPECT_EQ(result.status, SolveStatus::kTimeLimitReached);
  EXPECT_FALSE(result.message.empty());
  EXPECT_EQ(result.num_tracks, 4);
  EXPECT_FALSE(FindSwapByBruteForce(candidates, result.track_ids, 1).has_value());
}

TEST(ThreeLocalAssignerTest, EmptyCandidateSet) {
  const CandidateSet candidates(4, 2, {});
  const AssignmentResult result = Solve(candidates);
  EXPECT_EQ(result.num_tracks, 0);
  EXPECT_EQ(result.stats.figures.Integer("improving_swaps"), 0);
}

TEST(ThreeLocalAssignerTest, TraitsStateTheRatioOfTheSwapSize) {
  const AssignerTraits three = ThreeLocalAssigner().traits();
  EXPECT_TRUE(three.supports_max_tracks);
  EXPECT_TRUE(three.supports_min_error);
  EXPECT_FALSE(three.exact);
  EXPECT_DOUBLE_EQ(*three.max_tracks_ratio, 9.0 / 5.0);
  EXPECT_FALSE(three.min_error_ratio.has_value());
  EXPECT_NE(three.summary.find("9/5"), std::string::npos);
  const AssignerTraits four = ThreeLocalAssigner({.swap_size = 4}).traits();
  EXPECT_DOUBLE_EQ(*four.max_tracks_ratio, 5.0 / 3.0);
  EXPECT_NE(four.summary.find("5/3"), std::string::npos);
}

TEST(ThreeLocalAssignerTest, OptionsAcceptThreeAndFourOnly) {
  std::string why;
  EXPECT_TRUE(ThreeLocalAssigner::Options{.swap_size = 3}.IsValid(&why));
  EXPECT_TRUE(ThreeLocalAssigner::Options{.swap_size = 4}.IsValid(&why));
  EXPECT_FALSE(ThreeLocalAssigner::Options{.swap_size = 2}.IsValid(&why));
  EXPECT_EQ(why, "swap-size must be 3 or 4, got 2");
  EXPECT_FALSE(ThreeLocalAssigner::Options{.swap_size = 5}.IsValid(&why));
  EXPECT_THROW(ThreeLocalAssigner({.swap_size = 5}), InvariantError);
}

}  // namespace
}  // namespace foa::plugins
