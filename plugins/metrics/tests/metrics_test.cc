// The built-in error metrics, the shared measurement-information functions and the
// posterior-covariance adapter: hand-computed values, a finite-difference
// oracle, the degenerate cases, and the conformance kit over all of them.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "foa/error_metric.h"
#include "foa/measurement_information.h"
#include "foa/plugins/metrics/bearing_gdop_metric.h"
#include "foa/plugins/metrics/posterior_metrics.h"
#include "foa/plugins/metrics/range_gdop_metric.h"
#include "foa/plugins/metrics/stereo_metric.h"
#include "foa/posterior_covariance_metric.h"
#include "foa/testing/metric_conformance.h"
#include "foa/testing/random_instances.h"
#include "plugins/metric_test_utils.h"

namespace foa::plugins {
namespace {

using foa::testing::Uniform01;
using metric_testing::At;
using metric_testing::Bearing;
using metric_testing::ExpectInfinite;
using metric_testing::NamedMetric;
using metric_testing::Range;
using metric_testing::Rate;

void ExpectMatrixNear(const Mat2& expected, const Mat2& actual, double tolerance) {
  EXPECT_TRUE(actual.isApprox(expected, tolerance) ||
              (actual - expected).cwiseAbs().maxCoeff() <= tolerance)
      << "expected\n"
      << expected << "\nactual\n"
      << actual;
}

// ---------------------------------------------------------------------------
// The finite-difference oracle: h(x) differentiated numerically, the
// information summed and inverted by Eigen, with the prior in information form.

double Measure(const Sensor& sensor, const Vec2& x) {
  const Vec2 d = x - sensor.position;
  return sensor.kind == SensorKind::kBearing ? std::atan2(d.y(), d.x()) : d.norm();
}

Eigen::RowVector2d NumericalJacobian(const Sensor& sensor, const Vec2& x) {
  constexpr double kStep = 1e-5;
  Eigen::RowVector2d jacobian;
  for (int i = 0; i < 2; ++i) {
    const Vec2 step = Vec2::Unit(i) * kStep;
    // Wrapped, so a bearing that crosses the branch cut still differences right.
    jacobian[i] = WrapAngle(Measure(sensor, x + step) - Measure(sensor, x - step)) / (2 * kStep);
  }
  return jacobian;
}

Mat2 NumericalInformation(const Sensor& sensor, const Vec2& x) {
  const Eigen::RowVector2d H = NumericalJacobian(sensor, x);
  return H.transpose() * H / (sensor.sigma * sensor.sigma);
}

Mat2 NumericalPosterior(const Sensor& a, const Sensor& b, const TargetBelief& belief) {
  Mat2 information = NumericalInformation(a, belief.mean) + NumericalInformation(b, belief.mean);
  if (belief.covariance) information += belief.covariance->inverse();
  return information.inverse();
}

// A seeded well-conditioned pair and target: sensors at least 1 m from the
// target, lines of sight at least ~6 degrees from parallel.
struct RandomPair {
  Sensor a;
  Sensor b;
  TargetBelief belief;
};

RandomPair DrawPair(std::mt19937_64& rng, bool with_prior) {
  auto point = [&rng] { return Vec2(10 * Uniform01(rng), 10 * Uniform01(rng)); };
  auto sensor = [&](const Vec2& position) {
    return Uniform01(rng) < 0.5 ? Bearing(position, 0.005 + 0.02 * Uniform01(rng))
                                : Range(position, 0.1 + Uniform01(rng));
  };
  for (;;) {
    RandomPair pair{sensor(point()), sensor(point()), At(point())};
    const Vec2& k = pair.belief.mean;
    if ((pair.a.position - k).norm() < 1 || (pair.b.position - k).norm() < 1) continue;
    if (SineOfAngle(pair.a.position, k, pair.b.position) < 0.1) continue;
    if (with_prior) {
      Mat2 lower;
      lower << 0.2 + Uniform01(rng), 0, Uniform01(rng) - 0.5, 0.2 + Uniform01(rng);
      pair.belief.covariance = lower * lower.transpose();
    }
    return pair;
  }
}

// ---------------------------------------------------------------------------
// MeasurementInformation, PosteriorCovariance, SineOfAngle.

TEST(MeasurementInformation, BearingIsAcrossTheLineOfSight) {
  // Target at (3, 4) from (0, 0): r = 5, u = (0.6, 0.8), u_perp = (-0.8, 0.6);
  // sigma = 0.1: 1 / (sigma^2 r^2) = 1 / 0.25 = 4, so
  // I = 4 [0.64 -0.48; -0.48 0.36].
  const std::optional<Mat2> information = MeasurementInformation(Bearing({0, 0}, 0.1), {3, 4});
  ASSERT_TRUE(information);
  Mat2 expected;
  expected << 2.56, -1.92, -1.92, 1.44;
  ExpectMatrixNear(expected, *information, 1e-12);
}

TEST(MeasurementInformation, RangeIsAlongTheLineOfSight) {
  // u = (0.6, 0.8), sigma = 0.5: I = u u^T / 0.25 = 4 [0.36 0.48; 0.48 0.64].
  const std::optional<Mat2> information = MeasurementInformation(Range({0, 0}, 0.5), {3, 4});
  ASSERT_TRUE(information);
  Mat2 expected;
  expected << 1.44, 1.92, 1.92, 2.56;
  ExpectMatrixNear(expected, *information, 1e-12);
}

TEST(MeasurementInformation, MatchesFiniteDifferenceJacobian) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const RandomPair pair = DrawPair(rng, /*with_prior=*/false);
    const std::optional<Mat2> information = MeasurementInformation(pair.a, pair.belief.mean);
    ASSERT_TRUE(information);
    const Mat2 numerical = NumericalInformation(pair.a, pair.belief.mean);
    ExpectMatrixNear(numerical, *information, 1e-6 * numerical.norm());
  }
}

