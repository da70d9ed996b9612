// line-2approx (Table 1, Theorem 7) and the line pieces every line assigner
// shares: the radix sort, the line fit, SortLine and Lemma 4.
#include "foa/plugins/line/line_two_approx_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "foa/plugins/line/camera_line.h"
#include "foa/plugins/line/line_assignment.h"
#include "foa/testing/assigner_conformance.h"
#include "line/ascending_order.h"
#include "plugins/geometric_instances.h"

namespace foa::plugins {
namespace {

using testing::CamerasOnLine;
using testing::GeometricInstance;
using testing::Line;
using testing::Track;
using testing::TracksOf;

constexpr double kSlack = 1e-9;

// ---------------------------------------------------------------- AscendingOrder

// std::stable_sort by key: the oracle (equal keys keep index order).
std::vector<int> StableOrder(const std::vector<double>& keys) {
  std::vector<int> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&keys](int x, int y) { return keys[x] < keys[y]; });
  return order;
}

TEST(AscendingOrderTest, SmallHandExample) {
  // 3, 1, 2, 1: the two 1s first, in index order, then 2, then 3.
  const std::vector<double> keys = {3.0, 1.0, 2.0, 1.0};
  EXPECT_EQ(AscendingOrder(keys), (std::vector<int>{1, 3, 2, 0}));
  EXPECT_TRUE(AscendingOrder(std::vector<double>{}).empty());
  EXPECT_EQ(AscendingOrder(std::vector<double>{-5.0}), (std::vector<int>{0}));
  // Equal keys: every pass is skipped, the index order stays.
  EXPECT_EQ(AscendingOrder(std::vector<double>{2.0, 2.0, -0.0, 0.0, 2.0}),
            (std::vector<int>{2, 3, 0, 1, 4}));
  EXPECT_EQ(AscendingOrder(std::vector<double>{7.0, 7.0, 7.0}), (std::vector<int>{0, 1, 2}));
}

TEST(AscendingOrderTest, MatchesStableSortOverTheWholeDoubleRange) {
  const double inf = std::numeric_limits<double>::infinity();
  const double special[] = {0.0,  -0.0, std::numeric_limits<double>::denorm_min(), -1e-300, 1e300,
                            -inf, inf,  std::numeric_limits<double>::max(),        1.0,     -1.0};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 1 + static_cast<int>(rng() % 3000);
    std::vector<double> keys(n);
    for (double& key : keys) {
      const double u = testing::Uniform01(rng);
      if (u < 0.2) {
        key = special[rng() % 10];
      } else if (u < 0.4) {
        key = static_cast<double>(rng() % 7);  // many ties
      } else {
        key = std::ldexp(testing::Uniform01(rng) - 0.5, static_cast<int>(rng() % 200) - 100);
      }
    }
    EXPECT_EQ(AscendingOrder(keys), StableOrder(keys)) << "seed " << seed;
  }
}

TEST(AscendingOrderTest, KeysOfOneByteRangeSkipPassesAndStaySorted) {
  // Every key shares its top seven bytes: seven of the eight passes are
  // skipped, and the order must come from the one left.
  std::vector<double> keys;
  for (int i = 0; i < 256; ++i) keys.push_back(1.0 + std::ldexp((i * 37) % 256, -52));
  EXPECT_EQ(AscendingOrder(keys), StableOrder(keys));
}

// ---------------------------------------------------------------- The line fit

TEST(CameraLineTest, FitsATiltedLineAndMeasuresPositionsAndDepths) {
  // Cameras at 0, 1, 3, 7 m along the line through (2, -1) at 30 degrees,
  // listed out of order; targets 1 m left and 5 m right of it.
  const Line line{{2, -1}, kPi / 6};
  const std::vector<double> positions = {3, 0, 7, 1};
  const std::vector<double> depths = {1, -5};
  const GeometricInstance instance = CamerasOnLine(positions, depths, line);
  std::string why;
  const std::optional<CameraLine> fitted =
      FitCameraLine(instance.scene, instance.beliefs, "line-2approx", &why);
  ASSERT_TRUE(fitted.has_value()) << why;
  EXPECT_NEAR(fitted->extent, 7.0, 1e-12);
  // Positions are measured from one extreme camera: either way round, the
  // differences are those given.
  const double sign = fitted->positions[2] > fitted->positions[1] ? 1.0 : -1.0;
  for (int s = 0; s < 4; ++s) {
    EXPECT_NEAR(sign * (fitted->positions[s] - fitted->positions[1]), positions[s], 1e-12);
  }
  EXPECT_NEAR(fitted->depths[0], 1.0, 1e-12);
  EXPECT_NEAR(fitted->depths[1], 5.0, 1e-12);
}

