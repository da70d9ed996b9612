// The covariance-derived metrics of the filters issue: "expected-posterior"
// (and its trace and max-eigenvalue forms), "particle-expected", and the
// metric benchmark scene. Hand-computed values, a per-particle oracle, the
// agreement on tight Gaussian beliefs, the predicted disagreement on a curved
// cloud, the degenerate cases, and the conformance kit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

#include "foa/check.h"
#include "foa/error_metric.h"
#include "foa/measurement_information.h"
#include "foa/plugins/metrics/expected_posterior_metric.h"
#include "foa/plugins/metrics/particle_expected_metric.h"
#include "foa/plugins/metrics/posterior_metrics.h"
#include "foa/testing/metric_conformance.h"
#include "foa/testing/random_instances.h"
#include "plugins/metric_test_utils.h"

namespace foa::plugins {
namespace {

using foa::testing::StandardNormal;
using foa::testing::Uniform01;
using metric_testing::At;
using metric_testing::Bearing;
using metric_testing::ExpectInfinite;
using metric_testing::NamedMetric;
using metric_testing::Range;
using metric_testing::Rate;

constexpr CovarianceFunctional kFunctionals[] = {CovarianceFunctional::kDeterminant,
                                                 CovarianceFunctional::kTrace,
                                                 CovarianceFunctional::kMaxEigenvalue};

// Equal weights over the given particles, the mean their centroid.
TargetBelief Cloud(const std::vector<Vec2>& points, std::optional<Mat2> covariance = std::nullopt) {
  TargetBelief belief;
  belief.particles.resize(2, static_cast<Eigen::Index>(points.size()));
  for (std::size_t p = 0; p < points.size(); ++p) belief.particles.col(p) = points[p];
  belief.weights = Eigen::VectorXd::Constant(belief.particles.cols(), 1.0 / points.size());
  belief.mean = belief.particles.rowwise().mean();
  belief.covariance = covariance;
  return belief;
}

void ExpectMatrixNear(const Mat2& expected, const Mat2& actual, double tolerance) {
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tolerance) << "expected\n"
                                                                  << expected << "\nactual\n"
                                                                  << actual;
}

// ---------------------------------------------------------------------------
// The functionals and "expected-posterior".

TEST(MaxEigenvalue, ClosedForm) {
  const MaxEigenvalue largest;
  Mat2 P;
  P << 2, 1, 1, 2;  // eigenvalues 3 (along (1, 1)) and 1
  EXPECT_DOUBLE_EQ(largest(P), 3.0);
  EXPECT_DOUBLE_EQ(largest(Mat2(Eigen::Vector2d(0.09, 0.25).asDiagonal())), 0.25);
  // v v^T with v = (3, 4): rank 1, eigenvalue |v|^2 = 25.
  EXPECT_DOUBLE_EQ(largest(Vec2(3, 4) * Vec2(3, 4).transpose()), 25.0);
  EXPECT_EQ(largest(Mat2::Zero()), 0.0);
  // Huge entries: the hypot does not overflow.
  EXPECT_DOUBLE_EQ(largest(Mat2::Identity() * 1e300), 1e300);
}

TEST(MaxEigenvalue, MatchesEigenSolver) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    Mat2 lower;
    lower << Uniform01(rng), 0, Uniform01(rng) - 0.5, Uniform01(rng);
    const Mat2 P = lower * lower.transpose();
    const double expected = Eigen::SelfAdjointEigenSolver<Mat2>(P).eigenvalues().maxCoeff();
    EXPECT_NEAR(MaxEigenvalue()(P), expected, 1e-14);
  }
}

