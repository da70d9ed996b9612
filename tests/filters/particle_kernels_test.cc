// The particle filter's SIMD kernels (filters/src/internal/particle_kernels.h):
// each instruction-set level this machine runs gives the bits of the
// portable scalar level, the normals are the scalar sampler's, and the
// arctangent and the exponential are accurate.
#include "internal/particle_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foa/filters/particle_filter.h"
#include "foa/sensor.h"
#include "foa/testing/random_instances.h"
#include "internal/random.h"

namespace foa::filters::internal {
namespace {

using ::foa::testing::Uniform01;

// Runs `run` once per level, the first being the portable scalar one
// (SCALAR, or EMU128 with GCC 12.3 and later), and expects each result to
// equal the first bit for bit (== on doubles; no result here is NaN).
template <typename Run>
void ExpectEveryLevelMatchesScalar(const Run& run) {
  const std::vector<std::int64_t> targets = SimdTargets();
  ASSERT_FALSE(targets.empty());
  ASSERT_TRUE(SimdTargetName(targets.front()) == std::string("SCALAR") ||
              SimdTargetName(targets.front()) == std::string("EMU128"));
  std::printf("levels:");
  for (std::int64_t target : targets) std::printf(" %s", SimdTargetName(target));
  std::printf("\n");
  std::vector<double> reference;
  for (std::int64_t target : targets) {
    const ScopedSimdTarget scope(target);
    const std::vector<double> result = run();
    if (reference.empty()) {
      reference = result;
    } else {
      ASSERT_EQ(result.size(), reference.size());
      for (std::size_t i = 0; i < result.size(); ++i) {
        ASSERT_EQ(result[i], reference[i]) << SimdTargetName(target) << ", value " << i;
      }
    }
  }
}

// ---------------------------------------------------------------- Normals

TEST(FillNormalsTest, GivesTheScalarSamplersSequenceOnEveryLevel) {
  // Counts that are no multiple of any vector width, several fills sharing
  // one generator and sampler (a half draw left pending between them), and
  // enough draws (3 x 40,000) for hundreds of wedge and tail retries.
  for (std::int64_t target : SimdTargets()) {
    const ScopedSimdTarget scope(target);
    MersenneTwister64 rng(123);
    MersenneTwister64 reference_rng(123);
    NormalSampler normal;
    NormalSampler reference;
    for (int count : {40000, 1, 39999, 7, 40000}) {
      std::vector<double> draws(count);
      FillNormals(rng, normal, draws.data(), count);
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(draws[i], reference(reference_rng))
            << SimdTargetName(target) << ", count " << count << ", draw " << i;
      }
    }
    EXPECT_EQ(rng(), reference_rng());  // the generators end in step
  }
}

// ---------------------------------------------------------------- Arctangent

// The reference: the wrapped bearing residual's magnitude through atan2.
double ReferenceAngle(double direction, double dx, double dy) {
  return std::abs(WrapAngle(std::atan2(dy, dx) - direction));
}

TEST(AnglesBetweenTest, MatchesAtan2EverywhereOnEveryLevel) {
  constexpr int kDirections = 2000;
  constexpr int kOffsets = 101;  // per direction; odd, so a tail too
  std::mt19937_64 rng(41);
  std::vector<double> directions(kDirections);
  std::vector<std::vector<double>> dx(kDirections, std::vector<double>(kOffsets));
  std::vector<std::vector<double>> dy = dx;
  for (int j = 0; j < kDirections; ++j) {
    directions[j] = -kPi + kTwoPi * Uniform01(rng);
    for (int i = 0; i < kOffsets; ++i) {
      // Offsets at every angle to the direction, most of them near 0 and
      // near pi (a bearing's likely and its wrapped residuals), over 12
      // decades.
      double relative = -kPi + kTwoPi * Uniform01(rng);
      if (i % 3 == 0) relative *= 1e-4;
      if (i % 3 == 1) relative = kPi - 1e-4 * Uniform01(rng);
      const double length = std::pow(10.0, -6.0 + 12.0 * Uniform01(rng));
      dx[j][i] = length * std::cos(directions[j] + relative);
      dy[j][i] = length * std::sin(directions[j] + relative);
    }
  }
  double worst = 0.0;
  ExpectEveryLevelMatchesScalar([&] {
    std::vector<double> all;
    std::vector<double> angles(kOffsets);
    for (int j = 0; j < kDirections; ++j) {
      AnglesBetween(std::cos(directions[j]), std::sin(directions[j]), dx[j].data(), dy[j].data(),
                    kOffsets, angles.data());
      for (int i = 0; i < kOffsets; ++i) {
        const double error =
            std::abs(angles[i] - ReferenceAngle(directions[j], dx[j][i], dy[j][i]));
        worst = std::max(worst, error);
        EXPECT_LE(error, 5e-12) << "direction " << directions[j] << " offset (" << dx[j][i] << ", "
                                << dy[j][i] << ")";
      }
      all.insert(all.end(), angles.begin(), angles.end());
    }
    return all;
  });
  std::printf("worst |AnglesBetween - atan2| = %.2e rad\n", worst);
}

double AngleBetween(double ux, double uy, double dx, double dy) {
  double angle;
  AnglesBetween(ux, uy, &dx, &dy, 1, &angle);
  return angle;
}

TEST(AnglesBetweenTest, HandComputedValues) {
  // Along u: 0. Opposite: pi. Perpendicular either side: pi/2. 45 degrees.
  EXPECT_EQ(AngleBetween(1.0, 0.0, 5.0, 0.0), 0.0);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, -5.0, 0.0), kPi, 1e-15);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, 0.0, 2.0), kPi / 2, 1e-15);
  EXPECT_NEAR(AngleBetween(1.0, 0.0, 0.0, -2.0), kPi / 2, 1e-15);
  EXPECT_NEAR(AngleBetween(0.0, 1.0, 1.0, 1.0), kPi / 4, 1e-15);
  // The bearing -pi + 0.01 against a direction of pi - 0.01: 0.02 across the cut.
  EXPECT_NEAR(AngleBetween(std::cos(kPi - 0.01), std::sin(kPi - 0.01), std::cos(-kPi + 0.01),
                           std::sin(-kPi + 0.01)),
              0.02, 5e-12);
  // A particle on the sensor: no direction, angle 0 (as std::atan2(0, 0)).
  EXPECT_EQ(AngleBetween(0.6, 0.8, 0.0, 0.0), 0.0);
}