TEST(MeasurementInformation, UndefinedAtTheSensorOrOnOverflow) {
  EXPECT_FALSE(MeasurementInformation(Bearing({1, 2}), {1, 2}));
  EXPECT_FALSE(MeasurementInformation(Range({1, 2}), {1, 2}));
  // sigma = 1e-200: 1 / sigma^2 overflows.
  EXPECT_FALSE(MeasurementInformation(Bearing({0, 0}, 1e-200), {3, 4}));
  EXPECT_FALSE(MeasurementInformation(Range({0, 0}, 1e-200), {3, 4}));
}

TEST(PosteriorCovariance, NoPriorInvertsTheInformation) {
  Mat2 information;
  information << 2, 0, 0, 4;
  const std::optional<Mat2> posterior = PosteriorCovariance(std::nullopt, information);
  ASSERT_TRUE(posterior);
  ExpectMatrixNear(Mat2(Eigen::Vector2d(0.5, 0.25).asDiagonal()), *posterior, 1e-15);
  // Rank 1 (one direction unobserved) and zero: unbounded.
  EXPECT_FALSE(PosteriorCovariance(std::nullopt, Vec2(1, 2) * Vec2(1, 2).transpose()));
  EXPECT_FALSE(PosteriorCovariance(std::nullopt, Mat2::Zero()));
}

TEST(PosteriorCovariance, FusesThePrior) {
  // P0 = diag(1, 4), I = Id: P = (diag(1, 0.25) + Id)^-1 = diag(0.5, 0.8).
  const std::optional<Mat2> posterior =
      PosteriorCovariance(Mat2(Eigen::Vector2d(1, 4).asDiagonal()), Mat2::Identity());
  ASSERT_TRUE(posterior);
  ExpectMatrixNear(Mat2(Eigen::Vector2d(0.5, 0.8).asDiagonal()), *posterior, 1e-15);
}

TEST(PosteriorCovariance, SingularPriorKeepsItsExactDirection) {
  // P0 = diag(0, 4): x is known exactly. With I = Id,
  // (Id + P0 I)^-1 P0 = diag(1, 5)^-1 diag(0, 4) = diag(0, 0.8).
  const std::optional<Mat2> posterior =
      PosteriorCovariance(Mat2(Eigen::Vector2d(0, 4).asDiagonal()), Mat2::Identity());
  ASSERT_TRUE(posterior);
  ExpectMatrixNear(Mat2(Eigen::Vector2d(0, 0.8).asDiagonal()), *posterior, 1e-15);
  // A zero prior stays zero, whatever the measurements.
  const std::optional<Mat2> known = PosteriorCovariance(Mat2::Zero(), Mat2::Identity());
  ASSERT_TRUE(known);
  EXPECT_EQ(*known, Mat2::Zero());
}