TEST(ExpectedPosterior, DeterminantAndTraceAreThePosteriorMetrics) {
  // One implementation: the factory returns the very metric types of
  // "posterior-det" and "posterior-trace".
  const std::unique_ptr<ErrorMetric> metrics[] = {
      MakeExpectedPosteriorMetric(), MakePosteriorDeterminantMetric(),
      MakeExpectedPosteriorMetric(CovarianceFunctional::kTrace), MakePosteriorTraceMetric()};
  const ErrorMetric &det = *metrics[0], &posterior_det = *metrics[1], &trace = *metrics[2],
                    &posterior_trace = *metrics[3];
  EXPECT_EQ(typeid(det), typeid(posterior_det));
  EXPECT_EQ(typeid(trace), typeid(posterior_trace));
  EXPECT_NE(typeid(det), typeid(trace));
}

TEST(ExpectedPosterior, EachFunctionalHandComputed) {
  // Range sensors (-3, -3), sigma 1, and (3, -3), sigma 0.5, target (0, 0):
  // u_a = (1, 1) / sqrt 2, I_a = [0.5 0.5; 0.5 0.5]; u_b = (-1, 1) / sqrt 2,
  // I_b = 4 [0.5 -0.5; -0.5 0.5]. J = I_a + I_b = [2.5 -1.5; -1.5 2.5],
  // eigenvalues 1 (along (1, 1)) and 4 (along (1, -1)), so with no prior P
  // has eigenvalues 1 and 0.25: det 0.25, trace 1.25, largest 1.
  const Sensor a = Range({-3, -3}, 1.0), b = Range({3, -3}, 0.5);
  const TargetBelief no_prior = At({0, 0});
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[0]), a, b, no_prior), 0.25);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[1]), a, b, no_prior), 1.25);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[2]), a, b, no_prior), 1.0);
  // With the prior P0 = 2 Id: P^-1 = J + 0.5 Id, eigenvalues 1.5 and 4.5:
  // det 1 / 6.75, trace 1 / 1.5 + 1 / 4.5 = 8 / 9, largest 2 / 3.
  const TargetBelief prior = At({0, 0}, 2 * Mat2::Identity());
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[0]), a, b, prior), 1 / 6.75);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[1]), a, b, prior), 8.0 / 9);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[2]), a, b, prior), 2.0 / 3);
}

TEST(ExpectedPosterior, DegenerateIsInfiniteNeverNan) {
  for (CovarianceFunctional functional : kFunctionals) {
    const std::unique_ptr<ErrorMetric> metric = MakeExpectedPosteriorMetric(functional);
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Bearing({4, 0}), At({8, 0})));  // on the line
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({4, 0}), At({2, 0})));      // between
    ExpectInfinite(Rate(*metric, Range({1, 1}), Range({1, 1}), At({2, 3})));      // coincident
    ExpectInfinite(Rate(*metric, Range({0, 0}), Bearing({4, 0}), At({0, 0}, Mat2::Identity())));
    // 1 / sigma^2 overflows: the information is undefined.
    ExpectInfinite(Rate(*metric, Range({0, 0}, 1e-200), Range({0, 4}), At({3, 3})));
  }
}

// ---------------------------------------------------------------------------
// ParticleAveragedInformation and ParticleCovariance.

TEST(ParticleAveragedInformation, MatchesPerParticleOracle) {
  // The oracle: sum_p w_p MeasurementInformation(x_p) / sum_p w_p, one
  // particle at a time through the shared function.
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 50; ++trial) {
    const Sensor sensor = trial % 2 == 0 ? Bearing({10 * Uniform01(rng), 10 * Uniform01(rng)}, 0.01)
                                         : Range({10 * Uniform01(rng), 10 * Uniform01(rng)}, 0.3);
    const int count = 1 + static_cast<int>(200 * Uniform01(rng));
    Eigen::Matrix2Xd particles(2, count);
    Eigen::VectorXd weights(count);
    for (int p = 0; p < count; ++p) {
      particles.col(p) = Vec2(10 * Uniform01(rng), 10 * Uniform01(rng));
      weights[p] = p % 7 == 3 ? 0.0 : Uniform01(rng);  // some zero weights
    }
    Mat2 sum = Mat2::Zero();
    double total = 0;
    for (int p = 0; p < count; ++p) {
      sum += weights[p] * *MeasurementInformation(sensor, particles.col(p));
      total += weights[p];
    }
    const std::optional<Mat2> averaged = ParticleAveragedInformation(sensor, particles, weights);
    if (!(total > 0)) {
      EXPECT_FALSE(averaged);
      continue;
    }
    ASSERT_TRUE(averaged);
    ExpectMatrixNear(sum / total, *averaged, 1e-12 * (sum / total).norm());
  }
}

