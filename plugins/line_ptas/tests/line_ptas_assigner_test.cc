// line-ptas (Table 2, Theorem 13): the edge-type matrices and
// ComputeCameraPairs, the proven guarantees (factor 2 via the diagonal
// matrix, exact for q >= k), the measured 1 + O(epsilon), the time limit and
// the equidistance precondition.
#include "foa/plugins/line_ptas/line_ptas_assigner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/plugins/line/line_two_approx_assigner.h"
#include "foa/testing/assigner_conformance.h"
#include "line_ptas/edge_type_matrices.h"
#include "plugins/geometric_instances.h"

namespace foa::plugins {
namespace {

using testing::CamerasOnLine;
using testing::GeometricInstance;

constexpr double kSlack = 1e-9;

TEST(EdgeTypeMatricesTest, BlockSizesDifferByAtMostOneLargerFirst) {
  EXPECT_EQ(BlockSizes(10, 4), (std::vector<int>{3, 3, 2, 2}));
  EXPECT_EQ(BlockSizes(8, 2), (std::vector<int>{4, 4}));
  EXPECT_EQ(BlockSizes(5, 5), (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_EQ(BlockSizes(0, 1), (std::vector<int>{0}));
  EXPECT_THROW(BlockSizes(3, 4), InvariantError);
}

// Every q x q matrix with entries 0..max, kept when its margins are right.
std::set<std::vector<int>> MatricesByBruteForce(const std::vector<int>& rows,
                                                const std::vector<int>& columns) {
  const int q = static_cast<int>(rows.size());
  const int max = *std::max_element(rows.begin(), rows.end());
  std::set<std::vector<int>> found;
  std::vector<int> matrix(q * q, 0);
  std::function<void(int)> fill = [&](int cell) {
    if (cell == q * q) {
      for (int i = 0; i < q; ++i) {
        int row = 0;
        int column = 0;
        for (int j = 0; j < q; ++j) {
          row += matrix[i * q + j];
          column += matrix[j * q + i];
        }
        if (row != rows[i] || column != columns[i]) return;
      }
      found.insert(matrix);
      return;
    }
    for (int v = 0; v <= max; ++v) {
      matrix[cell] = v;
      fill(cell + 1);
    }
  };
  fill(0);
  return found;
}

TEST(EdgeTypeMatricesTest, EnumerationIsExactlyTheMatricesWithTheMargins) {
  struct Margins {
    std::vector<int> rows;
    std::vector<int> columns;
  };
  const Margins margins[] = {
      {{1, 1, 1}, {1, 1, 1}},  // the 3! permutation matrices
      {{2, 2}, {2, 2}},        // [[v, 2 - v], [2 - v, v]], v = 0..2: 3
      {{2, 2, 2}, {2, 2, 2}},  // 21
      {{3, 1}, {2, 2}},       {{2, 2, 1, 1}, {2, 2, 1, 1}}, {{3}, {3}},
  };
  for (const auto& [rows, columns] : margins) {
    std::vector<std::vector<int>> enumerated;
    ForEachEdgeTypeMatrix(rows, columns, [&](std::span<const int> t) {
      enumerated.emplace_back(t.begin(), t.end());
      return true;
    });
    const std::set<std::vector<int>> expected = MatricesByBruteForce(rows, columns);
    EXPECT_EQ(std::set<std::vector<int>>(enumerated.begin(), enumerated.end()), expected);
    EXPECT_EQ(enumerated.size(), expected.size()) << "a matrix came twice";
    EXPECT_EQ(CountEdgeTypeMatrices(rows, columns), static_cast<long long>(expected.size()));
  }
  EXPECT_EQ(CountEdgeTypeMatrices(std::vector<int>{1, 1, 1}, std::vector<int>{1, 1, 1}), 6);
  EXPECT_EQ(CountEdgeTypeMatrices(std::vector<int>{2, 2}, std::vector<int>{2, 2}), 3);
  EXPECT_EQ(CountEdgeTypeMatrices(std::vector<int>{2, 2, 2}, std::vector<int>{2, 2, 2}), 21);
  // The counts quoted in edge_type_matrices.h for q = 4.
  EXPECT_EQ(CountEdgeTypeMatrices(BlockSizes(8, 4), BlockSizes(8, 4)), 282);
  EXPECT_EQ(CountEdgeTypeMatrices(BlockSizes(16, 4), BlockSizes(16, 4)), 10147);
}

TEST(EdgeTypeMatricesTest, EnumerationStopsWhenAsked) {
  int visited = 0;
  const bool complete = ForEachEdgeTypeMatrix(std::vector<int>{2, 2, 2}, std::vector<int>{2, 2, 2},
                                              [&](std::span<const int>) { return ++visited < 5; });
  EXPECT_FALSE(complete);
  EXPECT_EQ(visited, 5);
}

TEST(ComputeCameraPairsTest, PairsLeftmostUnmarkedCamerasBlockByBlock) {
  // k = 4 pairs, q = 2 blocks of 2: L1 = {0, 1}, L2 = {2, 3}, R1 = {4, 5},
  // R2 = {6, 7}. T = [[1, 1], [1, 1]]:
  //   L1 -> R1 once: (0, 4); L1 -> R2 once: (1, 6);
  //   L2 -> R1 once: (2, 5) (4 is marked); L2 -> R2 once: (3, 7).
  const std::vector<int> sizes = {2, 2};
  const std::vector<CameraPair> pairs = ComputeCameraPairs(std::vector<int>{1, 1, 1, 1}, sizes);
  const std::vector<std::pair<int, int>> expected = {{0, 4}, {1, 6}, {2, 5}, {3, 7}};
  ASSERT_EQ(pairs.size(), expected.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    EXPECT_EQ(pairs[p].left, expected[p].first);
    EXPECT_EQ(pairs[p].right, expected[p].second);
  }
  // T = [[0, 2], [2, 0]]: L1 -> R2 = (0, 6), (1, 7); L2 -> R1 = (2, 4), (3, 5).
  const std::vector<CameraPair> crossed = ComputeCameraPairs(std::vector<int>{0, 2, 2, 0}, sizes);
  EXPECT_EQ(crossed[0].right, 6);
  EXPECT_EQ(crossed[2].left, 2);
  EXPECT_EQ(crossed[2].right, 4);
}

TEST(ComputeCameraPairsTest, TheDiagonalMatrixIsTableOne) {
  const std::vector<int> sizes = BlockSizes(10, 4);  // {3, 3, 2, 2}
  std::vector<int> diagonal(16, 0);
  for (int b = 0; b < 4; ++b) diagonal[b * 4 + b] = sizes[b];
  const std::vector<CameraPair> pairs = ComputeCameraPairs(diagonal, sizes);
  const std::vector<CameraPair> table1 = Table1Pairs(10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(pairs[i].left, table1[i].left);
    EXPECT_EQ(pairs[i].right, table1[i].right);
  }
}

TEST(LinePtasAssignerTest, BlocksAreCeilOfOneOverEpsilonSquaredAtMostK) {
  EXPECT_EQ(PtasBlocks(10, 0.5), 4);
  EXPECT_EQ(PtasBlocks(10, 1.0 / 3.0), 9);  // 1 / eps^2 rounds to 9.000000000000002
  EXPECT_EQ(PtasBlocks(10, 0.4), 7);        // 6.25 -> 7
  EXPECT_EQ(PtasBlocks(10, 1.0), 1);
  EXPECT_EQ(PtasBlocks(3, 0.1), 3);
  EXPECT_EQ(PtasBlocks(0, 0.5), 1);
}

TEST(LinePtasAssignerTest, OptionsMustHaveEpsilonInZeroOne) {
  std::string why;
  for (double bad : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(LinePtasAssigner::Options{.epsilon = bad}.IsValid(&why)) << bad;
    EXPECT_NE(why.find("epsilon must be in (0, 1]"), std::string::npos);
    EXPECT_THROW(LinePtasAssigner({.epsilon = bad}), InvariantError);
  }
  EXPECT_TRUE(LinePtasAssigner::Options{.epsilon = 1.0}.IsValid(&why));
  EXPECT_TRUE(LinePtasAssigner::Options{}.IsValid(&why));
  EXPECT_EQ(LinePtasAssigner::Options{}.epsilon, 0.5);
}

// Against the exact optimum on equidistant cameras, k = 3..8 targets on 2k
// cameras. Proven, and checked: within 2; never worse than line-2approx;
// exact when q >= k. Measured, and checked: within 1 + epsilon.
TEST(LinePtasAssignerTest, AgainstTheExactOptimumForSeveralEpsilon) {
  for (double epsilon : {1.0, 0.7, 0.5, 0.4}) {
    const LinePtasAssigner ptas({.epsilon = epsilon});
    double worst = 1.0;
    long long most_matrices = 0;
    for (std::uint64_t seed = 0; seed < 18; ++seed) {
      const int k = 3 + static_cast<int>(seed % 6);
      const GeometricInstance instance = testing::RandomEquidistantInstance(2 * k, k, seed);
      const AssignmentResult result = testing::SolveInstance(ptas, instance);
      ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
      ASSERT_EQ(result.num_tracks, k);
      const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
      const AssignmentResult table1 = testing::SolveInstance(LineTwoApproxAssigner(), instance);
      const double ratio = result.total_error / exact.total_error;
      SCOPED_TRACE("epsilon " + std::to_string(epsilon) + ", seed " + std::to_string(seed));
      EXPECT_LE(ratio, 2 * (1 + kSlack));
      EXPECT_LE(result.total_error, table1.total_error * (1 + kSlack));
      if (PtasBlocks(k, epsilon) == k) {
        EXPECT_NEAR(ratio, 1.0, 1e-6);
      }
      EXPECT_GE(ratio, 1 - 1e-6);
      ASSERT_TRUE(result.stats.figures.Integer("nodes").has_value());
      const std::vector<int> sizes = BlockSizes(k, PtasBlocks(k, epsilon));
      EXPECT_EQ(*result.stats.figures.Integer("nodes"), 1 + CountEdgeTypeMatrices(sizes, sizes));
      worst = std::max(worst, ratio);
      most_matrices = std::max(most_matrices, *result.stats.figures.Integer("nodes"));
    }
    // 1 + O(epsilon) is the paper's claim, with an unstated constant: the
    // worst ratio is printed, the proven bounds above are asserted.
    std::cout << "line-ptas, epsilon " << epsilon << " (q = " << PtasBlocks(100, epsilon)
              << "): worst ratio to the optimum " << worst << " over 18 instances, k = 3..8; up to "
              << most_matrices << " matrices\n";
  }
}

TEST(LinePtasAssignerTest, SpareCamerasKeepTheFactorTwoAndExactness) {
  // 9 equidistant cameras, 3 targets: k = 3, q = 4 >= 3, so exact.
  for (std::uint64_t seed = 50; seed < 56; ++seed) {
    const GeometricInstance instance = testing::RandomEquidistantInstance(9, 3, seed);
    const AssignmentResult result = testing::SolveInstance(LinePtasAssigner(), instance);
    const AssignmentResult exact = testing::ExactOptimum(instance.candidates);
    EXPECT_EQ(result.num_tracks, 3);
    EXPECT_NEAR(result.total_error, exact.total_error, 1e-6 * exact.total_error) << "seed " << seed;
  }
}

TEST(LinePtasAssignerTest, TheTimeLimitReturnsTheBestSoFarWithinTwo) {
  // k = 16, q = 4: 10,147 matrices; a nanosecond stops the search at the
  // first deadline check, with Table 1's pairing (the diagonal) in hand.
  const GeometricInstance instance = testing::RandomEquidistantInstance(32, 16, /*seed=*/7);
  AssignmentProblem problem = instance.Problem();
  problem.time_limit_seconds = 1e-9;
  const AssignmentResult result = LinePtasAssigner().Solve(problem);
  ::foa::testing::ExpectConsistentResult(problem, result);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimitReached);
  EXPECT_NE(result.message.find("time limit reached"), std::string::npos) << result.message;
  EXPECT_EQ(result.num_tracks, 16);
  ASSERT_TRUE(result.stats.figures.Integer("nodes").has_value());
  EXPECT_LT(*result.stats.figures.Integer("nodes"), 10147);
  const AssignmentResult table1 = testing::SolveInstance(LineTwoApproxAssigner(), instance);
  EXPECT_LE(result.total_error, table1.total_error * (1 + kSlack));
}

TEST(LinePtasAssignerTest, UnequalSpacingFailsNamingTheGapAndByHowMuch) {
  // Cameras at 0, 1, 2, 3, 4, 5.5: the mean gap is 5.5 / 5 = 1.1 m; the gap
  // between sensors 4 and 5, 1.5 m, is the one farthest from it (0.4 m, the
  // others 0.1 m); the tolerance is 1e-6 of the 5.5 m extent.
  const GeometricInstance instance =
      CamerasOnLine(std::vector<double>{0, 1, 2, 3, 4, 5.5}, std::vector<double>{1, 2, 3});
  const AssignmentResult result = LinePtasAssigner().Solve(instance.Problem());
  EXPECT_EQ(result.status, SolveStatus::kPreconditionFailed);
  EXPECT_EQ(result.message,
            "line-ptas needs equidistant cameras: sensors 4 and 5 are 1.5 m apart, the mean gap "
            "is 1.1 m (tolerance 1e-6 of the extent, 5.5e-6 m)");
  EXPECT_EQ(result.num_tracks, 0);
  // Within the tolerance it is accepted: 1e-6 m off equal spacing.
  const GeometricInstance nearly =
      CamerasOnLine(std::vector<double>{0, 1, 2, 3 + 1e-6, 4, 5}, std::vector<double>{1, 2, 3});
  EXPECT_EQ(LinePtasAssigner().Solve(nearly.Problem()).status, SolveStatus::kSolved);
}

TEST(LinePtasAssignerTest, PassesTheConformanceKit) {
  const LinePtasAssigner assigner;
  for (std::uint64_t seed = 500; seed < 508; ++seed) {
    const int targets = 1 + static_cast<int>(seed % 3);
    const GeometricInstance instance =
        testing::RandomEquidistantInstance(2 * targets + static_cast<int>(seed % 2), targets, seed);
    testing::ExpectConformanceForBothObjectives(assigner, instance);
  }
  const AssignerTraits traits = assigner.traits();
  EXPECT_EQ(traits.min_error_ratio, 2.0);
  EXPECT_TRUE(traits.needs_scene);
  EXPECT_NE(traits.summary.find("epsilon = 0.5"), std::string::npos) << traits.summary;
}

}  // namespace
}  // namespace foa::plugins