TEST(PosteriorCovariance, MatchesInformationFormOnRandomPriors) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const RandomPair pair = DrawPair(rng, /*with_prior=*/true);
    const Mat2 information = *MeasurementInformation(pair.a, pair.belief.mean) +
                             *MeasurementInformation(pair.b, pair.belief.mean);
    const Mat2 expected = (pair.belief.covariance->inverse() + information).inverse();
    const std::optional<Mat2> posterior = PosteriorCovariance(pair.belief.covariance, information);
    ASSERT_TRUE(posterior);
    ExpectMatrixNear(expected, *posterior, 1e-10 * expected.norm());
    EXPECT_EQ((*posterior)(0, 1), (*posterior)(1, 0));
  }
}

TEST(SineOfAngle, ExactAngles) {
  // From k = (2, 2) the rays to (0, 0) and (4, 0) are (-2, -2) and (2, -2):
  // perpendicular.
  EXPECT_DOUBLE_EQ(SineOfAngle({0, 0}, {2, 2}, {4, 0}), 1.0);
  // From k = (0, 0), rays along (1, 0) and (1, 1): 45 degrees.
  EXPECT_DOUBLE_EQ(SineOfAngle({1, 0}, {0, 0}, {1, 1}), std::sqrt(0.5));
  // An equilateral triangle (0, 0), (4, 0), (2, 2 sqrt 3): 60 degrees.
  EXPECT_DOUBLE_EQ(SineOfAngle({0, 0}, {2, 2 * std::sqrt(3.0)}, {4, 0}), std::sqrt(3.0) / 2);
  // Obtuse: from (0, 0) rays (1, 0) and (-1, 1), 135 degrees, sin = sqrt(1/2).
  EXPECT_DOUBLE_EQ(SineOfAngle({1, 0}, {0, 0}, {-1, 1}), std::sqrt(0.5));
}

TEST(SineOfAngle, ZeroWhenDegenerate) {
  EXPECT_EQ(SineOfAngle({0, 0}, {8, 0}, {4, 0}), 0.0);               // k beyond both, 0 degrees
  EXPECT_EQ(SineOfAngle({0, 0}, {2, 0}, {4, 0}), 0.0);               // k between, 180 degrees
  EXPECT_EQ(SineOfAngle({0, 0}, {0, 0}, {4, 0}), 0.0);               // k at a
  EXPECT_EQ(SineOfAngle({0, 0}, {1, 1}, {0, 0}), 0.0);               // a == b
  EXPECT_EQ(SineOfAngle({1e300, 0}, {-1e300, 1}, {0, 1e300}), 0.0);  // overflow
}

TEST(SineOfAngle, BitwiseSymmetric) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec2 a(Uniform01(rng), Uniform01(rng)), k(Uniform01(rng), Uniform01(rng)),
        b(Uniform01(rng), Uniform01(rng));
    EXPECT_EQ(SineOfAngle(a, k, b), SineOfAngle(b, k, a));
  }
}

// ---------------------------------------------------------------------------
// StereoMetric.

TEST(StereoMetric, DepthOverBaseline) {
  // Cameras (0, 0), (4, 0), target (2, 3): Z = 3, b = 4.
  const Sensor a = Bearing({0, 0}), b = Bearing({4, 0});
  EXPECT_DOUBLE_EQ(StereoMetric(1).PairError(a, b, At({2, 3})), 0.75);  // 3 / 4
  EXPECT_DOUBLE_EQ(StereoMetric(2).PairError(a, b, At({2, 3})), 2.25);  // 9 / 4
  // Z is the distance to the line, not to the cameras: (7, -3) has Z = 3 too.
  EXPECT_DOUBLE_EQ(StereoMetric(1).PairError(a, b, At({7, -3})), 0.75);
}

TEST(StereoMetric, TiltedBaseline) {
  // Cameras (0, 0), (3, 4): b = 5. Target (4, -3): Cross((3, 4), (4, -3)) =
  // 3 (-3) - 4 4 = -25, so Z = 25 / 5 = 5: Z / b = 1, Z^2 / b = 5.
  const Sensor a = Bearing({0, 0}), b = Bearing({3, 4});
  EXPECT_DOUBLE_EQ(StereoMetric(1).PairError(a, b, At({4, -3})), 1.0);
  EXPECT_DOUBLE_EQ(StereoMetric(2).PairError(a, b, At({4, -3})), 5.0);
}

