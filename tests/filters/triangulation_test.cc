#include "foa/filters/triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/measurement_information.h"
#include "foa/testing/random_instances.h"

namespace foa::filters {
namespace {

using ::foa::testing::StandardNormal;
using ::foa::testing::Uniform01;
using Status = TriangulationStatus;

// The noise-free measurement of a target at `x`.
double Measure(const Sensor& sensor, const Vec2& x) {
  const Vec2 offset = x - sensor.position;
  return sensor.kind == SensorKind::kBearing ? std::atan2(offset.y(), offset.x()) : offset.norm();
}

Sensor Make(SensorKind kind, const Vec2& position, double sigma) {
  Sensor sensor =
      kind == SensorKind::kBearing ? Sensor::Bearing(position) : Sensor::Range(position);
  sensor.sigma = sigma;
  return sensor;
}

TriangulationOptions WithPrior(const Vec2& position) {
  TriangulationOptions options;
  options.prior_position = position;
  return options;
}

// Degenerate results: finite position, covariance +inf on the diagonal and
// 0 off it, never NaN.
void ExpectDegenerate(const TriangulationResult& result, Status status) {
  EXPECT_EQ(result.status, status) << result.BriefReport();
  EXPECT_FALSE(result.ok());
  EXPECT_TRUE(result.position.allFinite()) << result.BriefReport();
  EXPECT_FALSE(result.covariance.hasNaN()) << result.BriefReport();
  EXPECT_EQ(result.covariance(0, 0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(result.covariance(1, 1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(result.covariance(0, 1), 0.0);
  EXPECT_EQ(result.covariance(1, 0), 0.0);
}

void ExpectNear(const Vec2& actual, const Vec2& expected, double tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
}

void ExpectNear(const Mat2& actual, const Mat2& expected, double relative) {
  const double scale = expected.cwiseAbs().maxCoeff();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(actual(i, j), expected(i, j), relative * scale);
  }
}

TEST(TriangulateTest, BearingPairMatchesHandComputedCovariance) {
  // Cameras at (0,0) and (4,0), sigma 0.01, target (2,2): r = sqrt(8) each,
  // lines of sight at 90 degrees. u_perp_a = (-1,1)/sqrt2, u_perp_b =
  // (-1,-1)/sqrt2, each I = u_perp u_perp^T / (1e-4 * 8):
  // I_a = [[625,-625],[-625,625]], I_b = [[625,625],[625,625]], sum 1250 Id,
  // so P = 8e-4 Id and det P = (0.01^2 * 8 / sin 90)^2 = 6.4e-7.
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {4, 0}, 0.01);
  const TriangulationResult fix = Triangulate(a, kPi / 4, b, 3 * kPi / 4);
  ASSERT_TRUE(fix.ok()) << fix.BriefReport();
  ExpectNear(fix.position, Vec2(2, 2), 1e-12);
  ExpectNear(fix.covariance, 8e-4 * Mat2::Identity(), 1e-12);
  ASSERT_TRUE(fix.solver.has_value());
  EXPECT_LT(fix.solver->final_cost, 1e-20);  // an exact crossing zeroes both residuals
  EXPECT_TRUE(fix.solver->converged);
}

TEST(TriangulateTest, RangePairMatchesHandComputedCovariance) {
  // Rangers at (0,0) and (4,0), sigma 0.5, target (2,2): I = u u^T / 0.25 with
  // u_a = (1,1)/sqrt2, u_b = (-1,1)/sqrt2: I_a = [[2,2],[2,2]], I_b =
  // [[2,-2],[-2,2]], sum 4 Id, so P = 0.25 Id = (sigma^2 / sin 90) Id.
  const Sensor a = Make(SensorKind::kRange, {0, 0}, 0.5);
  const Sensor b = Make(SensorKind::kRange, {4, 0}, 0.5);
  const TriangulationResult fix =
      Triangulate(a, std::sqrt(8.0), b, std::sqrt(8.0), WithPrior({2, 1}));
  ASSERT_TRUE(fix.ok()) << fix.BriefReport();
  ExpectNear(fix.position, Vec2(2, 2), 1e-12);
  ExpectNear(fix.covariance, 0.25 * Mat2::Identity(), 1e-12);
}

TEST(TriangulateTest, MixedPairMatchesHandComputedCovarianceAndPicksByPrior) {
  // Camera at (0,0), sigma 0.01, bearing atan2(3,4) towards (4,3); ranger at
  // (4,0), sigma 0.5, range 3. The ray (0.8,0.6) t meets the circle where
  // t^2 - 6.4 t + 7 = 0: t = 3.2 +- 1.8, the points (4,3) and (1.12,0.84).
  // At (4,3): rows of the whitened Jacobian h_a = u_perp_a / (0.01 * 5) =
  // (-12,16), h_b = u_b / 0.5 = (0,2); J^T J = [[144,-192],[-192,260]],
  // det = 37440 - 36864 = 576, P = [[260,192],[192,144]] / 576.
  const Sensor camera = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor ranger = Make(SensorKind::kRange, {4, 0}, 0.5);
  const double bearing = std::atan2(3.0, 4.0);
  const TriangulationResult fix = Triangulate(camera, bearing, ranger, 3.0, WithPrior({4, 2.5}));
  ASSERT_TRUE(fix.ok()) << fix.BriefReport();
  ExpectNear(fix.position, Vec2(4, 3), 1e-12);
  Mat2 expected;
  expected << 260, 192, 192, 144;
  ExpectNear(fix.covariance, expected / 576, 1e-12);

  const TriangulationResult near = Triangulate(ranger, 3.0, camera, bearing, WithPrior({1, 1}));
  ASSERT_TRUE(near.ok()) << near.BriefReport();
  ExpectNear(near.position, Vec2(1.12, 0.84), 1e-12);

  ExpectDegenerate(Triangulate(camera, bearing, ranger, 3.0), Status::kAmbiguous);
}

// The determinant of the linearised covariance for each kind of pair, from
// Appendix A with theta the angle a-target-b: bearings
// (sigma_a sigma_b r_a r_b / sin theta)^2, ranges (sigma_a sigma_b / sin theta)^2,
// and a bearing a with a range b (sigma_a r_a sigma_b / cos theta)^2 (their
// whitened Jacobian rows u_perp_a / (sigma_a r_a) and u_b / sigma_b cross to
// -cos theta / (sigma_a r_a sigma_b)).
double ExpectedDeterminant(const Sensor& a, const Sensor& b, const Vec2& target) {
  const Vec2 to_a = a.position - target;
  const Vec2 to_b = b.position - target;
  const double r_a = to_a.norm();
  const double r_b = to_b.norm();
  const double sine = std::abs(Cross(to_a, to_b)) / (r_a * r_b);
  const double cosine = std::abs(to_a.dot(to_b)) / (r_a * r_b);
  double root;
  if (a.kind == SensorKind::kBearing && b.kind == SensorKind::kBearing) {
    root = a.sigma * b.sigma * r_a * r_b / sine;
  } else if (a.kind == SensorKind::kRange && b.kind == SensorKind::kRange) {
    root = a.sigma * b.sigma / sine;
  } else {
    const double bearing_r = a.kind == SensorKind::kBearing ? r_a : r_b;
    root = a.sigma * b.sigma * bearing_r / cosine;
  }
  return root * root;
}

TEST(TriangulateTest, RecoversKnownPointsExactlyWithAppendixACovariance) {
  std::mt19937_64 rng(2024);
  const SensorKind kinds[][2] = {{SensorKind::kBearing, SensorKind::kBearing},
                                 {SensorKind::kRange, SensorKind::kRange},
                                 {SensorKind::kBearing, SensorKind::kRange}};
  int checked = 0;
  for (const auto& kind : kinds) {
    for (int trial = 0; trial < 300; ++trial) {
      auto draw = [&rng] { return Vec2(10 * Uniform01(rng), 10 * Uniform01(rng)); };
      const Sensor a = Make(kind[0], draw(), 0.001 + 0.1 * Uniform01(rng));
      const Sensor b = Make(kind[1], draw(), 0.001 + 0.1 * Uniform01(rng));
      const Vec2 target = draw();
      const Vec2 to_a = a.position - target;
      const Vec2 to_b = b.position - target;
      const double cosine = to_a.dot(to_b) / (to_a.norm() * to_b.norm());
      // Well-conditioned geometry only: the sensors apart from the target
      // and each other, lines of sight neither nearly parallel nor (for a
      // mixed pair) nearly perpendicular.
      const bool mixed = kind[0] != kind[1];
      if (to_a.norm() < 0.5 || to_b.norm() < 0.5 || (a.position - b.position).norm() < 0.5 ||
          std::abs(cosine) > 0.98 || (mixed && std::abs(cosine) < 0.2)) {
        continue;
      }
      const double z_a = Measure(a, target);
      const double z_b = Measure(b, target);
      const TriangulationOptions options = WithPrior(target);
      const TriangulationResult fix = Triangulate(a, z_a, b, z_b, options);
      ASSERT_TRUE(fix.ok()) << fix.BriefReport();
      ExpectNear(fix.position, target, 1e-9);
      const double expected_det = ExpectedDeterminant(a, b, target);
      EXPECT_NEAR(fix.covariance.determinant(), expected_det, 1e-9 * expected_det);
      EXPECT_NEAR(fix.covariance(0, 1), fix.covariance(1, 0), 0.0);

      // Symmetric in the pair.
      const TriangulationResult swapped = Triangulate(b, z_b, a, z_a, options);
      ASSERT_TRUE(swapped.ok()) << swapped.BriefReport();
      ExpectNear(swapped.position, fix.position, 1e-9);
      ExpectNear(swapped.covariance, fix.covariance, 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);  // the filter keeps most draws
}

// Monte Carlo: triangulate `kTrials` noisy measurements of `target` and
// compare the spread of the estimates with the covariance reported for the
// noise-free measurements. The noise is small (position spread ~1e-2 m at
// ~8 m), so the linearisation is good to ~1e-3 relative, far inside the
// statistical tolerance: for Gaussian estimates the sample covariance S_ij
// of N draws has standard error sqrt((P_ii P_jj + P_ij^2) / N), and the
// sample mean sqrt(P_ii / N); each must lie within 4 of them.
void ExpectCovarianceMatchesSpread(const Sensor& a, const Sensor& b, const Vec2& target,
                                   std::uint64_t seed) {
  constexpr int kTrials = 2000;
  const TriangulationOptions options = WithPrior(target);  // picks the crossing only
  const TriangulationResult reference =
      Triangulate(a, Measure(a, target), b, Measure(b, target), options);
  ASSERT_TRUE(reference.ok()) << reference.BriefReport();
  const Mat2& P = reference.covariance;

  std::mt19937_64 rng(seed);
  std::vector<Vec2> estimates;
  estimates.reserve(kTrials);
  for (int trial = 0; trial < kTrials; ++trial) {
    const double z_a = Measure(a, target) + a.sigma * StandardNormal(rng);
    const double z_b = Measure(b, target) + b.sigma * StandardNormal(rng);
    const TriangulationResult fix = Triangulate(a, z_a, b, z_b, options);
    ASSERT_TRUE(fix.ok()) << fix.BriefReport();
    // Each trial's covariance, linearised at its own estimate, is nearly P.
    ExpectNear(fix.covariance, P, 0.02);
    estimates.push_back(fix.position);
  }
  Vec2 mean = Vec2::Zero();
  for (const Vec2& x : estimates) mean += x;
  mean /= kTrials;
  Mat2 sample = Mat2::Zero();
  for (const Vec2& x : estimates) sample += (x - mean) * (x - mean).transpose();
  sample /= kTrials - 1;

  double worst = 0.0;  // in standard errors
  for (int i = 0; i < 2; ++i) {
    const double mean_error = std::sqrt(P(i, i) / kTrials);
    EXPECT_NEAR(mean[i], target[i], 4 * mean_error);
    for (int j = 0; j < 2; ++j) {
      const double error = std::sqrt((P(i, i) * P(j, j) + P(i, j) * P(i, j)) / kTrials);
      EXPECT_NEAR(sample(i, j), P(i, j), 4 * error) << "entry " << i << j;
      worst = std::max(worst, std::abs(sample(i, j) - P(i, j)) / error);
    }
  }
  std::printf("  covariance vs Monte-Carlo spread: worst entry %.2f standard errors\n", worst);
}

TEST(TriangulateTest, BearingCovarianceMatchesMonteCarloSpread) {
  ExpectCovarianceMatchesSpread(Make(SensorKind::kBearing, {0, 0}, 1e-3),
                                Make(SensorKind::kBearing, {10, 0}, 2e-3), {4, 7}, 1);
}

TEST(TriangulateTest, RangeCovarianceMatchesMonteCarloSpread) {
  ExpectCovarianceMatchesSpread(Make(SensorKind::kRange, {0, 0}, 1e-2),
                                Make(SensorKind::kRange, {10, 0}, 2e-2), {4, 7}, 2);
}

TEST(TriangulateTest, MixedCovarianceMatchesMonteCarloSpread) {
  ExpectCovarianceMatchesSpread(Make(SensorKind::kBearing, {0, 0}, 1e-3),
                                Make(SensorKind::kRange, {10, 12}, 1e-2), {4, 7}, 3);
}

TEST(TriangulateTest, RangePairPicksTheIntersectionNearerThePrior) {
  // Circles about (0,0) and (4,0) through (1,3) cross there and at its
  // mirror image (1,-3).
  const Sensor a = Make(SensorKind::kRange, {0, 0}, 0.1);
  const Sensor b = Make(SensorKind::kRange, {4, 0}, 0.1);
  const double r_a = std::sqrt(10.0);  // |(1,3)|
  const double r_b = std::sqrt(18.0);  // |(-3,3)|
  ExpectNear(Triangulate(a, r_a, b, r_b, WithPrior({0, 1})).position, Vec2(1, 3), 1e-12);
  ExpectNear(Triangulate(a, r_a, b, r_b, WithPrior({3, -1})).position, Vec2(1, -3), 1e-12);
  ExpectNear(Triangulate(a, r_a, b, r_b, WithPrior({50, 0.1})).position, Vec2(1, 3), 1e-12);

  // No prior: ambiguous, the fallback position is the sensors' midpoint.
  const TriangulationResult ambiguous = Triangulate(a, r_a, b, r_b);
  ExpectDegenerate(ambiguous, Status::kAmbiguous);
  ExpectNear(ambiguous.position, Vec2(2, 0), 0.0);
  EXPECT_FALSE(ambiguous.solver.has_value());
}

TEST(TriangulateTest, ParallelBearingsAreDegenerate) {
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {0, 4}, 0.01);
  const TriangulationResult same = Triangulate(a, 0.3, b, 0.3);
  ExpectDegenerate(same, Status::kParallelBearings);
  ExpectNear(same.position, Vec2(0, 2), 0.0);  // the sensors' midpoint
  // With a prior position, that is the fallback.
  ExpectNear(Triangulate(a, 0.3, b, 0.3 + kTwoPi, WithPrior({5, 5})).position, Vec2(5, 5), 0.0);

  // A target on the line through the cameras: opposite bearings (sin(pi) is
  // 1.2e-16, not 0, so the closed form's tolerance is what catches it).
  const Sensor c = Make(SensorKind::kBearing, {4, 0}, 0.01);
  ExpectDegenerate(Triangulate(a, 0.0, c, kPi), Status::kParallelBearings);
}

TEST(TriangulateTest, NearlyParallelBearingsHaveSingularInformation) {
  // Cameras 1 m apart, target 1e7 m away: the lines of sight differ by 1e-7
  // rad, the crossing exists, but lambda_min / lambda_max of J^T J is about
  // (1e-7)^2 / 4, below the default 1e-12.
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {0, 1}, 0.01);
  const Vec2 target(1e7, 0.5);
  const TriangulationResult fix = Triangulate(a, Measure(a, target), b, Measure(b, target));
  ExpectDegenerate(fix, Status::kSingularInformation);
  ExpectNear(fix.position, target, 1e-3 * target.norm());
}

TEST(TriangulateTest, CoincidentSensorsAreDegenerateUnlessOneOfEachKind) {
  const Vec2 place(1, 1);
  ExpectDegenerate(Triangulate(Make(SensorKind::kBearing, place, 0.01), 0.0,
                               Make(SensorKind::kBearing, place, 0.01), 1.0),
                   Status::kCoincidentSensors);
  ExpectDegenerate(Triangulate(Make(SensorKind::kRange, place, 0.1), 2.0,
                               Make(SensorKind::kRange, place, 0.1), 3.0),
                   Status::kCoincidentSensors);
  // A camera and a rangefinder at one place: a polar fix, 2 m along +y.
  // h_a = (-1,0) / (0.01 * 2) = (-50,0), h_b = (0,1) / 0.1 = (0,10):
  // P = diag(1/2500, 1/100).
  const TriangulationResult polar = Triangulate(Make(SensorKind::kBearing, place, 0.01), kPi / 2,
                                                Make(SensorKind::kRange, place, 0.1), 2.0);
  ASSERT_TRUE(polar.ok()) << polar.BriefReport();
  ExpectNear(polar.position, Vec2(1, 3), 1e-12);
  Mat2 expected;
  expected << 1.0 / 2500, 0, 0, 1.0 / 100;
  ExpectNear(polar.covariance, expected, 1e-12);
}

TEST(TriangulateTest, RangeCirclesThatMissGiveTheLeastSquaresPoint) {
  // Apart: circles of radius 1 about (0,0) (sigma 1) and (4,0) (sigma 2).
  // On the line, the whitened cost (t-1)^2/1 + (3-t)^2/4 has derivative
  // 2(t-1) - (3-t)/2 = 0 at t = 7/5: nearer the more precise sensor's circle.
  const Sensor a = Make(SensorKind::kRange, {0, 0}, 1.0);
  const Sensor b = Make(SensorKind::kRange, {4, 0}, 2.0);
  const TriangulationResult apart = Triangulate(a, 1.0, b, 1.0);
  ExpectDegenerate(apart, Status::kNoIntersection);
  ExpectNear(apart.position, Vec2(1.4, 0), 1e-9);
  ASSERT_TRUE(apart.solver.has_value());
  // Cost 1/2 ((0.4)^2 / 1 + (1.6)^2 / 4) = 1/2 (0.16 + 0.64) = 0.4.
  EXPECT_NEAR(apart.solver->final_cost, 0.4, 1e-12);

  // Nested: radius 5 about (0,0) holds radius 1 about (1,0), equal sigmas.
  // At (3.5,0) the residuals are 3.5 - 5 = -1.5 and 2.5 - 1 = +1.5: balanced.
  const Sensor c = Make(SensorKind::kRange, {0, 0}, 0.3);
  const Sensor d = Make(SensorKind::kRange, {1, 0}, 0.3);
  ExpectNear(Triangulate(c, 5.0, d, 1.0).position, Vec2(3.5, 0), 1e-9);
  ExpectNear(Triangulate(d, 1.0, c, 5.0).position, Vec2(3.5, 0), 1e-9);
  // Radius 5 about (1,0) holds radius 1 about the origin: the gap lies beyond
  // the origin, between (-4,0) and (-1,0); at its middle the residuals are
  // 3.5 - 5 = -1.5 and 2.5 - 1 = +1.5 again.
  ExpectNear(Triangulate(d, 5.0, c, 1.0).position, Vec2(-2.5, 0), 1e-9);
}

TEST(TriangulateTest, MeasurementsThatDoNotMeetHaveNoIntersection) {
  // Rays from (0,0) at 135 degrees and from (4,0) at 45 degrees: their lines
  // cross at (2,-2), behind both cameras.
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {4, 0}, 0.01);
  const TriangulationResult diverging = Triangulate(a, 3 * kPi / 4, b, kPi / 4);
  ExpectDegenerate(diverging, Status::kNoIntersection);
  ExpectNear(diverging.position, Vec2(2, 0), 0.0);

  // The ray along +x from (0,0) misses the unit circle about (5,3), and the
  // one about (-5,0) lies behind it (the line meets it at t = -4 and -6).
  ExpectDegenerate(Triangulate(a, 0.0, Make(SensorKind::kRange, {5, 3}, 0.1), 1.0),
                   Status::kNoIntersection);
  ExpectDegenerate(Triangulate(a, 0.0, Make(SensorKind::kRange, {-5, 0}, 0.1), 1.0),
                   Status::kNoIntersection);
}

TEST(TriangulateTest, TangentMeasurementsHaveSingularInformation) {
  // Circles of radius 1 about (0,0) and 2 about (3,0) touch at (1,0): both
  // lines of sight lie along x there.
  const TriangulationResult circles = Triangulate(Make(SensorKind::kRange, {0, 0}, 0.1), 1.0,
                                                  Make(SensorKind::kRange, {3, 0}, 0.1), 2.0);
  ExpectDegenerate(circles, Status::kSingularInformation);
  ExpectNear(circles.position, Vec2(1, 0), 1e-12);

  // The ray along +x from (0,0) touches the unit circle about (5,1) at
  // (5,0): the bearing senses y there, and so does the range.
  const TriangulationResult ray = Triangulate(Make(SensorKind::kBearing, {0, 0}, 0.01), 0.0,
                                              Make(SensorKind::kRange, {5, 1}, 0.1), 1.0);
  ExpectDegenerate(ray, Status::kSingularInformation);
  ExpectNear(ray.position, Vec2(5, 0), 1e-12);
}

TEST(TriangulateTest, InvalidMeasurementsAreRejected) {
  const Sensor camera = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor ranger = Make(SensorKind::kRange, {4, 0}, 0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad_bearing : {nan, inf, -inf}) {
    ExpectDegenerate(Triangulate(camera, bad_bearing, ranger, 3.0, WithPrior({1, 2})),
                     Status::kInvalidMeasurement);
  }
  for (double bad_range : {nan, inf, 0.0, -1.0}) {
    ExpectDegenerate(Triangulate(camera, 0.5, ranger, bad_range), Status::kInvalidMeasurement);
  }
}

TEST(TriangulateTest, BearingsNearPlusMinusPiAreWrapped) {
  // Target (-10,0), straight behind the camera at (0,0) looking along +x:
  // its bearing is pi, the same direction as -pi and 3 pi.
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {-10, -10}, 0.01);
  for (double bearing : {kPi, -kPi, 3 * kPi, std::nextafter(kPi, 0.0)}) {
    const TriangulationResult fix = Triangulate(a, bearing, b, kPi / 2);
    ASSERT_TRUE(fix.ok()) << bearing << ": " << fix.BriefReport();
    ExpectNear(fix.position, Vec2(-10, 0), 1e-9);
  }
}

// Rotating the whole problem about the origin rotates the answer.
struct PairProblem {
  Sensor a, b;
  double z_a, z_b;
  TriangulationOptions options;
};

PairProblem Rotated(const PairProblem& problem, double angle) {
  const Mat2 R = Eigen::Rotation2Dd(angle).toRotationMatrix();
  PairProblem rotated = problem;
  rotated.a.position = R * problem.a.position;
  rotated.b.position = R * problem.b.position;
  rotated.z_a = WrapAngle(problem.z_a + angle);
  rotated.z_b = WrapAngle(problem.z_b + angle);
  rotated.options.prior_position = R * *problem.options.prior_position;
  rotated.options.prior_covariance = R * *problem.options.prior_covariance * R.transpose();
  return rotated;
}

TriangulationResult Solve(const PairProblem& p) {
  return Triangulate(p.a, p.z_a, p.b, p.z_b, p.options);
}

// The posterior cost the MAP estimate minimises, written out by hand with the
// library's angle wrapping: sum of squared whitened residuals.
double PosteriorCost(const PairProblem& p, const Vec2& x) {
  double cost = 0.0;
  for (const auto& [sensor, z] : {std::pair{p.a, p.z_a}, std::pair{p.b, p.z_b}}) {
    const double residual = WrapAngle(Measure(sensor, x) - z) / sensor.sigma;
    cost += residual * residual;
  }
  const Vec2 d = x - *p.options.prior_position;
  return cost + d.dot(p.options.prior_covariance->inverse() * d);
}

TEST(TriangulateTest, MapEstimateAcrossTheBearingCutIsCorrect) {
  // Camera a at (0,0) looks straight behind, near bearing pi; camera b at
  // (-10,-10). The measured bearing pi - 0.002 crosses b's ray above the -x
  // axis, the prior mean lies below it, so the MAP estimate is pulled across
  // the line where a's predicted bearing jumps from pi to -pi. A residual
  // not wrapped there would be about 2 pi / sigma and throw the estimate off.
  PairProblem problem{Make(SensorKind::kBearing, {0, 0}, 0.01),
                      Make(SensorKind::kBearing, {-10, -10}, 0.01),
                      kPi - 0.002,
                      kPi / 2,
                      {}};
  problem.options.prior_position = Vec2(-10, -0.3);
  Mat2 prior_covariance;  // correlated, so a transposed whitening would show
  prior_covariance << 0.02, 0.005, 0.005, 0.01;
  problem.options.prior_covariance = prior_covariance;
  const TriangulationResult fix = Solve(problem);
  ASSERT_TRUE(fix.ok()) << fix.BriefReport();
  ASSERT_TRUE(fix.solver.has_value());
  EXPECT_GT(fix.solver->num_iterations, 0);
  EXPECT_LT(fix.position.y(), 0.0) << "the estimate crossed the cut";
  EXPECT_GT(fix.position.y(), -0.3);

  // Oracle 1: a minimum of the hand-written posterior cost.
  const double at_fix = PosteriorCost(problem, fix.position);
  for (int k = 0; k < 8; ++k) {
    const Vec2 step = 1e-3 * Vec2(std::cos(k * kPi / 4), std::sin(k * kPi / 4));
    EXPECT_LE(at_fix, PosteriorCost(problem, fix.position + step)) << k;
  }
  // Oracle 2: the posterior covariance of the core's closed-form information.
  const std::optional<Mat2> expected = PosteriorCovariance(
      problem.options.prior_covariance, *MeasurementInformation(problem.a, fix.position) +
                                            *MeasurementInformation(problem.b, fix.position));
  ASSERT_TRUE(expected.has_value());
  ExpectNear(fix.covariance, *expected, 1e-9);
  // Oracle 3: a quarter turn takes the cut away from camera a's bearing
  // (now near -pi/2); turned back, the answer is the same.
  const TriangulationResult turned = Solve(Rotated(problem, kPi / 2));
  ASSERT_TRUE(turned.ok()) << turned.BriefReport();
  ExpectNear(Eigen::Rotation2Dd(-kPi / 2) * turned.position, fix.position, 1e-9);
}

TEST(TriangulateTest, PriorTermMakesADegeneratePairWellPosed) {
  // Parallel bearings alone fix nothing; with a prior the MAP estimate is
  // defined, and its covariance is bounded by the prior's.
  PairProblem problem{Make(SensorKind::kBearing, {0, 0}, 0.01),
                      Make(SensorKind::kBearing, {0, 4}, 0.01),
                      0.0,
                      0.0,
                      {}};
  problem.options.prior_position = Vec2(5, 2);
  problem.options.prior_covariance = Mat2::Identity();
  const TriangulationResult fix = Solve(problem);
  ASSERT_TRUE(fix.ok()) << fix.BriefReport();
  EXPECT_TRUE(fix.position.allFinite());
  EXPECT_LT(fix.covariance(0, 0), 1.0 + 1e-12);
  EXPECT_LT(fix.covariance(1, 1), 1.0);  // the bearings inform y
  const double at_fix = PosteriorCost(problem, fix.position);
  for (int k = 0; k < 8; ++k) {
    const Vec2 step = 1e-3 * Vec2(std::cos(k * kPi / 4), std::sin(k * kPi / 4));
    EXPECT_LE(at_fix, PosteriorCost(problem, fix.position + step)) << k;
  }
}

TEST(TriangulateTest, UndefinedResidualAtTheStartIsSolverFailure) {
  // No crossing, so Ceres starts at the prior position — here on camera a,
  // where a's bearing is undefined.
  TriangulationOptions options = WithPrior({0, 0});
  options.prior_covariance = Mat2::Identity();
  const TriangulationResult fix =
      Triangulate(Make(SensorKind::kBearing, {0, 0}, 0.01), 0.3,
                  Make(SensorKind::kBearing, {0, 4}, 0.01), 0.3, options);
  ExpectDegenerate(fix, Status::kSolverFailed);
  ExpectNear(fix.position, Vec2(0, 0), 0.0);
}

TEST(TriangulateTest, CeresPrintsNothing) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {0, 4}, 0.01);
  TriangulationOptions options = WithPrior({0, 0});
  options.prior_covariance = Mat2::Identity();
  Triangulate(a, 0.3, b, 0.3, options);  // solver failure
  options.prior_position = Vec2(5, 1);
  Triangulate(a, 0.3, b, 0.3, options);  // a real solve
  options.max_num_iterations = 1;
  Triangulate(a, 0.3, b, 0.3, options);  // stopped before convergence
  Triangulate(Make(SensorKind::kRange, {0, 0}, 1.0), 1.0, Make(SensorKind::kRange, {4, 0}, 2.0),
              1.0);  // rank-deficient Jacobian
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(TriangulationOptionsTest, IsValidNamesTheField) {
  std::string why;
  TriangulationOptions options;
  EXPECT_TRUE(options.IsValid(&why)) << why;

  options.prior_covariance = Mat2::Identity();
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("prior_covariance"), std::string::npos) << why;