TEST(ParticleAveragedInformation, BearingWeighsNearParticlesMore) {
  // Camera at the origin, sigma 1; particles (1, 0) and (3, 0), equal weight.
  // Both see the camera along x, so I = diag(0, 1 / r^2): the average is
  // diag(0, (1 + 1 / 9) / 2) = diag(0, 5 / 9), more than at the mean (2, 0),
  // diag(0, 1 / 4): 1 / r^2 is convex (Jensen).
  const TargetBelief belief = Cloud({{1, 0}, {3, 0}});
  const std::optional<Mat2> averaged =
      ParticleAveragedInformation(Bearing({0, 0}, 1.0), belief.particles, belief.weights);
  ASSERT_TRUE(averaged);
  ExpectMatrixNear(Mat2(Eigen::Vector2d(0, 5.0 / 9).asDiagonal()), *averaged, 1e-15);
}

TEST(ParticleAveragedInformation, SkipsParticlesAtTheSensor) {
  // Particles (0, 0), at the range sensor, and (3, 4), equal weight: the
  // first is left out and the weights renormalised, so the average is the
  // information at (3, 4), u = (0.6, 0.8): [0.36 0.48; 0.48 0.64] / sigma^2.
  const TargetBelief belief = Cloud({{0, 0}, {3, 4}});
  const std::optional<Mat2> averaged =
      ParticleAveragedInformation(Range({0, 0}, 0.5), belief.particles, belief.weights);
  ASSERT_TRUE(averaged);
  Mat2 expected;
  expected << 1.44, 1.92, 1.92, 2.56;
  ExpectMatrixNear(expected, *averaged, 1e-14);
  // Every particle at the sensor, or too far for double arithmetic: undefined.
  const TargetBelief at_sensor = Cloud({{0, 0}, {0, 0}});
  EXPECT_FALSE(ParticleAveragedInformation(Range({0, 0}), at_sensor.particles, at_sensor.weights));
  EXPECT_FALSE(
      ParticleAveragedInformation(Bearing({0, 0}), at_sensor.particles, at_sensor.weights));
  const TargetBelief far = Cloud({{1e300, 0}, {0, -1e300}});
  EXPECT_FALSE(ParticleAveragedInformation(Range({0, 0}), far.particles, far.weights));
  // A bearing 1e-170 m away: 1 / r^4 overflows, the particle is skipped.
  const TargetBelief close = Cloud({{1e-170, 0}});
  EXPECT_FALSE(ParticleAveragedInformation(Bearing({0, 0}), close.particles, close.weights));
}

// Three particles on the circle of radius 5 around the origin, at -60, 0 and
// +60 degrees: (2.5, -5 sqrt 3 / 2), (5, 0), (2.5, 5 sqrt 3 / 2).
TargetBelief ThreeOnAnArc(std::optional<Mat2> covariance = std::nullopt) {
  const double h = 2.5 * std::sqrt(3.0);
  return Cloud({{2.5, -h}, {5, 0}, {2.5, h}}, covariance);
}