// ---------------------------------------------------------------- Weights

TEST(ExponentiateBlockTest, IsWithinTwoUlpOfStdExpAndSumsInAFixedOrder) {
  // Log-weights over [-720, 0] (below -708 the weight is 0), exact zeros
  // and -inf; 1003 of them, so a tail after the vectors.
  std::mt19937_64 rng(5);
  std::vector<double> log_weights(1003);
  for (double& l : log_weights) l = -720.0 * Uniform01(rng) * Uniform01(rng);
  log_weights[0] = 0.0;
  log_weights[1] = -std::numeric_limits<double>::infinity();
  log_weights[1002] = -1e-300;
  ExpectEveryLevelMatchesScalar([&] {
    std::vector<double> weights(log_weights.size());
    const BlockSums sums = ExponentiateBlock(log_weights.data(), 0.0,
                                             static_cast<int>(log_weights.size()), weights.data());
    double sum = 0.0;
    for (std::size_t i = 0; i < log_weights.size(); ++i) {
      const double l = log_weights[i];
      const double expected = l >= -708.0 ? std::exp(l) : 0.0;
      EXPECT_LE(std::abs(weights[i] - expected),
                2.0 * std::numeric_limits<double>::epsilon() * expected)
          << "exp(" << l << ")";
      sum += weights[i];
    }
    EXPECT_EQ(weights[0], 1.0);
    EXPECT_EQ(weights[1], 0.0);
    // Eight partial sums instead of one: a few ulp of the total apart.
    EXPECT_NEAR(sums.sum, sum, 1e-14 * sum);
    EXPECT_EQ(sums.max, 0.0);
    weights.push_back(sums.sum);
    weights.push_back(sums.sum_of_squares);
    return weights;
  });
}

TEST(WeighBlockTest, EveryMeasurementKindAndEveryGateGiveTheSameBitsOnEveryLevel) {
  // Particles around (20, 30), one far outside the gates, one NaN; a bearing, a range and a fix, a
  // prior with -inf entries.
  std::mt19937_64 rng(6);
  constexpr int kCount = 2045;
  std::vector<double> x(kCount), y(kCount), prior(kCount);
  for (int i = 0; i < kCount; ++i) {
    x[i] = 20.0 + 4.0 * (Uniform01(rng) - 0.5);
    y[i] = 30.0 + 4.0 * (Uniform01(rng) - 0.5);
    prior[i] = i % 97 == 0 ? -std::numeric_limits<double>::infinity() : -Uniform01(rng);
  }
  x[17] = std::numeric_limits<double>::quiet_NaN();
  x[50] = 60.0;  // 40 m off: outside every gate
  const Vec2 truth(20.0, 30.0);
  const std::vector<Measurement> measurements = {
      Measurement::FromSensor(Sensor::Bearing({0.0, 0.0}), std::atan2(30.0, 20.0) + 0.01),
      Measurement::FromSensor(Sensor::Range({50.0, 0.0}), (truth - Vec2(50.0, 0.0)).norm()),
      Measurement::PositionFix(truth, (Mat2() << 4.0, 1.0, 1.0, 2.0).finished())};
  const std::vector<LikelihoodTerm> terms = LikelihoodTerms(measurements, 3.0);
  ExpectEveryLevelMatchesScalar([&] {
    std::vector<double> posterior(kCount), weights(kCount);
    const BlockSums sums = WeighBlock(terms, x.data(), y.data(), prior.data(), kCount,
                                      posterior.data(), weights.data());
    EXPECT_EQ(posterior[17], -std::numeric_limits<double>::infinity());  // the NaN
    EXPECT_EQ(weights[17], 0.0);
    EXPECT_EQ(posterior[0], -std::numeric_limits<double>::infinity());   // a -inf prior
    EXPECT_EQ(posterior[50], -std::numeric_limits<double>::infinity());  // gated
    const double max = *std::max_element(posterior.begin(), posterior.end());
    EXPECT_EQ(sums.max, max);
    EXPECT_GT(max, -10.0);
    std::vector<double> result = posterior;
    result.insert(result.end(), weights.begin(), weights.end());
    result.push_back(sums.sum);
    result.push_back(sums.sum_of_squares);
    return result;
  });
}