TEST(StereoMetric, DegenerateIsInfinite) {
  for (int power : {1, 2}) {
    const StereoMetric metric(power);
    ExpectInfinite(metric.PairError(Bearing({1, 1}), Bearing({1, 1}), At({2, 3})));  // b == 0
    ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({8, 0})));  // Z == 0
    ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({2, 0})));  // between
    ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({0, 0})));  // at a
    ExpectInfinite(metric.PairError(Bearing({0, 0}), Range({4, 0}), At({2, 3})));
    ExpectInfinite(metric.PairError(Range({0, 0}), Range({4, 0}), At({2, 3})));
    // Cross overflows: (1e300 - 0)^2 is inf.
    ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({1e300, 0}), At({0, 1e300})));
  }
}

TEST(StereoMetric, RejectsOtherDepthPowers) {
  EXPECT_THROW(StereoMetric(0), InvariantError);
  EXPECT_THROW(StereoMetric(3), InvariantError);
}

TEST(StereoMetric, IsOptimisticNearTheLineWhereBearingGdopIsNot) {
  // The paper's clearance assumption (Z > delta) matters: at (2, 0.001) the
  // lines of sight are almost parallel, yet Z / b = 0.001 / 4 rates it better
  // than (2, 3). bearing-gdop sees it: there r_a r_b ~ 4 and sin ~ 0.001, so
  // ~ 4000 sigma^2, against 13 / (12 / 13) = 169 / 12 sigma^2 at (2, 3).
  const Sensor a = Bearing({0, 0}), b = Bearing({4, 0});
  const TargetBelief near_line = At({2, 0.001}), clear = At({2, 3});
  EXPECT_LT(StereoMetric(1).PairError(a, b, near_line), StereoMetric(1).PairError(a, b, clear));
  const BearingGdopMetric gdop;
  EXPECT_GT(gdop.PairError(a, b, near_line), 100 * gdop.PairError(a, b, clear));
  const double sigma_squared = Sensor::kDefaultBearingSigma * Sensor::kDefaultBearingSigma;
  EXPECT_NEAR(gdop.PairError(a, b, clear), sigma_squared * 169 / 12, 1e-12 * sigma_squared);
}

// ---------------------------------------------------------------------------
// RangeGdopMetric.

TEST(RangeGdopMetric, OneOverSine) {
  const RangeGdopMetric metric;
  const Sensor a = Range({0, 0}), b = Range({4, 0});
  EXPECT_DOUBLE_EQ(metric.PairError(a, b, At({2, 2})), 1.0);  // 90 degrees
  // Equilateral: 60 degrees, 1 / sin = 2 / sqrt 3.
  EXPECT_DOUBLE_EQ(metric.PairError(a, b, At({2, 2 * std::sqrt(3.0)})), 2 / std::sqrt(3.0));
  // From (0, 4): rays (0, -4) and (4, -4), 45 degrees: sqrt 2. Noise is ignored.
  EXPECT_DOUBLE_EQ(metric.PairError(Range({0, 0}, 0.1), Range({4, 0}, 7), At({0, 4})),
                   std::sqrt(2.0));
}

TEST(RangeGdopMetric, DegenerateIsInfinite) {
  const RangeGdopMetric metric;
  ExpectInfinite(metric.PairError(Range({0, 0}), Range({4, 0}), At({8, 0})));  // 0 degrees
  ExpectInfinite(metric.PairError(Range({0, 0}), Range({4, 0}), At({2, 0})));  // 180 degrees
  ExpectInfinite(metric.PairError(Range({0, 0}), Range({4, 0}), At({4, 0})));  // at b
  ExpectInfinite(metric.PairError(Range({1, 1}), Range({1, 1}), At({2, 3})));  // coincident
  ExpectInfinite(metric.PairError(Range({0, 0}), Bearing({4, 0}), At({2, 2})));
  ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({2, 2})));
}

// ---------------------------------------------------------------------------
// BearingGdopMetric.

TEST(BearingGdopMetric, ClosedForm) {
  const BearingGdopMetric metric;
  // (2, 2) from (0, 0) and (4, 0): r_a = r_b = 2 sqrt 2, sin = 1;
  // sigma_a sigma_b r_a r_b / sin = 0.01 * 0.02 * 8 = 1.6e-3.
  EXPECT_NEAR(metric.PairError(Bearing({0, 0}, 0.01), Bearing({4, 0}, 0.02), At({2, 2})), 1.6e-3,
              1e-17);
  // Equilateral, side 4: 1e-4 * 16 / (sqrt 3 / 2) = 3.2e-3 / sqrt 3.
  EXPECT_NEAR(
      metric.PairError(Bearing({0, 0}, 0.01), Bearing({4, 0}, 0.01), At({2, 2 * std::sqrt(3.0)})),
      3.2e-3 / std::sqrt(3.0), 1e-17);
}