TEST(ParticleCovariance, HandComputed) {
  // ThreeOnAnArc: mean (10 / 3, 0); x deviations -5/6, 5/3, -5/6, so
  // var x = (25 + 100 + 25) / 36 / 3 = 25 / 18; y deviations -h, 0, h with
  // h^2 = 75 / 4, so var y = 2 h^2 / 3 = 25 / 2; cov xy = 0 by symmetry.
  TargetBelief belief = ThreeOnAnArc();
  EXPECT_NEAR(belief.mean.x(), 10.0 / 3, 1e-15);
  const std::optional<Mat2> covariance = ParticleCovariance(belief.particles, belief.weights);
  ASSERT_TRUE(covariance);
  ExpectMatrixNear(Mat2(Eigen::Vector2d(25.0 / 18, 12.5).asDiagonal()), *covariance, 1e-13);
  // The weights need not sum to 1.
  belief.weights *= 3;
  ExpectMatrixNear(*covariance, *ParticleCovariance(belief.particles, belief.weights), 1e-13);
  // Unequal weights: (0, 0) with 3/4 and (4, 0) with 1/4: mean (1, 0),
  // var x = 3/4 * 1 + 1/4 * 9 = 3.
  const Eigen::Matrix2Xd two = (Eigen::Matrix2Xd(2, 2) << 0, 4, 0, 0).finished();
  ExpectMatrixNear(Mat2(Eigen::Vector2d(3, 0).asDiagonal()),
                   *ParticleCovariance(two, Eigen::Vector2d(0.75, 0.25)), 1e-15);
  // No weight, or overflow: nullopt.
  EXPECT_FALSE(ParticleCovariance(two, Eigen::Vector2d(0, 0)));
  const Eigen::Matrix2Xd huge = (Eigen::Matrix2Xd(2, 2) << 1e300, -1e300, 0, 0).finished();
  EXPECT_FALSE(ParticleCovariance(huge, Eigen::Vector2d(0.5, 0.5)));
}

// ---------------------------------------------------------------------------
// "particle-expected".

TEST(ParticleExpected, EachFunctionalHandComputed) {
  // Two coincident range sensors at the origin, sigma 1, and ThreeOnAnArc.
  // Over the three particles u = (cos, sin) of -60, 0, 60 degrees:
  // mean cos^2 = (1/4 + 1 + 1/4) / 3 = 1/2, mean sin^2 = 1/2, mean cos sin =
  // 0, so each sensor's averaged information is Id / 2 and the pair's is Id.
  const Sensor a = Range({0, 0}), b = Range({0, 0});
  // No covariance: the prior is the particles' covariance diag(25/18, 25/2)
  // (ParticleCovariance.HandComputed), information diag(0.72, 0.08), so
  // P = diag(1 / 1.72, 1 / 1.08).
  const TargetBelief cloud = ThreeOnAnArc();
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[0]), a, b, cloud),
                   1 / (1.72 * 1.08));
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[1]), a, b, cloud),
                   1 / 1.72 + 1 / 1.08);
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[2]), a, b, cloud), 1 / 1.08);
  // The covariance Id given: it is the prior, P = (Id + Id)^-1 = Id / 2:
  // det 1/4, trace 1, largest 1/2.
  const TargetBelief with_covariance = ThreeOnAnArc(Mat2::Identity());
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[0]), a, b, with_covariance), 0.25);
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[1]), a, b, with_covariance), 1.0);
  EXPECT_DOUBLE_EQ(Rate(*MakeParticleExpectedMetric(kFunctionals[2]), a, b, with_covariance), 0.5);
  // At the mean (10/3, 0) both lines of sight are the x axis: I = diag(2, 0),
  // P = (Id + diag(2, 0))^-1 = diag(1/3, 1): det 1/3, trace 4/3, largest 1,
  // and +inf without a prior. The curved cloud is seen from three directions.
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[0]), a, b, with_covariance),
                   1.0 / 3);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[1]), a, b, with_covariance),
                   4.0 / 3);
  EXPECT_DOUBLE_EQ(Rate(*MakeExpectedPosteriorMetric(kFunctionals[2]), a, b, with_covariance), 1.0);
  ExpectInfinite(Rate(*MakeExpectedPosteriorMetric(), a, b, cloud));
}