  options.prior_position = Vec2(1, 1);
  EXPECT_TRUE(options.IsValid(&why)) << why;
  Mat2 singular;
  singular << 1, 1, 1, 1;
  options.prior_covariance = singular;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("positive definite"), std::string::npos) << why;

  options.prior_covariance.reset();
  options.max_num_iterations = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_num_iterations"), std::string::npos) << why;

  options.max_num_iterations = 10;
  options.min_reciprocal_condition = 1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("min_reciprocal_condition"), std::string::npos) << why;
}

TEST(TriangulateTest, InvalidSensorsOrOptionsThrow) {
  Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {4, 0}, 0.01);
  TriangulationOptions options;
  options.max_num_iterations = -1;
  EXPECT_THROW(Triangulate(a, 0.5, b, 2.0, options), InvariantError);
  a.sigma = 0.0;
  EXPECT_THROW(Triangulate(a, 0.5, b, 2.0), InvariantError);
}

TEST(TriangulationResultTest, BriefReportNamesTheStatus) {
  const Sensor a = Make(SensorKind::kBearing, {0, 0}, 0.01);
  const Sensor b = Make(SensorKind::kBearing, {4, 0}, 0.01);
  EXPECT_EQ(Triangulate(a, kPi / 4, b, 3 * kPi / 4).BriefReport().rfind("ok: ", 0), 0u);
  EXPECT_EQ(Triangulate(a, 0.0, b, kPi).BriefReport().rfind("parallel bearings: ", 0), 0u);
}

}  // namespace
}  // namespace foa::filters