TEST(BearingGdopMetric, DegenerateIsInfinite) {
  const BearingGdopMetric metric;
  ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({8, 0})));
  ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({2, 0})));
  ExpectInfinite(metric.PairError(Bearing({0, 0}), Bearing({4, 0}), At({0, 0})));  // at a
  ExpectInfinite(metric.PairError(Bearing({1, 1}), Bearing({1, 1}), At({2, 3})));  // coincident
  ExpectInfinite(metric.PairError(Bearing({0, 0}), Range({4, 0}), At({2, 2})));
  ExpectInfinite(metric.PairError(Range({0, 0}), Range({4, 0}), At({2, 2})));
  // r_a r_b sigma_a sigma_b overflows: 1e200 * 1e200.
  ExpectInfinite(metric.PairError(Bearing({0, 0}, 1), Bearing({2e200, 0}, 1), At({1e200, 1e200})));
}

TEST(BearingGdopMetric, IsSqrtOfPosteriorDeterminantWithoutPrior) {
  const BearingGdopMetric gdop;
  const std::unique_ptr<ErrorMetric> det = MakePosteriorDeterminantMetric();
  std::mt19937_64 rng(17);
  int compared = 0;
  while (compared < 100) {
    RandomPair pair = DrawPair(rng, /*with_prior=*/false);
    if (pair.a.kind != SensorKind::kBearing || pair.b.kind != SensorKind::kBearing) continue;
    const double expected = std::sqrt(Rate(*det, pair.a, pair.b, pair.belief));
    EXPECT_NEAR(Rate(gdop, pair.a, pair.b, pair.belief), expected, 1e-10 * expected);
    // and against the finite-difference oracle.
    const double numerical =
        std::sqrt(NumericalPosterior(pair.a, pair.b, pair.belief).determinant());
    EXPECT_NEAR(Rate(gdop, pair.a, pair.b, pair.belief), numerical, 1e-6 * numerical);
    ++compared;
  }
}

TEST(BearingGdopMetric, IgnoresThePrior) {
  const BearingGdopMetric metric;
  const Sensor a = Bearing({0, 0}), b = Bearing({4, 0});
  EXPECT_EQ(metric.PairError(a, b, At({2, 3})),
            metric.PairError(a, b, At({2, 3}, Mat2::Identity())));
}

// ---------------------------------------------------------------------------
// The posterior metrics.

TEST(PosteriorMetrics, RangePairHandComputed) {
  // Range sensors at (-5, 0) and (0, -5), sigma 1, target (0, 0): I_a =
  // diag(1, 0), I_b = diag(0, 1), so with no prior P = Id: det 1, trace 2.
  // With P0 = diag(1, 4): P = (diag(1, 0.25) + Id)^-1 = diag(0.5, 0.8):
  // det 0.4, trace 1.3.
  const std::unique_ptr<ErrorMetric> det = MakePosteriorDeterminantMetric();
  const std::unique_ptr<ErrorMetric> trace = MakePosteriorTraceMetric();
  const Sensor a = Range({-5, 0}), b = Range({0, -5});
  const TargetBelief no_prior = At({0, 0});
  const TargetBelief prior = At({0, 0}, Mat2(Eigen::Vector2d(1, 4).asDiagonal()));
  EXPECT_DOUBLE_EQ(Rate(*det, a, b, no_prior), 1.0);
  EXPECT_DOUBLE_EQ(Rate(*trace, a, b, no_prior), 2.0);
  EXPECT_DOUBLE_EQ(Rate(*det, a, b, prior), 0.4);
  EXPECT_DOUBLE_EQ(Rate(*trace, a, b, prior), 1.3);
}

TEST(PosteriorMetrics, MixedPairHandComputed) {
  // Camera (0, 0), sigma 0.1, and range sensor (0, 7), sigma 0.5, target
  // (0, 3). Parallel lines of sight, yet complementary: the bearing fixes x,
  // I_a = diag(1 / (0.01 * 9), 0); the range fixes y, I_b = diag(0, 4).
  // P = diag(0.09, 0.25): det 0.0225, trace 0.34.
  const Sensor camera = Bearing({0, 0}, 0.1), ranger = Range({0, 7}, 0.5);
  const TargetBelief target = At({0, 3});
  EXPECT_NEAR(Rate(*MakePosteriorDeterminantMetric(), camera, ranger, target), 0.0225, 1e-15);
  EXPECT_NEAR(Rate(*MakePosteriorTraceMetric(), camera, ranger, target), 0.34, 1e-15);
  // The single-kind metrics refuse the pair.
  ExpectInfinite(Rate(BearingGdopMetric(), camera, ranger, target));
  ExpectInfinite(Rate(RangeGdopMetric(), camera, ranger, target));
  ExpectInfinite(Rate(StereoMetric(1), camera, ranger, target));
}