TEST(CameraLineTest, NonCollinearCamerasFailNamingTheFarthestAndByHowMuch) {
  // Cameras at x = 0, 2, 4, 10 on the x-axis, but sensor 2 lifted 0.31 m:
  // the extreme cameras are 0 and 3 (10 m apart), the tolerance 1e-5 m.
  GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 2, 4, 10}, std::vector<double>{3, 4});
  instance.scene.sensors[2].position.y() = 0.31;
  std::string why;
  EXPECT_FALSE(FitCameraLine(instance.scene, instance.beliefs, "line-2approx", &why));
  EXPECT_EQ(why,
            "line-2approx needs collinear cameras: sensor 2 is 0.31 m off the line through "
            "sensors 3 and 0 (tolerance 1e-6 of the extent, 1e-5 m)");

  // The assigner reports it as a precondition failure, with no tracks.
  const AssignmentResult result = LineTwoApproxAssigner().Solve(instance.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message, why);
  EXPECT_EQ(result.num_tracks, 0);
}

TEST(CameraLineTest, AnExtremeCameraOffTheLineIsTheOneBlamed) {
  // Cameras at x = 0, 2, 4 on the x-axis and sensor 3 at (10, 0.5): the
  // extremes are sensors 0 and 3, and through them sensors 1 and 2 look off
  // the line (sensor 2 by 4 * 0.5 / |(10, 0.5)| = 0.1998 m). The line through
  // sensors 0 and 1 holds three cameras, so sensor 3, 0.5 m off it, is the
  // culprit.
  GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 2, 4, 10}, std::vector<double>{3, 4});
  instance.scene.sensors[3].position.y() = 0.5;
  std::string why;
  EXPECT_FALSE(FitCameraLine(instance.scene, instance.beliefs, "line-2approx", &why));
  EXPECT_NE(why.find("sensor 3 is 0.5 m off the line through sensors"), std::string::npos) << why;
}

TEST(CameraLineTest, OffsetsWithinTheToleranceAreAccepted) {
  // 5e-6 m off a 10 m line: half the tolerance.
  GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 2, 4, 10}, std::vector<double>{3, 4});
  instance.scene.sensors[2].position.y() = 5e-6;
  const AssignmentResult result = LineTwoApproxAssigner().Solve(instance.Problem());
  EXPECT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_EQ(result.num_tracks, 2);
}

TEST(CameraLineTest, RangeSensorsFailThePrecondition) {
  GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 2});
  instance.scene.sensors[1].kind = SensorKind::kRange;
  const AssignmentResult result = LineTwoApproxAssigner().Solve(instance.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message, "line-2approx needs bearing sensors: sensor 1 is a range sensor");
}

// ---------------------------------------------------------------- Table 1 and Lemma 4

TEST(LineAssignmentTest, TableOneByHand) {
  // Cameras at 0, 1, 3, 7 (given as 7, 0, 3, 1), targets at depths 1 and 5.
  // Table 1 pairs c1-c3 (0-3, baseline 3) and c2-c4 (1-7, baseline 6);
  // Lemma 4 gives the depth-5 target the 6, the depth-1 target the 3.
  const std::vector<double> positions = {7, 0, 3, 1};
  const std::vector<double> depths = {1, 5};
  const std::vector<SensorTriple> triples = AssignTable1(positions, depths);
  ASSERT_EQ(triples.size(), 2u);
  // Deepest first: target 1 on cameras at 1 (index 3) and 7 (index 0).
  EXPECT_EQ(triples[0].sensor_a, 3);
  EXPECT_EQ(triples[0].sensor_b, 0);
  EXPECT_EQ(triples[0].target, 1);
  EXPECT_EQ(triples[1].sensor_a, 1);
  EXPECT_EQ(triples[1].sensor_b, 2);
  EXPECT_EQ(triples[1].target, 0);
}

