// line-greedy (paper 3.2.1's greedy baseline): the greedy rule itself,
// checked against a direct simulation on the candidates, and Fig. 3, where
// it is arbitrarily worse than the optimum.
#include "foa/plugins/line_greedy/line_greedy_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <vector>

#include "foa/plugins/line/camera_line.h"
#include "foa/testing/assigner_conformance.h"
#include "plugins/geometric_instances.h"

namespace foa::plugins {
namespace {

using testing::CamerasOnLine;
using testing::GeometricInstance;
using testing::Track;
using testing::TracksOf;

TEST(NestedPairsTest, PairsTheOutermostFreeCameras) {
  const std::vector<CameraPair> pairs = NestedPairs(3);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].left, 0);
  EXPECT_EQ(pairs[0].right, 5);
  EXPECT_EQ(pairs[1].left, 1);
  EXPECT_EQ(pairs[1].right, 4);
  EXPECT_EQ(pairs[2].left, 2);
  EXPECT_EQ(pairs[2].right, 3);
}

// The rule written out on the scene: targets deepest first, each takes the
// free pair of the longest baseline. Returns the total Z / b of the
// candidates taken.
double GreedyByHand(const GeometricInstance& instance) {
  std::string why;
  const std::optional<CameraLine> line =
      FitCameraLine(instance.scene, instance.beliefs, "test", &why);
  EXPECT_TRUE(line.has_value()) << why;
  std::vector<int> targets(instance.beliefs.size());
  std::iota(targets.begin(), targets.end(), 0);
  std::sort(targets.begin(), targets.end(),
            [&](int x, int y) { return line->depths[x] > line->depths[y]; });
  std::vector<bool> busy(instance.scene.num_sensors(), false);
  double total = 0.0;
  for (int target : targets) {
    int best = -1;
    double longest = -1.0;
    for (int id : instance.candidates.of_target(target)) {
      const CandidateTrack& t = instance.candidates[id];
      if (busy[t.sensor_a] || busy[t.sensor_b]) continue;
      const double baseline = std::abs(line->positions[t.sensor_a] - line->positions[t.sensor_b]);
      if (baseline > longest) {
        longest = baseline;
        best = id;
      }
    }
    if (best < 0) continue;
    busy[instance.candidates[best].sensor_a] = busy[instance.candidates[best].sensor_b] = true;
    total += instance.candidates[best].error;
  }
  return total;
}

TEST(LineGreedyAssignerTest, IsTheGreedyRule) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const int n = 2 + static_cast<int>(seed % 4);
    const GeometricInstance instance = testing::RandomLineInstance(2 * n, n, seed);
    const AssignmentResult result = testing::SolveInstance(LineGreedyAssigner(), instance);
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
    EXPECT_EQ(result.num_tracks, n);
    EXPECT_NEAR(result.total_error, GreedyByHand(instance), 1e-9 * result.total_error)
        << "seed " << seed;
  }
}

// Fig. 3: cameras c1..c4 at 0, 1, 1 + d, 2; t1 at depth 2, t2 at depth 1.
// Greedy gives t1 the widest pair (c1, c4), baseline 2, and t2 what is left,
// (c2, c3), baseline d:
//   greedy = 2 / 2 + 1 / d.
// Crossing the pairs, t1 on (c1, c3) = 1 + d and t2 on (c2, c4) = 1:
//   OPT <= 2 / (1 + d) + 1,
// so greedy / OPT >= (1 + 1 / d) / (2 / (1 + d) + 1), unbounded as d -> 0.
TEST(LineGreedyAssignerTest, FigureThreeIsArbitrarilyBad) {
  double previous = 0.0;
  for (double d : {0.5, 0.1, 0.01, 0.001}) {
    const GeometricInstance instance =
        CamerasOnLine(std::vector<double>{0, 1, 1 + d, 2}, std::vector<double>{2, 1});
    const AssignmentResult result = testing::SolveInstance(LineGreedyAssigner(), instance);
    const std::vector<Track> tracks = TracksOf(instance.candidates, result);
    ASSERT_EQ(tracks.size(), 2u);
    EXPECT_EQ(tracks[0].sensor_a, 0);  // t1 on (c1, c4)
    EXPECT_EQ(tracks[0].sensor_b, 3);
    EXPECT_EQ(tracks[1].sensor_a, 1);  // t2 on (c2, c3)
    EXPECT_EQ(tracks[1].sensor_b, 2);
    EXPECT_NEAR(result.total_error, 1 + 1 / d, 1e-9 / d);
    const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
    EXPECT_LE(exact.total_error, (2 / (1 + d) + 1) * (1 + 1e-9));
    const double ratio = result.total_error / exact.total_error;
    EXPECT_GE(ratio, (1 + 1 / d) / (2 / (1 + d) + 1) * (1 - 1e-9));
    EXPECT_GT(ratio, previous);
    previous = ratio;
    std::cout << "Fig. 3, d = " << d << ": line-greedy / OPT = " << ratio << "\n";
  }
  EXPECT_GT(previous, 300.0);  // d = 0.001: 1001 / 2.998 = 333.9
}

TEST(LineGreedyAssignerTest, SharesTheLinePreconditions) {
  GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 1, 2, 3}, std::vector<double>{1, 2});
  instance.scene.sensors[3].position.y() = 0.5;
  const AssignmentResult result = LineGreedyAssigner().Solve(instance.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message.rfind("line-greedy needs collinear cameras: sensor ", 0), 0u)
      << result.message;
}

TEST(LineGreedyAssignerTest, PassesTheConformanceKit) {
  const LineGreedyAssigner assigner;
  testing::ExpectConformanceOnRandomLines(assigner, 300);
  const AssignerTraits traits = assigner.traits();
  EXPECT_TRUE(traits.supports_min_error);
  EXPECT_FALSE(traits.min_error_ratio.has_value());
  EXPECT_TRUE(traits.needs_scene);
}

}  // namespace
}  // namespace foa::plugins
