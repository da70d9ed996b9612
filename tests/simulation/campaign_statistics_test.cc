// Tests of the campaign statistics (foa/simulation/campaign_statistics.h):
// Student's t against its closed forms, the interval against one computed
// by hand, and its coverage on normal samples.
#include "foa/simulation/campaign_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace foa::simulation {
namespace {

TEST(StudentTQuantile, MatchesTheClosedFormsOfOneAndTwoDegrees) {
  for (double p : {0.6, 0.9, 0.975, 0.995}) {
    // One degree of freedom is Cauchy: tan(pi (p - 1/2)).
    EXPECT_NEAR(StudentTQuantile(p, 1.0), std::tan(std::numbers::pi * (p - 0.5)), 1e-9) << p;
    // Two: (2p - 1) / sqrt(2 p (1 - p)).
    EXPECT_NEAR(StudentTQuantile(p, 2.0), (2 * p - 1) / std::sqrt(2 * p * (1 - p)), 1e-9) << p;
  }
  // Many degrees: the normal's 1.959964.
  EXPECT_NEAR(StudentTQuantile(0.975, 1e7), 1.959964, 1e-5);
}

TEST(IntervalOfMean, IsMeanPlusMinusTTimesTheStandardError) {
  // Mean 3, sample variance (4 + 1 + 9) / 2 = 7, two degrees of freedom.
  const std::vector<double> samples = {1.0, 2.0, 6.0};
  const MeanInterval interval = IntervalOfMean(samples);
  const double t = 0.95 / std::sqrt(2 * 0.975 * 0.025);  // 4.3027
  const double half_width = t * std::sqrt(7.0) / std::sqrt(3.0);
  EXPECT_EQ(interval.n, 3);
  EXPECT_DOUBLE_EQ(interval.mean, 3.0);
  EXPECT_DOUBLE_EQ(interval.standard_deviation, std::sqrt(7.0));
  EXPECT_NEAR(interval.low, 3.0 - half_width, 1e-12);
  EXPECT_NEAR(interval.high, 3.0 + half_width, 1e-12);
}

TEST(IntervalOfMean, IsUndefinedBelowTwoSamples) {
  const MeanInterval one = IntervalOfMean(std::vector<double>{4.0});
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.standard_deviation));
  EXPECT_TRUE(std::isnan(one.low) && std::isnan(one.high));
  EXPECT_TRUE(std::isnan(IntervalOfMean(std::vector<double>{}).mean));
  // Equal samples: no spread, an interval of width 0.
  const MeanInterval same = IntervalOfMean(std::vector<double>{2.0, 2.0, 2.0});
  EXPECT_EQ(same.low, 2.0);
  EXPECT_EQ(same.high, 2.0);
}

TEST(IntervalOfMean, CoversTheTrueMeanNineteenTimesInTwenty) {
  // 4,000 intervals of 5 normal samples (seed fixed): the count that covers
  // the mean is binomial(4000, 0.95), standard deviation 13.8; 4 of them
  // either side is [3745, 3855], missed with probability below 1e-4.
  std::mt19937_64 random(20261217);
  std::normal_distribution<double> normal(10.0, 3.0);
  int covered = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<double> samples(5);
    for (double& sample : samples) sample = normal(random);
    const MeanInterval interval = IntervalOfMean(samples);
    covered += interval.low <= 10.0 && 10.0 <= interval.high;
  }
  EXPECT_GE(covered, 3745);
  EXPECT_LE(covered, 3855);
}

}  // namespace
}  // namespace foa::simulation