TEST(PosteriorMetrics, MatchFiniteDifferenceOracle) {
  const std::unique_ptr<ErrorMetric> det = MakePosteriorDeterminantMetric();
  const std::unique_ptr<ErrorMetric> trace = MakePosteriorTraceMetric();
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomPair pair = DrawPair(rng, /*with_prior=*/trial % 2 == 1);
    const Mat2 numerical = NumericalPosterior(pair.a, pair.b, pair.belief);
    EXPECT_NEAR(Rate(*det, pair.a, pair.b, pair.belief), numerical.determinant(),
                1e-6 * numerical.determinant());
    EXPECT_NEAR(Rate(*trace, pair.a, pair.b, pair.belief), numerical.trace(),
                1e-6 * numerical.trace());
  }
}

TEST(PosteriorMetrics, PriorOnlyLowersTheError) {
  const std::unique_ptr<ErrorMetric> det = MakePosteriorDeterminantMetric();
  const std::unique_ptr<ErrorMetric> trace = MakePosteriorTraceMetric();
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 100; ++trial) {
    const RandomPair with = DrawPair(rng, /*with_prior=*/true);
    const TargetBelief without = At(with.belief.mean);
    // Information adds: P_post < P_measurements and P_post < P0 (Loewner).
    EXPECT_LT(Rate(*det, with.a, with.b, with.belief), Rate(*det, with.a, with.b, without));
    EXPECT_LT(Rate(*trace, with.a, with.b, with.belief), Rate(*trace, with.a, with.b, without));
    EXPECT_LT(Rate(*det, with.a, with.b, with.belief), with.belief.covariance->determinant());
    EXPECT_LT(Rate(*trace, with.a, with.b, with.belief), with.belief.covariance->trace());
  }
}

TEST(PosteriorMetrics, DegenerateIsInfiniteWithoutPrior) {
  for (const auto& metric : {MakePosteriorDeterminantMetric(), MakePosteriorTraceMetric()}) {
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Bearing({4, 0}), At({8, 0})));  // on the line
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Bearing({4, 0}), At({2, 0})));  // between
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({4, 0}), At({8, 0})));
    ExpectInfinite(Rate(*metric, Range({1, 1}), Range({1, 1}), At({2, 3})));  // coincident
    ExpectInfinite(Rate(*metric, Bearing({1, 1}), Bearing({1, 1}), At({2, 3})));
    // A camera and a range sensor on one line: the bearing's information is
    // across it, the range's along it, so only the at-a-sensor case is lost.
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Range({4, 0}), At({0, 0})));
    ExpectInfinite(Rate(*metric, Bearing({0, 0}), Range({4, 0}), At({4, 0})));
    // At a sensor even a prior does not help: the measurement is undefined.
    ExpectInfinite(Rate(*metric, Range({0, 0}), Range({4, 0}), At({0, 0}, Mat2::Identity())));
  }
}

TEST(PosteriorMetrics, PriorResolvesParallelLinesOfSight) {
  // Range sensors (-5, 0), (5, 0), sigma 1, target (0, 0): I = diag(2, 0).
  // With P0 = diag(1, 4): P = diag(1 / 3, 4): det 4 / 3, trace 13 / 3.
  const Sensor a = Range({-5, 0}), b = Range({5, 0});
  const TargetBelief prior = At({0, 0}, Mat2(Eigen::Vector2d(1, 4).asDiagonal()));
  EXPECT_DOUBLE_EQ(Rate(*MakePosteriorDeterminantMetric(), a, b, prior), 4.0 / 3);
  EXPECT_DOUBLE_EQ(Rate(*MakePosteriorTraceMetric(), a, b, prior), 13.0 / 3);
  // A singular prior P0 = diag(0, 4) and the same pair: x is known, y is
  // unobserved by the ranges, so P = diag(0, 4): det 0, trace 4.
  const TargetBelief singular = At({0, 0}, Mat2(Eigen::Vector2d(0, 4).asDiagonal()));
  EXPECT_EQ(Rate(*MakePosteriorDeterminantMetric(), a, b, singular), 0.0);
  EXPECT_DOUBLE_EQ(Rate(*MakePosteriorTraceMetric(), a, b, singular), 4.0);
  // A known position (zero covariance) has zero error.
  EXPECT_EQ(Rate(*MakePosteriorTraceMetric(), a, b, At({0, 0}, Mat2::Zero())), 0.0);
}

