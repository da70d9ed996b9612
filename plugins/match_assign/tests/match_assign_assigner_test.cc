// match-assign (paper 3.2.1's Match-Assign): the LEMON matching against
// brute force, the maximum total baseline of its pairing, and why it has no
// ratio — maximum matchings tie and differ arbitrarily in error.
#include "foa/plugins/match_assign/match_assign_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "foa/plugins/line/camera_line.h"
#include "foa/testing/assigner_conformance.h"
#include "match_assign/lemon_matching.h"
#include "plugins/geometric_instances.h"

namespace foa::plugins {
namespace {

using testing::CamerasOnLine;
using testing::GeometricInstance;
using testing::Track;
using testing::TracksOf;

// Every perfect matching of n nodes (n even), as mate vectors.
void ForEachPerfectMatching(int n, const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> mate(n, -1);
  std::function<void()> extend = [&]() {
    const auto first = std::find(mate.begin(), mate.end(), -1);
    if (first == mate.end()) {
      visit(mate);
      return;
    }
    const int u = static_cast<int>(first - mate.begin());
    for (int v = u + 1; v < n; ++v) {
      if (mate[v] != -1) continue;
      mate[u] = v;
      mate[v] = u;
      extend();
      mate[u] = mate[v] = -1;
    }
  };
  extend();
}

double WeightOf(const std::vector<int>& mate, const std::vector<double>& weights) {
  const int n = static_cast<int>(mate.size());
  double total = 0.0;
  for (int u = 0; u < n; ++u) {
    if (u < mate[u]) total += weights[u * n + mate[u]];
  }
  return total;
}

TEST(LemonMatchingTest, TheHeaderExample) {
  // {0-3, 1-2}: 6 + 5 = 11 beats {0-1, 2-3}: 1 + 4 and {0-2, 1-3}: 2 + 3.
  const std::vector<double> w = {0, 1, 2, 6, 1, 0, 5, 3, 2, 5, 0, 4, 6, 3, 4, 0};
  EXPECT_EQ(MaxWeightPerfectMatching(4, w), (std::vector<int>{3, 2, 1, 0}));
}

TEST(LemonMatchingTest, MatchesBruteForceOnRandomGraphs) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 2 * (1 + static_cast<int>(seed % 5));  // 2..10 nodes
    std::vector<double> weights(n * n, 0.0);
    for (int u = 0; u < n; ++u) {
      for (int v = u + 1; v < n; ++v) {
        weights[u * n + v] = weights[v * n + u] = 10 * testing::Uniform01(rng) - 3;
      }
    }
    double best = -std::numeric_limits<double>::infinity();
    ForEachPerfectMatching(n, [&](const std::vector<int>& mate) {
      best = std::max(best, WeightOf(mate, weights));
    });
    const std::vector<int> mate = MaxWeightPerfectMatching(n, weights);
    for (int u = 0; u < n; ++u) ASSERT_EQ(mate[mate[u]], u) << "not a matching, seed " << seed;
    EXPECT_NEAR(WeightOf(mate, weights), best, 1e-9) << "seed " << seed;
  }
}

TEST(LemonMatchingTest, RejectsOddCountsAndBadWeights) {
  EXPECT_THROW(MaxWeightPerfectMatching(3, std::vector<double>(9, 1.0)), std::invalid_argument);
  EXPECT_THROW(MaxWeightPerfectMatching(2, std::vector<double>(3, 1.0)), std::invalid_argument);
  EXPECT_THROW(MaxWeightPerfectMatching(2, std::vector<double>{0, 1, 2, 0}), std::invalid_argument);
  EXPECT_TRUE(MaxWeightPerfectMatching(0, {}).empty());
}

// The total baseline of the answer's pairs, and the most any matching of the
// 2k outermost cameras can have: (sum of the k rightmost) - (sum of the k
// leftmost).
TEST(MatchAssignAssignerTest, ItsPairingHasTheLargestTotalBaseline) {
  for (std::uint64_t seed = 0; seed < 25; ++seed) {
    const int n = 2 + static_cast<int>(seed % 4);
    const GeometricInstance instance = testing::RandomLineInstance(2 * n, n, seed);
    const AssignmentResult result = testing::SolveInstance(MatchAssignAssigner(), instance);
    ASSERT_EQ(result.num_tracks, n);
    std::string why;
    const std::optional<CameraLine> line =
        FitCameraLine(instance.scene, instance.beliefs, "test", &why);
    ASSERT_TRUE(line.has_value()) << why;
    double total = 0.0;
    for (int id : result.track_ids) {
      const CandidateTrack& t = instance.candidates[id];
      total += std::abs(line->positions[t.sensor_a] - line->positions[t.sensor_b]);
    }
    std::vector<double> sorted = line->positions;
    std::sort(sorted.begin(), sorted.end());
    double most = 0.0;
    for (int i = 0; i < n; ++i) most += sorted[n + i] - sorted[i];
    EXPECT_NEAR(total, most, 1e-9 * most) << "seed " << seed;
  }
}