TEST(ParticleExpected, WithoutParticlesIsExpectedPosterior) {
  // The fallback is the same code: bitwise equal on every pair.
  const foa::testing::MetricConformanceCase instance =
      foa::testing::RandomMetricConformanceCase(10, 8, /*seed=*/3);
  for (CovarianceFunctional functional : kFunctionals) {
    const std::unique_ptr<ErrorMetric> particle = MakeParticleExpectedMetric(functional);
    const std::unique_ptr<ErrorMetric> at_mean = MakeExpectedPosteriorMetric(functional);
    for (const TargetBelief& belief : instance.beliefs) {
      for (int a = 0; a < 10; ++a) {
        for (int b = a + 1; b < 10; ++b) {
          const double expected = foa::PairError(*at_mean, instance.scene, belief, a, b);
          EXPECT_EQ(foa::PairError(*particle, instance.scene, belief, a, b), expected);
        }
      }
    }
  }
  // So are particles whose weights sum to zero.
  TargetBelief weightless = ThreeOnAnArc(Mat2::Identity());
  weightless.weights.setZero();
  const Sensor a = Range({0, 0}), b = Range({0, -9});
  EXPECT_EQ(Rate(*MakeParticleExpectedMetric(), a, b, weightless),
            Rate(*MakeExpectedPosteriorMetric(), a, b, weightless));
}

TEST(ParticleExpected, NoCovarianceMeansTheParticleCovariance) {
  TargetBelief cloud = ThreeOnAnArc();
  const Sensor a = Bearing({-4, 1}, 0.05), b = Range({7, 6}, 0.2);
  const double without = Rate(*MakeParticleExpectedMetric(), a, b, cloud);
  cloud.covariance = ParticleCovariance(cloud.particles, cloud.weights);
  EXPECT_EQ(Rate(*MakeParticleExpectedMetric(), a, b, cloud), without);
}

TEST(ParticleExpected, TightGaussianAgreesWithPosteriorDet) {
  // Particles drawn from N(mean, C) with standard deviations of 1 cm, and
  // sensors 4-10 m away whose measurements are about as informative as the
  // prior (bearing sigma 2 mrad: 1-2 cm across at 5 m; range sigma 1 cm).
  //
  // Why 1 %: Taylor-expand I_s(x) about the mean. The first-order term
  // averages to grad I . (sample mean - mean); the sample mean is within
  // ~4 sigma / sqrt(P) = 4 cm / sqrt(1000) ~ 1.3 mm of the mean, and
  // |grad I| <= ~4 |I| / r (1 / r^2 and the turning line of sight), so
  // <= 1.3e-3 relative at r >= 4 m. The second-order term is
  // ~10 sigma^2 / r^2 ~ 6e-5. log det P moves by at most about twice the
  // relative change of the information: ~3e-3, a third of the tolerance.
  constexpr double kTolerance = 1e-2;
  constexpr int kParticles = 1000;
  std::mt19937_64 rng(41);
  const std::unique_ptr<ErrorMetric> particle = MakeParticleExpectedMetric();
  const std::unique_ptr<ErrorMetric> expected = MakeExpectedPosteriorMetric();
  const std::unique_ptr<ErrorMetric> posterior_det = MakePosteriorDeterminantMetric();
  auto draw = [&](double spread, bool check) {
    double worst = 0;
    for (int trial = 0; trial < 40; ++trial) {
      auto sensor = [&](const Vec2& position) {
        return Uniform01(rng) < 0.5 ? Bearing(position, 0.002) : Range(position, 0.01);
      };
      auto around = [&](double radius, double angle) {
        return Vec2(radius * std::cos(angle), radius * std::sin(angle));
      };
      const double angle_a = kTwoPi * Uniform01(rng);
      // Lines of sight 30-150 degrees apart: sin >= 0.5.
      const double angle_b = angle_a + kPi / 6 + 2 * kPi / 3 * Uniform01(rng);
      const Sensor a = sensor(around(4 + 6 * Uniform01(rng), angle_a));
      const Sensor b = sensor(around(4 + 6 * Uniform01(rng), angle_b));
      Mat2 root;
      root << spread * (0.5 + Uniform01(rng)), 0, spread * (Uniform01(rng) - 0.5),
          spread * (0.5 + Uniform01(rng));
      std::vector<Vec2> points(kParticles);
      for (Vec2& point : points) point = root * Vec2(StandardNormal(rng), StandardNormal(rng));
      TargetBelief belief = Cloud(points, root * root.transpose());
      belief.mean = Vec2::Zero();  // the distribution's mean, not the sample's
      const double at_mean = Rate(*expected, a, b, belief);
      EXPECT_EQ(at_mean, Rate(*posterior_det, a, b, belief));  // one implementation
      const double averaged = Rate(*particle, a, b, belief);
      const double relative = std::abs(averaged - at_mean) / at_mean;
      worst = std::max(worst, relative);
      if (check) {
        EXPECT_LE(relative, kTolerance) << "trial " << trial;
      }
    }
    return worst;
  };
  const double worst_tight = draw(0.01, /*check=*/true);
  std::printf("tight cloud (1 cm): worst relative difference %.2e\n", worst_tight);
  // The tolerance discriminates: a 1 m cloud at the same distances differs
  // from the metric at its mean by far more.
  const double worst_wide = draw(1.0, /*check=*/false);
  std::printf("wide cloud (1 m): worst relative difference %.2e\n", worst_wide);
  EXPECT_GT(worst_wide, 10 * kTolerance);
}