TEST(LineAssignmentTest, SortLineChoosesTheShallowestTargetsAndOutermostCameras) {
  // 7 cameras (odd) and 5 targets, one of them on the line: k = 3 tracks,
  // the three shallowest of the four off the line, on the 3 leftmost and
  // 3 rightmost cameras; the middle camera (x = 3) idles.
  const std::vector<double> positions = {6, 0, 5, 3, 1, 4, 2};
  const std::vector<double> depths = {4, 0, 1, 9, 2};
  const SortedLine line = SortLine(positions, depths);
  EXPECT_EQ(line.targets, (std::vector<int>{0, 4, 2}));  // depths 4, 2, 1: deepest first
  EXPECT_EQ(line.depths, (std::vector<double>{4, 2, 1}));
  EXPECT_EQ(line.cameras, (std::vector<int>{1, 4, 6, 5, 2, 0}));  // x = 0, 1, 2, 4, 5, 6
  EXPECT_EQ(line.positions, (std::vector<double>{0, 1, 2, 4, 5, 6}));
}

TEST(LineAssignmentTest, RadixCoreMatchesAComparisonSortReference) {
  // Table 1 written directly with std::sort, on 20,000 random cameras and
  // 10,000 random depths (no ties): the same triples in the same order.
  std::mt19937_64 rng(11);
  const int k = 10000;
  std::vector<double> positions(2 * k);
  std::vector<double> depths(k);
  for (double& x : positions) x = 1000 * testing::Uniform01(rng) - 500;
  for (double& z : depths) z = 1 + 99 * testing::Uniform01(rng);

  std::vector<int> cameras(2 * k);
  std::iota(cameras.begin(), cameras.end(), 0);
  std::sort(cameras.begin(), cameras.end(),
            [&](int x, int y) { return positions[x] < positions[y]; });
  std::vector<int> targets(k);
  std::iota(targets.begin(), targets.end(), 0);
  std::sort(targets.begin(), targets.end(), [&](int x, int y) { return depths[x] > depths[y]; });
  std::vector<int> pairs(k);
  std::iota(pairs.begin(), pairs.end(), 0);
  auto baseline = [&](int i) { return positions[cameras[k + i]] - positions[cameras[i]]; };
  std::sort(pairs.begin(), pairs.end(), [&](int x, int y) { return baseline(x) > baseline(y); });

  const std::vector<SensorTriple> triples = AssignTable1(positions, depths);
  ASSERT_EQ(static_cast<int>(triples.size()), k);
  for (int j = 0; j < k; ++j) {
    ASSERT_EQ(triples[j].sensor_a, cameras[pairs[j]]) << j;
    ASSERT_EQ(triples[j].sensor_b, cameras[k + pairs[j]]) << j;
    ASSERT_EQ(triples[j].target, targets[j]) << j;
  }
}

// ---------------------------------------------------------------- line-2approx