// Fig. 3's cameras, at 0, 1, 1 + d, 2, with d = 2^-m so that every sum below
// is exact; targets t1 (depth 2) and t2 (depth 1). The three perfect
// matchings have total baselines
//   (c1 c2)(c3 c4): 1 + (1 - d) = 2 - d,
//   (c1 c3)(c2 c4): (1 + d) + 1  = 2 + d,   crossing: 2 / (1 + d) + 1 / 1
//   (c1 c4)(c2 c3): 2 + d         = 2 + d,  nested:   2 / 2 + 1 / d
// — two maximum matchings, tied exactly, one of bounded error and one of
// error growing like 1 / d (errors by Lemma 4). On a line the crossing and
// the nested matching of any four cameras always tie, so which one
// Match-Assign returns is the matching library's tie-break. The test checks
// that both are maximum by brute force, that match-assign returns one of
// them with its Lemma-4 error, and that the nested one — a legitimate
// Match-Assign answer — has a ratio to the optimum that grows without
// bound. The paper's own example does not show this (docs/paper-notes.md).
TEST(MatchAssignAssignerTest, TiedMaximumMatchingsDifferArbitrarilyInError) {
  double previous = 0.0;
  for (int m : {2, 4, 7, 10}) {
    const double d = std::ldexp(1.0, -m);
    const std::vector<double> x = {0, 1, 1 + d, 2};
    std::vector<double> weights(16);
    for (int u = 0; u < 4; ++u) {
      for (int v = 0; v < 4; ++v) weights[u * 4 + v] = std::abs(x[u] - x[v]);
    }
    int maximum_matchings = 0;
    ForEachPerfectMatching(4, [&](const std::vector<int>& mate) {
      if (WeightOf(mate, weights) == 2 + d) ++maximum_matchings;
    });
    EXPECT_EQ(maximum_matchings, 2);

    const GeometricInstance instance = CamerasOnLine(x, std::vector<double>{2, 1});
    const AssignmentResult result = testing::SolveInstance(MatchAssignAssigner(), instance);
    const std::vector<Track> tracks = TracksOf(instance.candidates, result);
    ASSERT_EQ(tracks.size(), 2u);
    const double crossing = 2 / (1 + d) + 1;
    const double nested = 1 + 1 / d;
    EXPECT_EQ(std::abs(x[tracks[0].sensor_a] - x[tracks[0].sensor_b]) +
                  std::abs(x[tracks[1].sensor_a] - x[tracks[1].sensor_b]),
              2 + d);
    const bool returned_nested = std::abs(result.total_error - nested) <= 1e-12 * nested;
    const bool returned_crossing = std::abs(result.total_error - crossing) <= 1e-12 * crossing;
    EXPECT_TRUE(returned_nested || returned_crossing) << result.total_error;
    const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
    EXPECT_NEAR(exact.total_error, crossing, 1e-9 * crossing);
    const double ratio = nested / exact.total_error;
    EXPECT_GT(ratio, previous);
    previous = ratio;
    std::cout << "Fig. 3, d = 2^-" << m << ": nested maximum matching / OPT = " << ratio
              << "; match-assign returned the " << (returned_nested ? "nested" : "crossing")
              << " one\n";
  }
  EXPECT_GT(previous, 300.0);  // d = 2^-10: 1025 / 2.998 = 341.9
}

TEST(MatchAssignAssignerTest, PassesTheConformanceKit) {
  const MatchAssignAssigner assigner;
  testing::ExpectConformanceOnRandomLines(assigner, 400);
  const AssignerTraits traits = assigner.traits();
  EXPECT_TRUE(traits.supports_min_error);
  EXPECT_FALSE(traits.min_error_ratio.has_value());
  EXPECT_TRUE(traits.needs_scene);
}

}  // namespace
}  // namespace foa::plugins