TEST(PosteriorCovarianceMetric, WrapsAUserFunctional) {
  // The header's example: the largest eigenvalue. For the mixed pair above,
  // P = diag(0.09, 0.25): 0.25.
  auto largest = [](const Mat2& P) {
    return Eigen::SelfAdjointEigenSolver<Mat2>(P).eigenvalues().maxCoeff();
  };
  const PosteriorCovarianceMetric metric(largest);
  EXPECT_NEAR(Rate(metric, Bearing({0, 0}, 0.1), Range({0, 7}, 0.5), At({0, 3})), 0.25, 1e-15);
  ExpectInfinite(Rate(metric, Bearing({0, 0}), Bearing({4, 0}), At({8, 0})));
}

// ---------------------------------------------------------------------------
// "Larger for worse geometry", through ExpectErrorGrowsAsGeometryWorsens.

TEST(MetricsGrowAsGeometryWorsens, StereoWithDepth) {
  // Farther from the cameras' line: Z = 1, 3, 9.
  std::vector<foa::testing::PairGeometry> worse;
  for (double z : {1.0, 3.0, 9.0}) worse.push_back({Bearing({0, 0}), Bearing({4, 0}), At({2, z})});
  foa::testing::ExpectErrorGrowsAsGeometryWorsens(StereoMetric(1), worse);
  foa::testing::ExpectErrorGrowsAsGeometryWorsens(StereoMetric(2), worse);
}

TEST(MetricsGrowAsGeometryWorsens, AngleNarrowsFromRightAngle) {
  // Sensors (-1, 0), (1, 0); the target climbs the perpendicular bisector
  // from (0, 1) (90 degrees) to (0, 100); the last is on the line (+inf).
  for (SensorKind kind : {SensorKind::kBearing, SensorKind::kRange}) {
    auto sensor = [kind](const Vec2& p) {
      return kind == SensorKind::kBearing ? Bearing(p) : Range(p);
    };
    std::vector<foa::testing::PairGeometry> worse;
    for (double y : {1.0, 2.0, 5.0, 100.0})
      worse.push_back({sensor({-1, 0}), sensor({1, 0}), At({0, y})});
    worse.push_back({sensor({-1, 0}), sensor({1, 0}), At({3, 0})});
    if (kind == SensorKind::kRange) {
      foa::testing::ExpectErrorGrowsAsGeometryWorsens(RangeGdopMetric(), worse);
    } else {
      foa::testing::ExpectErrorGrowsAsGeometryWorsens(BearingGdopMetric(), worse);
    }
    foa::testing::ExpectErrorGrowsAsGeometryWorsens(*MakePosteriorDeterminantMetric(), worse);
    foa::testing::ExpectErrorGrowsAsGeometryWorsens(*MakePosteriorTraceMetric(), worse);
  }
}

// ---------------------------------------------------------------------------
// The conformance kit over every built-in metric (and the header example).

class MetricConformance : public ::testing::TestWithParam<NamedMetric> {};

TEST_P(MetricConformance, RandomScene) {
  const std::unique_ptr<ErrorMetric> metric = GetParam().make();
  const foa::testing::MetricConformanceCase instance =
      foa::testing::RandomMetricConformanceCase(14, 12, /*seed=*/42);
  foa::testing::ExpectMetricConformance(*metric, instance.scene, instance.beliefs);
}

struct LargestEigenvalue {
  double operator()(const Mat2& P) const {
    return Eigen::SelfAdjointEigenSolver<Mat2>(P).eigenvalues().maxCoeff();
  }
};