TEST(LineTwoApproxAssignerTest, TracksOfTheHandExampleOnATiltedLine) {
  // The hand example on the line through (-3, 4) at 120 degrees, the
  // targets on either side: errors 1/3 (depth 1, baseline 3) and 5/6.
  const GeometricInstance instance = CamerasOnLine(
      std::vector<double>{7, 0, 3, 1}, std::vector<double>{1, -5}, Line{{-3, 4}, 2 * kPi / 3});
  const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  const std::vector<Track> tracks = TracksOf(instance.candidates, result);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].sensor_a, 1);  // target 0: cameras at 0 and 3
  EXPECT_EQ(tracks[0].sensor_b, 2);
  EXPECT_NEAR(tracks[0].error, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(tracks[1].sensor_a, 0);  // target 1: cameras at 7 and 1
  EXPECT_EQ(tracks[1].sensor_b, 3);
  EXPECT_NEAR(tracks[1].error, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(result.total_error, 7.0 / 6.0, 1e-12);
}

TEST(LineTwoApproxAssignerTest, WithinTwoOfTheLeastSumAndOfTheLeastMaximum) {
  // Theorem 7: both ratios at most 2, on 2n cameras and n targets, n = 2..4.
  double worst_sum = 1.0;
  double worst_max = 1.0;
  for (std::uint64_t seed = 0; seed < 45; ++seed) {
    const int n = 2 + static_cast<int>(seed % 3);
    const GeometricInstance instance = testing::RandomLineInstance(2 * n, n, seed);
    const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
    ASSERT_EQ(result.num_tracks, n) << "seed " << seed;
    const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
    ASSERT_EQ(exact.num_tracks, n);
    const double min_max = testing::MinMaxErrorByBruteForce(instance.candidates);
    EXPECT_LE(result.total_error, 2 * exact.total_error * (1 + kSlack)) << "seed " << seed;
    EXPECT_LE(result.max_error, 2 * min_max * (1 + kSlack)) << "seed " << seed;
    // And never better than the optimum: the oracles are right too.
    EXPECT_GE(result.total_error, exact.total_error * (1 - 1e-6)) << "seed " << seed;
    EXPECT_GE(result.max_error, min_max * (1 - kSlack)) << "seed " << seed;
    worst_sum = std::max(worst_sum, result.total_error / exact.total_error);
    worst_max = std::max(worst_max, result.max_error / min_max);
  }
  std::cout << "line-2approx over 45 instances: worst sum ratio " << worst_sum
            << ", worst max ratio " << worst_max << "\n";
}

TEST(LineTwoApproxAssignerTest, OtherCountsKeepTheFactorTwo) {
  // Spare cameras (8 for 2 targets), odd counts (9 for 3), and more targets
  // than pairs (6 cameras for 5 targets: 3 tracked, the shallowest).
  struct Case {
    int cameras;
    int targets;
  };
  for (const Case& c : {Case{8, 2}, Case{9, 3}, Case{7, 2}, Case{6, 5}}) {
    for (std::uint64_t seed = 100; seed < 106; ++seed) {
      const GeometricInstance instance = testing::RandomLineInstance(c.cameras, c.targets, seed);
      const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
      ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
      const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
      const int k = std::min(c.targets, c.cameras / 2);
      EXPECT_EQ(result.num_tracks, k);
      EXPECT_EQ(exact.num_tracks, k);
      EXPECT_LE(result.total_error, 2 * exact.total_error * (1 + kSlack))
          << c.cameras << " cameras, " << c.targets << " targets, seed " << seed;
      // The untracked targets are the deepest.
      std::string why;
      const std::optional<CameraLine> line =
          FitCameraLine(instance.scene, instance.beliefs, "line-2approx", &why);
      ASSERT_TRUE(line.has_value()) << why;
      double deepest_tracked = 0.0;
      for (int id : result.track_ids) {
        deepest_tracked = std::max(deepest_tracked, line->depths[instance.candidates[id].target]);
      }
      for (int t : result.untracked_targets) EXPECT_GE(line->depths[t], deepest_tracked);
    }
  }
}

// Fig. 4: 2n cameras, n/2 at each of x = 0, 1 - e, 1 + e, 2 (the paper's
// "n/4" would be n cameras for n targets; see docs/paper-notes.md); one
// target at depth Z, n - 1 at depth e. Table 1 pairs every camera at 0 with
// one at 1 + e and every one at 1 - e with one at 2: all baselines 1 + e,
//   ours = (Z + (n - 1) e) / (1 + e).
// Better: (0, 2) for the deep target, (1 - e, 1 + e) for one shallow target
// and 1 + e for the rest,
//   OPT <= Z / 2 + (n - 2) e / (1 + e) + e / (2 e).
// The ratio tends to 2 / (1 + e) as Z grows.
TEST(LineTwoApproxAssignerTest, FigureFourRatioClimbsTowardsTwo) {
  const int n = 4;
  const double e = 1e-3;
  const std::vector<double> positions = {0, 0, 1 - e, 1 - e, 1 + e, 1 + e, 2, 2};
  double previous = 0.0;
  for (double z : {1.0, 10.0, 100.0, 1e3, 1e4}) {
    const std::vector<double> depths = {e, z, e, e};
    const GeometricInstance instance = CamerasOnLine(positions, depths);
    const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
    ASSERT_EQ(result.num_tracks, n);
    EXPECT_NEAR(result.total_error, (z + (n - 1) * e) / (1 + e), 1e-9 * z);
    const double better = z / 2 + (n - 2) * e / (1 + e) + 0.5;
    const double optimum = ::foa::testing::SolveByBruteForce(instance.candidates).total_error;
    EXPECT_LE(optimum, better * (1 + kSlack));
    const double ratio = result.total_error / optimum;
    EXPECT_LE(ratio, 2.0);
    EXPECT_GT(ratio, previous) << "Z = " << z;
    previous = ratio;
    std::cout << "Fig. 4, Z = " << z << ": line-2approx / OPT = " << ratio << "\n";
  }
  EXPECT_GT(previous, 1.99);  // Z = 10^4: 9990.01 / 5000.50 = 1.9978
}

TEST(LineTwoApproxAssignerTest, APrunedTripleLeavesItsTargetUntracked) {
  // The hand example (errors 1/3 and 5/6) with threshold 0.8: the deep
  // target's Table-1 triple (5/6) is pruned, so it goes untracked — although
  // it could be tracked by cameras 0-7 (5/7) with 1-3 (1/2) for the other.
  const std::vector<double> positions = {0, 1, 3, 7};
  const std::vector<double> depths = {1, 5};
  GeometricInstance instance = CamerasOnLine(positions, depths);
  ValidTrackBuilder::Options options;
  options.threshold = 0.8;
  instance.candidates =
      ValidTrackBuilder(options).Build(instance.scene, instance.beliefs, StereoMetric(1));
  const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
  EXPECT_EQ(result.status, SolveStatus::kSolved);
  EXPECT_EQ(TracksOf(instance.candidates, result), (std::vector<Track>{{0, 2, 0, 1.0 / 3.0}}));
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{1}));
  EXPECT_EQ(testing::ExactOptimum(instance.candidates).num_tracks, 2);
}

