#include "foa/filters/resampling.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "foa/check.h"

namespace foa::filters {
namespace {

constexpr ResamplingScheme kSchemes[] = {ResamplingScheme::kSystematic,
                                         ResamplingScheme::kStratified, ResamplingScheme::kResidual,
                                         ResamplingScheme::kMultinomial};

class ResamplingTest : public ::testing::TestWithParam<ResamplingScheme> {};

INSTANTIATE_TEST_SUITE_P(Schemes, ResamplingTest, ::testing::ValuesIn(kSchemes),
                         [](const ::testing::TestParamInfo<ResamplingScheme>& info) {
                           return std::string(ResamplingSchemeName(info.param));
                         });

// Unnormalised weights with zeros, a dominant particle and fractional
// expected counts; they sum to 10, so with M = 10 draws particle i expects
// M w_i / 10 = w_i copies.
const std::vector<double> kWeights = {0.0, 3.7, 0.05, 1.25, 0.0, 2.5, 0.5, 1.0, 0.95, 0.05};

// Unbiasedness: E[copies of i] = M w_i / sum w. Over R independent
// resamplings the mean count has standard deviation sqrt(Var_i / R). Every
// scheme's Var_i is at most the multinomial M p (1 - p), p = w_i / sum w:
// stratified counts are sums of independent Bernoullis with the same mean,
// whose variance sum p_j (1 - p_j) is largest when the p_j are equal;
// systematic counts differ from M p by less than 1, variance f (1 - f) for
// the fractional part f, no more than M p (1 - p); residual counts are
// floor(M p) plus a multinomial draw of the rest, variance r (1 - r / R_total)
// for the fractional part r. So |mean - M p| <= 5 sqrt(M p (1 - p) / R)
// fails a correct scheme with probability below 1e-6 per particle.
TEST_P(ResamplingTest, ExpectedCopiesAreMTimesTheWeight) {
  constexpr int kRepetitions = 20000;
  const int n = static_cast<int>(kWeights.size());
  const int m = 10;
  std::mt19937_64 rng(21);
  std::vector<long long> copies(n, 0);
  std::vector<int> ancestors(m);
  for (int repetition = 0; repetition < kRepetitions; ++repetition) {
    Resample(GetParam(), kWeights, rng, ancestors);
    for (int a : ancestors) ++copies[a];
  }
  for (int i = 0; i < n; ++i) {
    const double p = kWeights[i] / 10.0;
    const double mean = static_cast<double>(copies[i]) / kRepetitions;
    if (p == 0) {
      EXPECT_EQ(copies[i], 0) << "zero-weight particle " << i << " was drawn";
      continue;
    }
    const double tolerance = 5.0 * std::sqrt(m * p * (1 - p) / kRepetitions);
    EXPECT_NEAR(mean, m * p, tolerance) << ResamplingSchemeName(GetParam()) << " particle " << i;
  }
}

TEST_P(ResamplingTest, AncestorsAreAscendingAndNeverZeroWeight) {
  std::mt19937_64 rng(22);
  for (int m : {1, 3, 10, 57}) {
    std::vector<int> ancestors(m, -1);
    Resample(GetParam(), kWeights, rng, ancestors);
    EXPECT_TRUE(std::is_sorted(ancestors.begin(), ancestors.end())) << m;
    for (int a : ancestors) {
      ASSERT_GE(a, 0);
      ASSERT_LT(a, static_cast<int>(kWeights.size()));
      EXPECT_GT(kWeights[a], 0) << "m " << m;
    }
  }
}

TEST_P(ResamplingTest, OneDominantWeightTakesEveryDraw) {
  // 1e-300 against 1: the tiny weights expect 1e-297 copies each.
  const std::vector<double> weights = {1e-300, 1.0, 1e-300, 0.0};
  std::mt19937_64 rng(23);
  std::vector<int> ancestors(1000);
  Resample(GetParam(), weights, rng, ancestors);
  for (int a : ancestors) ASSERT_EQ(a, 1);
}

TEST_P(ResamplingTest, InvalidWeightsBreakTheContract) {
  std::mt19937_64 rng(24);
  std::vector<int> ancestors(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> invalid = {
      {}, {0.0, 0.0}, {1.0, -0.5, 1.0}, {1.0, nan}, {inf, 1.0}};
  for (const std::vector<double>& weights : invalid) {
    EXPECT_THROW(Resample(GetParam(), weights, rng, ancestors), InvariantError);
  }
}

TEST(SystematicResamplingTest, CopiesAreTheFloorOrTheCeilingOfTheExpectation) {
  // The points (U + j) / M are 1/M apart, so an interval of weight w gets
  // floor(M w) or ceil(M w) of them.
  std::mt19937_64 rng(25);
  std::vector<int> ancestors(10);
  for (int repetition = 0; repetition < 1000; ++repetition) {
    Resample(ResamplingScheme::kSystematic, kWeights, rng, ancestors);
    for (std::size_t i = 0; i < kWeights.size(); ++i) {
      const long count = std::count(ancestors.begin(), ancestors.end(), static_cast<int>(i));
      ASSERT_GE(count, std::floor(kWeights[i])) << i;
      ASSERT_LE(count, std::ceil(kWeights[i])) << i;
    }
  }
}

// The systematic draw's definition, by binary search: with C_i the
// cumulative weights summed in order and the points p_j = (U + j) sum / M,
// ancestor j is the first i whose C_i exceeds p_j, among the particles up to
// the last positive weight. U is the draw Resample takes from a copy of the
// generator: 53 bits, as internal/random.h's UnitUniform.
std::vector<int> SystematicByDefinition(const std::vector<double>& weights, std::mt19937_64 rng,
                                        int m) {
  const double offset = static_cast<double>(rng() >> 11) * 0x1p-53;
  // The total as Resample takes it (Eigen's sum), so the points are its.
  const double total =
      Eigen::Map<const Eigen::ArrayXd>(weights.data(), static_cast<Eigen::Index>(weights.size()))
          .sum();
  const double stratum = total / m;
  int last_positive = static_cast<int>(weights.size()) - 1;
  while (last_positive > 0 && weights[last_positive] == 0) --last_positive;
  std::vector<double> cumulative(weights.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i)
    cumulative[i] = sum = i == 0 ? weights[0] : sum + weights[i];
  std::vector<int> ancestors(m);
  for (int j = 0; j < m; ++j) {
    const double point = (offset + j) * stratum;
    ancestors[j] = static_cast<int>(
        std::upper_bound(cumulative.begin(), cumulative.begin() + last_positive, point) -
        cumulative.begin());
  }
  return ancestors;
}

TEST(SystematicResamplingTest, EvenAndUnevenWeightsGiveTheDefinitionsAncestors) {
  // Resample merges while the effective sample size is high and counts
  // otherwise (resampling.cc); both must be the definition, for any M. The
  // weights run from nearly equal (ESS near N) to a few dominant ones, with
  // zeros inside and at the end.
  std::mt19937_64 rng(31);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 97 * 11;
    const double spread = 0.05 * (trial % 40);  // ESS from N down to a few
    std::vector<double> weights(n);
    for (double& w : weights) {
      const double z = spread * normal(rng);
      w = unit(rng) < 0.1 ? 0.0 : std::exp(-0.5 * z * z);
    }
    if (trial % 3 == 0) weights.back() = 0.0;
    if (*std::max_element(weights.begin(), weights.end()) == 0) weights[0] = 1.0;
    for (const int m : {1, n, 2 * n + 3, std::max(1, n / 3)}) {
      const std::vector<int> want = SystematicByDefinition(weights, rng, m);
      std::vector<int> got(m);
      Resample(ResamplingScheme::kSystematic, weights, rng, got);
      ASSERT_EQ(got, want) << "trial " << trial << ", N = " << n << ", M = " << m
                           << ", ESS = " << EffectiveSampleSize(weights);
    }
  }
}

TEST(SystematicResamplingTest, CumulativeWeightsOnThePointsGiveTheDefinitionsAncestors) {
  // Weights built from the draw U that Resample will take, so that the
  // cumulative weights fall on the points (U + j) s for a stratum s of the
  // test's choosing (each weight the exact difference of two neighbouring
  // points), and a heavy last particle brings the total to about m s and
  // makes the effective sample size small (the counting draw). The total
  // as summed, moved by a few units in the last place either way, sets the
  // stratum Resample uses; so each C_i lands on its point, just below or
  // just above it, and the estimate of the first point at or past C_i is
  // corrected down and, more rarely, up.
  std::mt19937_64 scales(3);
  std::uniform_real_distribution<double> scale(0.3, 3.0);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    std::mt19937_64 copy = rng;
    const double u = static_cast<double>(copy() >> 11) * 0x1p-53;
    const double s = scale(scales);
    const int k = 200, m = 4 * k;
    std::vector<double> weights;
    double previous = 0.0;
    for (int i = 0; i < k; ++i) {
      const double point = (u + (i + 1)) * s;
      weights.push_back(point - previous);
      previous = point;
    }
    weights.push_back(m * s - previous);
    for (int ulps = -4; ulps <= 4; ++ulps) {
      std::vector<double> shifted = weights;
      shifted.back() += ulps * 0x1p-52 * m * s;
      std::mt19937_64 draw = rng;  // every shift with the same U
      const std::vector<int> want = SystematicByDefinition(shifted, draw, m);
      std::vector<int> got(m);
      Resample(ResamplingScheme::kSystematic, shifted, draw, got);
      ASSERT_EQ(got, want) << "seed " << seed << ", total moved by " << ulps << " ulps";
    }
  }
}

TEST(ResidualResamplingTest, KeepsTheWholePartOfEveryExpectation) {
  std::mt19937_64 rng(26);
  std::vector<int> ancestors(10);
  for (int repetition = 0; repetition < 1000; ++repetition) {
    Resample(ResamplingScheme::kResidual, kWeights, rng, ancestors);
    // floor(3.7) = 3, floor(2.5) = 2, floor(1.25) = 1, floor(1.0) = 1.
    EXPECT_GE(std::count(ancestors.begin(), ancestors.end(), 1), 3);
    EXPECT_GE(std::count(ancestors.begin(), ancestors.end(), 5), 2);
    EXPECT_GE(std::count(ancestors.begin(), ancestors.end(), 3), 1);
    EXPECT_GE(std::count(ancestors.begin(), ancestors.end(), 7), 1);
  }
}

TEST(EffectiveSampleSizeTest, HandComputedValues) {
  // Equal weights: N. One nonzero: 1. (1, 1, 2): 4^2 / 6 = 8/3.
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>(7, 0.25)), 7.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>{0.0, 3.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize(std::vector<double>{1.0, 1.0, 2.0}), 8.0 / 3.0);
  EXPECT_EQ(EffectiveSampleSize(std::vector<double>{0.0, 0.0}), 0.0);
}

}  // namespace
}  // namespace foa::filters