// A banana: P particles along the arc of radius 10 m around the origin from
// -60 to +60 degrees, with 5 cm of radial noise, equal weights, and as
// covariance their own sample covariance (so both metrics share one prior).
TargetBelief Banana(std::mt19937_64& rng, int count) {
  std::vector<Vec2> points(count);
  for (Vec2& point : points) {
    const double angle = kPi / 3 * (2 * Uniform01(rng) - 1);
    const double radius = 10 + 0.05 * StandardNormal(rng);
    point = {radius * std::cos(angle), radius * std::sin(angle)};
  }
  TargetBelief belief = Cloud(points);
  belief.covariance = ParticleCovariance(belief.particles, belief.weights);
  return belief;
}

// For a range sensor A at the arc's centre, u = (cos phi, sin phi) with phi
// uniform in [-alpha, alpha], alpha = 60 degrees (radial noise does not move
// u), so E[u u^T] = diag(c, 1 - c), c = E[cos^2] = (1 + sin 2 alpha / (2 alpha)) / 2
// = (1 + 3 sqrt 3 / (4 pi)) / 2 ~ 0.7068: the trace stays 1 (it is 1 for
// every direction) and 1 - c of it moves from the mean's line of sight (x)
// to the perpendicular (y). At the mean, I_A = diag(1, 0) / sigma^2.
//
// Sensor B is a range sensor 1 km away, so its line of sight barely turns
// over the cloud (< 0.01 rad) and its information is the same for both
// metrics; sigma = 0.1 m makes the measurements (100 m^-2) dominate the
// prior (var x ~ 2.3 m^2, var y ~ 29 m^2). The expected direction:
//  * B behind A on the x axis: at the mean both lines of sight are the x
//    axis and y has only the prior, det P ~ 1 / (200 * 0.034); the cloud
//    moves 29 m^-2 of A's information to y: det P ~ 1 / (171 * 29), smaller
//    by orders of magnitude.
//  * B below the cloud, seeing it along y: at the mean the information is
//    100 Id; averaged it is 100 diag(c, 2 - c), determinant 100^2 c (2 - c)
//    = 100^2 (1 - (1 - c)^2) < 100^2: moving information to an axis B already
//    covers costs the axis only A covers. det P grows by 1 / (c (2 - c)) ~ 1.09
//    (a Monte-Carlo error in c of ~0.005 moves it by ~0.003).
TEST(ParticleExpected, BananaAroundARangeSensor) {
  std::mt19937_64 rng(53);
  const TargetBelief banana = Banana(rng, 4000);
  const Sensor a = Range({0, 0}, 0.1);
  const double c = 0.5 * (1 + 3 * std::sqrt(3.0) / (4 * kPi));
  const std::optional<Mat2> averaged =
      ParticleAveragedInformation(a, banana.particles, banana.weights);
  ASSERT_TRUE(averaged);
  // Monte-Carlo: the standard deviation of cos^2 phi is < 0.35, so each
  // entry of E[u u^T] is within 4 * 0.35 / sqrt(4000) ~ 0.022 of its value.
  ExpectMatrixNear(Mat2(Eigen::Vector2d(c, 1 - c).asDiagonal()), *averaged * 0.01, 0.025);

  for (CovarianceFunctional functional : {CovarianceFunctional::kDeterminant}) {
    const std::unique_ptr<ErrorMetric> particle = MakeParticleExpectedMetric(functional);
    const std::unique_ptr<ErrorMetric> at_mean = MakeExpectedPosteriorMetric(functional);
    const Sensor behind = Range({-1000, 0}, 0.1);
    const double parallel_mean = Rate(*at_mean, a, behind, banana);
    const double parallel_cloud = Rate(*particle, a, behind, banana);
    EXPECT_LT(parallel_cloud, parallel_mean / 100) << parallel_cloud << " vs " << parallel_mean;

    const Sensor below = Range({banana.mean.x(), -1000}, 0.1);
    const double perpendicular_mean = Rate(*at_mean, a, below, banana);
    const double perpendicular_cloud = Rate(*particle, a, below, banana);
    EXPECT_GT(perpendicular_cloud, perpendicular_mean);
    EXPECT_NEAR(perpendicular_cloud / perpendicular_mean, 1 / (c * (2 - c)), 0.02);
  }
}