INSTANTIATE_TEST_SUITE_P(
    Builtins, MetricConformance,
    ::testing::Values(
        NamedMetric{"stereo_z_over_b", [] { return std::make_unique<StereoMetric>(1); }},
        NamedMetric{"stereo_z2_over_b", [] { return std::make_unique<StereoMetric>(2); }},
        NamedMetric{"range_gdop", [] { return std::make_unique<RangeGdopMetric>(); }},
        NamedMetric{"bearing_gdop", [] { return std::make_unique<BearingGdopMetric>(); }},
        NamedMetric{"posterior_det", [] { return MakePosteriorDeterminantMetric(); }},
        NamedMetric{"posterior_trace", [] { return MakePosteriorTraceMetric(); }},
        NamedMetric{
            "posterior_max_eigenvalue",
            [] { return std::make_unique<PosteriorCovarianceMetric<LargestEigenvalue>>(); }}),
    [](const ::testing::TestParamInfo<NamedMetric>& info) { return info.param.name; });

TEST(MetricConformanceCase, PlantsDegenerateGeometry) {
  const foa::testing::MetricConformanceCase instance =
      foa::testing::RandomMetricConformanceCase(14, 12, /*seed=*/42);
  const std::vector<Sensor>& sensors = instance.scene.sensors;
  EXPECT_EQ(sensors[0].position, sensors[1].position);
  EXPECT_EQ(instance.beliefs[0].mean, sensors[0].position);
  EXPECT_EQ(Cross(sensors[3].position - sensors[2].position,
                  instance.beliefs[1].mean - sensors[2].position),
            0.0);
  for (const TargetBelief& belief : instance.beliefs) EXPECT_TRUE(belief.IsValid(nullptr));
  for (const Sensor& sensor : sensors) EXPECT_TRUE(sensor.IsValid(nullptr));
}

// The kit must fail broken metrics. Each runs the kit under a fake reporter
// and returns the failure messages it produced.
std::vector<std::string> KitFailures(const ErrorMetric& metric) {
  const foa::testing::MetricConformanceCase instance =
      foa::testing::RandomMetricConformanceCase(6, 4, /*seed=*/7);
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    foa::testing::ExpectMetricConformance(metric, instance.scene, instance.beliefs);
  }
  std::vector<std::string> messages;
  for (int i = 0; i < results.size(); ++i)
    messages.push_back(results.GetTestPartResult(i).message());
  return messages;
}

bool AnyContains(const std::vector<std::string>& messages, const std::string& text) {
  for (const std::string& message : messages) {
    if (message.find(text) != std::string::npos) return true;
  }
  return false;
}

// Rates by the first sensor only: not symmetric.
class FirstSensorMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor&, const TargetBelief&) const override {
    return std::abs(a.position.x());
  }
};

// NaN for every pair.
class NanMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor&, const Sensor&, const TargetBelief&) const override {
    return std::nan("");
  }
};

// Rates by the position in the call instead of by the sensor index.
class PositionalMetric : public ErrorMetric {
 public:
  void EvaluatePairs(const Scene& scene, const TargetBelief&, std::span<const int> sensors,
                     std::span<double> errors) const override {
    std::size_t next = 0;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      for (std::size_t j = i + 1; j < sensors.size(); ++j) {
        errors[next++] = std::abs(scene.sensors[i].position.x() + scene.sensors[j].position.x());
      }
    }
  }
};

TEST(MetricConformanceKit, PassesABuiltinMetricSilently) {
  EXPECT_TRUE(KitFailures(BearingGdopMetric()).empty());
}

TEST(MetricConformanceKit, CatchesAsymmetry) {
  const std::vector<std::string> failures = KitFailures(FirstSensorMetric());
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_TRUE(AnyContains(failures, "symmetry")) << failures[0];
}

TEST(MetricConformanceKit, CatchesNan) {
  EXPECT_TRUE(AnyContains(KitFailures(NanMetric()), "range"));
}

TEST(MetricConformanceKit, CatchesMixedUpPairs) {
  const std::vector<std::string> failures = KitFailures(PositionalMetric());
  EXPECT_TRUE(AnyContains(failures, "single pair"));
  EXPECT_TRUE(AnyContains(failures, "subset"));
}

TEST(MetricConformanceKit, CatchesErrorThatShrinksForWorseGeometry) {
  // Z / b falls towards the line, so listing a near-line target as worse fails.
  const foa::testing::PairGeometry best_to_worst[] = {
      {Bearing({0, 0}), Bearing({4, 0}), At({2, 3})},
      {Bearing({0, 0}), Bearing({4, 0}), At({2, 0.1})}};
  EXPECT_NONFATAL_FAILURE(
      foa::testing::ExpectErrorGrowsAsGeometryWorsens(StereoMetric(1), best_to_worst),
      "rates lower");
}

}  // namespace
}  // namespace foa::plugins