// ---------------------------------------------------------------- Moments

TEST(MomentSumsTest, MatchOneSumAtATimeAndGiveTheSameBitsOnEveryLevel) {
  // Positions about 1,000 m with a 1 m spread, as a city's particles; 1,003
  // of them, so a tail after the vectors, and counts below one group.
  std::mt19937_64 rng(8);
  std::vector<double> w(1003), x(1003), y(1003);
  for (int i = 0; i < 1003; ++i) {
    w[i] = Uniform01(rng) / 500.0;
    x[i] = 1000.0 + Uniform01(rng) - 0.5;
    y[i] = -250.0 + 2.0 * (Uniform01(rng) - 0.5);
  }
  ExpectEveryLevelMatchesScalar([&] {
    std::vector<double> result;
    for (int count : {1003, 7, 1}) {
      double mean_x = 0.0, mean_y = 0.0;
      for (int i = 0; i < count; ++i) mean_x += w[i] * x[i], mean_y += w[i] * y[i];
      double xy = 0.0;
      for (int i = 0; i < count; ++i) xy += w[i] * (x[i] - mean_x) * (y[i] - mean_y);
      const double sum_x = WeightedSum(w.data(), x.data(), count);
      const double central_xy =
          WeightedCentralSum(w.data(), x.data(), mean_x, y.data(), mean_y, count);
      // Eight partial sums instead of one: a few ulp apart.
      EXPECT_NEAR(sum_x, mean_x, 1e-14 * std::abs(mean_x)) << count;
      EXPECT_NEAR(central_xy, xy, 1e-12 * std::abs(xy) + 1e-300) << count;
      result.insert(result.end(), {sum_x, WeightedSum(w.data(), y.data(), count), central_xy});
    }
    return result;
  });
}

// ---------------------------------------------------------------- The filter

TEST(ParticleFilterSimdTest, EveryLevelTracksWithTheSameParticles) {
  // 5000 particles (three blocks, the last partial), a control input, and
  // resampling only when the effective sample size halves, so that the
  // weights carry over between steps: after 10 steps every particle and
  // weight must be the scalar emulation's, bit for bit.
  using CV = ConstantVelocity;
  ExpectEveryLevelMatchesScalar([] {
    ParticleFilterOptions options;
    options.num_particles = 5000;
    options.seed = 17;
    ParticleFilter<CV> filter(CV{0.1}, CV::State(0.0, 0.0, 1.0, 1.0),
                              CV::State(4.0, 4.0, 1.0, 1.0).asDiagonal(), options);
    for (int step = 1; step <= 10; ++step) {
      filter.Predict(1.0, {.value = Vec2(0.1, 0.0), .covariance = 0.01 * Mat2::Identity()});
      const Vec2 target(1.1 * step, step);
      std::vector<Measurement> z;
      for (const Vec2& sensor : {Vec2(100.0, 0.0), Vec2(0.0, 100.0)}) {
        const Vec2 offset = target - sensor;
        z.push_back(
            Measurement::FromSensor(Sensor::Bearing(sensor), std::atan2(offset.y(), offset.x())));
      }
      z.push_back(
          Measurement::FromSensor(Sensor::Range({-50.0, 0.0}), (target - Vec2(-50.0, 0.0)).norm()));
      filter.Update(z);
    }
    std::vector<double> result;
    for (int k = 0; k < 4; ++k) {
      result.insert(result.end(), filter.particles(k).begin(), filter.particles(k).end());
    }
    const std::vector<double> weights = filter.weights();
    result.insert(result.end(), weights.begin(), weights.end());
    const CV::State mean = filter.mean();
    const CV::StateMatrix covariance = filter.covariance();
    result.insert(result.end(), mean.data(), mean.data() + mean.size());
    result.insert(result.end(), covariance.data(), covariance.data() + covariance.size());
    return result;
  });
}

}  // namespace
}  // namespace foa::filters::internal