TEST(ParticleExpected, DegenerateIsInfiniteNeverNan) {
  for (CovarianceFunctional functional : kFunctionals) {
    const std::unique_ptr<ErrorMetric> metric = MakeParticleExpectedMetric(functional);
    // Every particle at sensor a: a has no defined measurement.
    const TargetBelief at_a = Cloud({{0, 0}, {0, 0}}, Mat2::Identity());
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({5, 5}), at_a));
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Range({5, 5}), at_a));
    // ... but one particle elsewhere is enough, and nothing is NaN.
    const TargetBelief mostly_at_a = Cloud({{0, 0}, {0, 0}, {3, 4}}, Mat2::Identity());
    EXPECT_TRUE(std::isfinite(Rate(*metric, Range({0, 0}), Range({5, 0}), mostly_at_a)));
    // Particles beyond double range: the sample covariance overflows.
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({5, 5}), Cloud({{1e300, 0}, {-1e300, 0}})));
    // A mean at a sensor and no particles: the fallback's +inf.
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({5, 5}), At({0, 0}, Mat2::Identity())));
    // A collinear cloud on the line through two range sensors, no covariance:
    // the prior has zero variance across the line (warning 3), so y is known
    // and the pair fixes x: finite, determinant exactly 0.
    const TargetBelief on_line = Cloud({{1, 0}, {2, 0}, {3, 0}});
    const double collinear = Rate(*metric, Range({-5, 0}), Range({9, 0}), on_line);
    EXPECT_TRUE(std::isfinite(collinear)) << collinear;
    if (functional == CovarianceFunctional::kDeterminant) {
      EXPECT_EQ(collinear, 0.0);
    }
  }
}

TEST(ParticleExpected, RejectsMismatchedWeights) {
  TargetBelief belief = ThreeOnAnArc();
  belief.weights.resize(2);
  EXPECT_THROW(Rate(*MakeParticleExpectedMetric(), Range({0, 0}), Range({9, 0}), belief),
               InvariantError);
}