TEST(LineTwoApproxAssignerTest, TargetsOnTheCamerasLineAreLeftUntracked) {
  // Target 1 is on the line (every pair rates it +inf); the others are
  // tracked on the 4 outermost of 6 cameras.
  const GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 1, 2, 3, 4, 5}, std::vector<double>{2, 0, 1});
  const AssignmentResult result = testing::SolveInstance(LineTwoApproxAssigner(), instance);
  EXPECT_EQ(result.num_tracks, 2);
  EXPECT_EQ(result.untracked_targets, (std::vector<int>{1}));
}

TEST(LineTwoApproxAssignerTest, PassesTheConformanceKit) {
  const LineTwoApproxAssigner assigner;
  for (std::uint64_t seed = 200; seed < 210; ++seed) {
    const int targets = 1 + static_cast<int>(seed % 3);
    const int cameras = 2 * targets + static_cast<int>(seed % 2);
    const GeometricInstance instance = testing::RandomLineInstance(cameras, targets, seed);
    testing::ExpectConformanceForBothObjectives(assigner, instance);
    AssignmentProblem problem = instance.Problem();
    problem.scene = nullptr;
    problem.objective = Objective::kMinError;
    ::foa::testing::ExpectAssignerConformance(assigner, problem);
  }
}

TEST(LineTwoApproxAssignerTest, TraitsDeclareMinErrorWithinTwoAndTheScene) {
  const AssignerTraits traits = LineTwoApproxAssigner().traits();
  EXPECT_TRUE(traits.supports_min_error);
  EXPECT_FALSE(traits.supports_max_tracks);
  EXPECT_FALSE(traits.exact);
  EXPECT_EQ(traits.min_error_ratio, 2.0);
  EXPECT_TRUE(traits.needs_scene);
  EXPECT_NE(traits.summary.find("Table 1"), std::string::npos);
}

}  // namespace
}  // namespace foa::plugins