// ---------------------------------------------------------------------------
// The conformance kit over the new metrics, on the kit's random scene with
// particle clouds added: beliefs 0, 1, 3, 4, 6, ... get 40 particles (random
// weights, 0.3 m spread), the others keep none (the fallback). Belief 0's
// mean is at sensor 0, so its cloud gets a particle exactly there; belief 3's
// cloud is entirely at sensor 5.
foa::testing::MetricConformanceCase ConformanceCaseWithParticles() {
  foa::testing::MetricConformanceCase instance =
      foa::testing::RandomMetricConformanceCase(14, 12, /*seed=*/42);
  std::mt19937_64 rng(43);
  for (std::size_t t = 0; t < instance.beliefs.size(); ++t) {
    if (t % 3 == 2) continue;
    TargetBelief& belief = instance.beliefs[t];
    belief.particles.resize(2, 40);
    belief.weights.resize(40);
    for (int p = 0; p < 40; ++p) {
      belief.particles.col(p) = belief.mean + 0.3 * Vec2(StandardNormal(rng), StandardNormal(rng));
      belief.weights[p] = Uniform01(rng);
    }
    belief.weights /= belief.weights.sum();
  }
  instance.beliefs[0].particles.col(0) = instance.scene.sensors[0].position;
  instance.beliefs[3].particles = instance.scene.sensors[5].position.replicate(1, 40);
  return instance;
}

class CovarianceMetricConformance : public ::testing::TestWithParam<NamedMetric> {};

TEST_P(CovarianceMetricConformance, RandomSceneWithParticles) {
  const std::unique_ptr<ErrorMetric> metric = GetParam().make();
  const foa::testing::MetricConformanceCase instance = ConformanceCaseWithParticles();
  for (const TargetBelief& belief : instance.beliefs) ASSERT_TRUE(belief.IsValid(nullptr));
  foa::testing::ExpectMetricConformance(*metric, instance.scene, instance.beliefs);
}

TEST_P(CovarianceMetricConformance, FartherIsWorse) {
  // Range pair (-1, 0), (1, 0); the target (and a small cloud around it)
  // climbs the bisector: the lines of sight close, to parallel at (3, 0).
  const std::unique_ptr<ErrorMetric> metric = GetParam().make();
  std::vector<foa::testing::PairGeometry> worse;
  for (const Vec2& mean : {Vec2(0, 1), Vec2(0, 3), Vec2(0, 10), Vec2(3, 0)}) {
    TargetBelief belief =
        Cloud({mean + Vec2(0.01, 0), mean - Vec2(0.01, 0)}, 100 * Mat2::Identity());
    belief.mean = mean;
    worse.push_back({Range({-1, 0}), Range({1, 0}), belief});
  }
  foa::testing::ExpectErrorGrowsAsGeometryWorsens(*metric, worse);
}

INSTANTIATE_TEST_SUITE_P(
    Builtins, CovarianceMetricConformance,
    ::testing::Values(
        NamedMetric{"expected_posterior",
                    [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kDeterminant); }},
        NamedMetric{"expected_posterior_trace",
                    [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kTrace); }},
        NamedMetric{
            "expected_posterior_max_eig",
            [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kMaxEigenvalue); }},
        NamedMetric{"particle_expected",
                    [] { return MakeParticleExpectedMetric(CovarianceFunctional::kDeterminant); }},
        NamedMetric{"particle_expected_trace",
                    [] { return MakeParticleExpectedMetric(CovarianceFunctional::kTrace); }},
        NamedMetric{
            "particle_expected_max_eig",
            [] { return MakeParticleExpectedMetric(CovarianceFunctional::kMaxEigenvalue); }}),
    [](const ::testing::TestParamInfo<NamedMetric>& info) { return info.param.name; });

}  // namespace
}  // namespace foa::plugins
