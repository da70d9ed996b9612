// The typed suite every per-target filter passes (STYLE.md §8): the Kalman
// filter, the EKF, the UKF and the particle filter over the constant-
// velocity model.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "filter_test_utils.h"
#include "foa/check.h"
#include "foa/filters/extended_kalman_filter.h"
#include "foa/filters/kalman_filter.h"
#include "foa/filters/particle_filter.h"
#include "foa/filters/unscented_kalman_filter.h"
#include "foa/sensor.h"

namespace foa::filters {
namespace {

using testing::ChiSquareQuantile;
using testing::IsSymmetricPsd;
using testing::SampleGaussian;
using testing::StandardNormal;

using CV = ConstantVelocity;
using State = CV::State;
using StateMatrix = CV::StateMatrix;

// How each filter is built, and what it can fuse.
template <typename F>
struct FilterTraits;

template <>
struct FilterTraits<KalmanFilter<CV>> {
  static constexpr bool kFusesBearingsAndRanges = false;
  static constexpr bool kIsReference = true;  // the linear-Gaussian optimum
  static std::unique_ptr<KalmanFilter<CV>> Make(const CV& motion, const State& mean,
                                                const StateMatrix& covariance, int /*seed*/,
                                                int /*particles*/) {
    return std::make_unique<KalmanFilter<CV>>(motion, mean, covariance);
  }
};

template <>
struct FilterTraits<ExtendedKalmanFilter<CV>> {
  static constexpr bool kFusesBearingsAndRanges = true;
  static constexpr bool kIsReference = false;
  static std::unique_ptr<ExtendedKalmanFilter<CV>> Make(const CV& motion, const State& mean,
                                                        const StateMatrix& covariance, int /*seed*/,
                                                        int /*particles*/) {
    return std::make_unique<ExtendedKalmanFilter<CV>>(motion, mean, covariance);
  }
};

template <>
struct FilterTraits<UnscentedKalmanFilter<CV>> {
  static constexpr bool kFusesBearingsAndRanges = true;
  static constexpr bool kIsReference = false;
  static std::unique_ptr<UnscentedKalmanFilter<CV>> Make(const CV& motion, const State& mean,
                                                         const StateMatrix& covariance,
                                                         int /*seed*/, int /*particles*/) {
    return std::make_unique<UnscentedKalmanFilter<CV>>(motion, mean, covariance);
  }
};

template <>
struct FilterTraits<ParticleFilter<CV>> {
  static constexpr bool kFusesBearingsAndRanges = true;
  static constexpr bool kIsReference = false;
  static std::unique_ptr<ParticleFilter<CV>> Make(const CV& motion, const State& mean,
                                                  const StateMatrix& covariance, int seed,
                                                  int particles) {
    ParticleFilterOptions options;
    options.num_particles = particles;
    options.seed = seed;
    return std::make_unique<ParticleFilter<CV>>(motion, mean, covariance, options);
  }
};

// A target moving under the constant-velocity model, and noisy measurements
// of it, all from one seeded stream.
class Simulation {
 public:
  Simulation(const CV& motion, const State& start, std::uint64_t seed)
      : motion_(motion), truth_(start), rng_(seed) {}

  const State& truth() const { return truth_; }
  std::mt19937_64& rng() { return rng_; }

  void Step(double dt) {
    truth_ = SampleGaussian<4>(motion_.Transition(dt) * truth_, motion_.ProcessNoise(dt), rng_);
  }
  Measurement Fix(const Mat2& covariance) {
    return Measurement::PositionFix(SampleGaussian<2>(truth_.head<2>(), covariance, rng_),
                                    covariance);
  }
  Measurement Observe(const Sensor& sensor) {
    const Vec2 offset = truth_.head<2>() - sensor.position;
    const double exact =
        sensor.kind == SensorKind::kBearing ? std::atan2(offset.y(), offset.x()) : offset.norm();
    return Measurement::FromSensor(sensor, exact + sensor.sigma * StandardNormal(rng_));
  }

 private:
  CV motion_;
  State truth_;
  std::mt19937_64 rng_;
};

const CV kMotion{0.5};                    // m^2/s^3
const State kStart(0.0, 0.0, 1.0, -0.5);  // m, m/s
const StateMatrix kPrior = State(4.0, 4.0, 1.0, 1.0).asDiagonal();
Mat2 FixCovariance() {
  Mat2 R;
  R << 1.0, 0.3, 0.3, 2.0;  // m^2, correlated
  return R;
}

template <typename F>
class FilterConformanceTest : public ::testing::Test {
 protected:
  using Traits = FilterTraits<F>;
  static std::unique_ptr<F> Make(const State& mean, int seed = 1, int particles = 2000) {
    return Traits::Make(kMotion, mean, kPrior, seed, particles);
  }
  // What the filter fuses in the nonlinear tests: two bearings and a range
  // for those that can, a position fix for the Kalman filter.
  static std::vector<Measurement> Measurements(Simulation& simulation) {
    if constexpr (Traits::kFusesBearingsAndRanges) {
      Sensor camera_a = Sensor::Bearing({-20.0, -30.0});
      Sensor camera_b = Sensor::Bearing({25.0, -30.0});
      Sensor ranger = Sensor::Range({0.0, 40.0});
      ranger.sigma = 0.5;
      return {simulation.Observe(camera_a), simulation.Observe(camera_b),
              simulation.Observe(ranger)};
    } else {
      return {simulation.Fix(FixCovariance())};
    }
  }
};

using FilterTypes = ::testing::Types<KalmanFilter<CV>, ExtendedKalmanFilter<CV>,
                                     UnscentedKalmanFilter<CV>, ParticleFilter<CV>>;

class FilterNames {
 public:
  template <typename F>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<F, KalmanFilter<CV>>) return "kalman";
    if constexpr (std::is_same_v<F, ExtendedKalmanFilter<CV>>) return "ekf";
    if constexpr (std::is_same_v<F, UnscentedKalmanFilter<CV>>) return "ukf";
    if constexpr (std::is_same_v<F, ParticleFilter<CV>>) return "particle";
    return "unknown";
  }
};

TYPED_TEST_SUITE(FilterConformanceTest, FilterTypes, FilterNames);

TYPED_TEST(FilterConformanceTest, CovarianceStaysSymmetricPsd) {
  Simulation simulation(kMotion, kStart, 11);
  auto filter = TestFixture::Make(kStart);
  for (int step = 0; step < 30; ++step) {
    simulation.Step(1.0);
    filter->Predict(1.0);
    ASSERT_TRUE(IsSymmetricPsd(filter->covariance())) << "after predict " << step;
    const std::vector<Measurement> z = TestFixture::Measurements(simulation);
    const UpdateReport report = filter->Update(z);
    EXPECT_EQ(report.num_fused, static_cast<int>(z.size()));
    ASSERT_TRUE(IsSymmetricPsd(filter->covariance())) << "after update " << step;
    const TargetBelief belief = filter->belief();
    std::string why;
    ASSERT_TRUE(belief.IsValid(&why)) << why;
    // The cheap accessor is the belief's mean, to the last bit.
    EXPECT_EQ(filter->PositionMean(), belief.mean) << "step " << step;
  }
}

// On a linear-Gaussian problem (constant-velocity motion, position fixes)
// the Kalman filter is exact. The EKF linearises a linear h exactly and the
// UKF's sigma points reproduce linear moments exactly, so both equal it up
// to rounding, 1e-9 relative.
//
// The particle filter converges to it as N grows: by the central limit
// theorem for SIR filters (Chopin, Ann. Statist. 32(6), 2004) its mean's
// error is about N(0, V / N), V including every past resampling. So, on one
// measurement sequence and three seeds, the root-mean-square error of the
// mean (in posterior standard deviations, over 15 steps and 4 components)
// must fall by about 1/sqrt(16) = 0.25 from N = 4000 to N = 64000: the test
// asks for 0.5. At N = 64000 every error must lie within 6 of its standard
// deviations, estimated as rms(4000) / 4, and the variances (sample
// variances, relative error about sqrt(2 / ESS) plus what the past
// resamplings add) within 20%.
TYPED_TEST(FilterConformanceTest, MatchesKalmanFilterOnLinearGaussianCase) {
  if constexpr (TestFixture::Traits::kIsReference) {
    GTEST_SKIP() << "the Kalman filter is the reference";
  }
  constexpr bool kParticle = std::is_same_v<TypeParam, ParticleFilter<CV>>;
  struct Errors {
    double rms = 0.0;             // of (mean - reference) / sqrt(P_ii)
    double worst = 0.0;           // its largest magnitude
    double worst_variance = 0.0;  // largest |C_ii / P_ii - 1|
    double worst_entry = 0.0;     // largest |C_ij - P_ij| / sqrt(P_ii P_jj)
  };
  auto run = [](int particles, int seeds) {
    Errors errors;
    double sum_of_squares = 0.0;
    int count = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      Simulation simulation(kMotion, kStart, 12);
      KalmanFilter<CV> reference(kMotion, kStart, kPrior);
      auto filter = TestFixture::Make(kStart, seed, particles);
      for (int step = 0; step < 15; ++step) {
        simulation.Step(1.0);
        reference.Predict(1.0);
        filter->Predict(1.0);
        const std::vector<Measurement> fix = {simulation.Fix(FixCovariance())};
        reference.Update(fix);
        filter->Update(fix);
        const StateMatrix& P = reference.covariance();
        const StateMatrix C = filter->covariance();
        for (int i = 0; i < 4; ++i) {
          const double error = (filter->mean()[i] - reference.mean()[i]) / std::sqrt(P(i, i));
          sum_of_squares += error * error;
          ++count;
          errors.worst = std::max(errors.worst, std::abs(error));
          errors.worst_variance = std::max(errors.worst_variance, std::abs(C(i, i) / P(i, i) - 1));
          for (int j = 0; j < 4; ++j) {
            errors.worst_entry = std::max(
                errors.worst_entry, std::abs(C(i, j) - P(i, j)) / std::sqrt(P(i, i) * P(j, j)));
          }
        }
      }
    }
    errors.rms = std::sqrt(sum_of_squares / count);
    return errors;
  };
  if constexpr (kParticle) {
    const Errors few = run(4000, 3);
    const Errors many = run(64000, 3);
    std::printf("rms error %.4f at N = 4000, %.4f at N = 64000; worst %.4f, variance %.3f\n",
                few.rms, many.rms, many.worst, many.worst_variance);
    EXPECT_LT(many.rms, 0.5 * few.rms);
    EXPECT_LT(many.worst, 6.0 * few.rms / 4.0);
    EXPECT_LT(many.worst_variance, 0.2);
  } else {
    const Errors errors = run(0, 1);
    EXPECT_LT(errors.worst, 1e-9);
    EXPECT_LT(errors.worst_entry, 1e-9);
  }
}

// NEES: for a consistent filter the error e = x - mean is N(0, P) at every
// step, so e^T P^-1 e ~ chi^2(4), and over M independent runs the sum at a
// fixed step ~ chi^2(4 M) — exactly, for the Kalman filter on this linear-
// Gaussian problem (truth drawn from the filter's own prior). The test
// accepts the two-sided 95% region of chi^2(400), [346.5, 457.3] by
// Wilson-Hilferty, at the last of 10 steps. The seeds are fixed, so the test
// is deterministic; for these the Kalman filter's sum is 398 (the mean is
// 400, the standard deviation 28). A filter whose P is 15% too small expects
// 470 and fails. The particle filter's Monte-Carlo error adds to its error
// covariance a term that falls like 1/N (see the previous test); with 10000
// particles it moves the sum by about 1%, with 2000 by about 8%.
TYPED_TEST(FilterConformanceTest, NeesInsideChiSquareBand) {
  constexpr int kRuns = 100;
  constexpr int kSteps = 10;
  std::mt19937_64 starts(13);
  double nees_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const State truth = SampleGaussian<4>(kStart, kPrior, starts);
    Simulation simulation(kMotion, truth, 2000 + run);
    auto filter = TestFixture::Make(kStart, /*seed=*/run, /*particles=*/10000);
    for (int step = 0; step < kSteps; ++step) {
      simulation.Step(1.0);
      filter->Predict(1.0);
      const std::vector<Measurement> fix = {simulation.Fix(FixCovariance())};
      filter->Update(fix);
    }
    const State error = simulation.truth() - filter->mean();
    nees_sum += error.dot(filter->covariance().ldlt().solve(error));
  }
  const double dof = 4.0 * kRuns;
  const double lower = ChiSquareQuantile(dof, -1.959964);
  const double upper = ChiSquareQuantile(dof, 1.959964);
  std::printf("NEES sum %.1f over %d runs, 95%% band [%.1f, %.1f]\n", nees_sum, kRuns, lower,
              upper);
  EXPECT_GT(nees_sum, lower);
  EXPECT_LT(nees_sum, upper);
}

TYPED_TEST(FilterConformanceTest, StepsWithoutMeasurementsKeepGrowingTheCovariance) {
  auto filter = TestFixture::Make(kStart);
  const double initial_trace = filter->covariance().trace();
  double previous_trace = initial_trace;
  constexpr int kSteps = 2000;
  for (int step = 0; step < kSteps; ++step) {
    filter->Predict(1.0);
    if (step % 100 == 0) {
      const UpdateReport report = filter->Update({});  // nobody observed the target
      EXPECT_EQ(report.num_fused, 0);
    }
    const StateMatrix P = filter->covariance();
    ASSERT_TRUE(P.allFinite() && filter->mean().allFinite()) << "step " << step;
    if constexpr (!std::is_same_v<TypeParam, ParticleFilter<CV>>) {
      // Exact: P <- F P F^T + Q with Q > 0 and, without measurements, the
      // position-velocity correlation only grows, so the trace rises.
      ASSERT_GT(P.trace(), previous_trace) << "step " << step;
    }
    previous_trace = P.trace();
  }
  // The Kalman prediction's trace after kSteps steps; a particle cloud's
  // sample trace matches it to a few percent.
  KalmanFilter<CV> reference(kMotion, kStart, kPrior);
  for (int step = 0; step < kSteps; ++step) reference.Predict(1.0);
  EXPECT_NEAR(previous_trace / reference.covariance().trace(), 1.0, 0.25);
  EXPECT_GT(previous_trace, 1e6 * initial_trace);  // position variance ~ q t^3 / 3
}

// A control input of acceleration u = (1, -2) m/s^2 with noise U =
// diag(0.25, 1) over dt = 2 s, from kStart and kPrior (q = 0.5). Per axis
// F = [1 2; 0 1], Q = 0.5 [8/3 2; 2 2] and G = [2; 2], so the mean is
// F x + G u = (2, -1, 1, -0.5) + (2, -4, 2, -4) and the covariance of axis x
// (components 0, 2) F P F^T + Q + G U G^T = [8 2; 2 1] + [4/3 1; 1 1] +
// 0.25 [4 4; 4 4], of axis y (1, 3) the same with 1 for 0.25. The Gaussian
// filters give these to rounding; the particle filter's 40000-particle
// cloud gives its mean within 5 standard errors, sqrt(P_ii / N), and its
// variances within 5 relative standard errors, sqrt(2 / N) = 0.7%.
TYPED_TEST(FilterConformanceTest, AControlInputMovesTheMeanByGuAndWidensByGUGt) {
  const State expected_mean(4.0, -5.0, 3.0, -4.5);
  StateMatrix expected_covariance;
  expected_covariance << 31.0 / 3, 0, 4, 0,  //
      0, 40.0 / 3, 0, 7,                     //
      4, 0, 3, 0,                            //
      0, 7, 0, 6;
  ControlInput control;
  control.value = Vec2(1.0, -2.0);
  control.covariance = Vec2(0.25, 1.0).asDiagonal();
  constexpr int kParticles = 40000;
  auto filter = TestFixture::Make(kStart, /*seed=*/3, kParticles);
  filter->Predict(2.0, control);
  const State mean = filter->mean();
  const StateMatrix covariance = filter->covariance();
  if constexpr (std::is_same_v<TypeParam, ParticleFilter<CV>>) {
    for (int i = 0; i < 4; ++i) {
      const double variance = expected_covariance(i, i);
      EXPECT_NEAR(mean[i], expected_mean[i], 5 * std::sqrt(variance / kParticles)) << i;
      EXPECT_NEAR(covariance(i, i) / variance, 1.0, 5 * std::sqrt(2.0 / kParticles)) << i;
    }
  } else {
    EXPECT_TRUE(mean.isApprox(expected_mean, 1e-12)) << mean.transpose();
    EXPECT_TRUE(covariance.isApprox(expected_covariance, 1e-12)) << covariance;
  }
  // An input that is not finite, or a noise that is not symmetric PSD, is a
  // broken invariant.
  ControlInput bad = control;
  bad.value.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(filter->Predict(1.0, bad), InvariantError);
  bad = control;
  bad.covariance(0, 1) = 0.1;
  EXPECT_THROW(filter->Predict(1.0, bad), InvariantError);
  bad.covariance = -Mat2::Identity();
  EXPECT_THROW(filter->Predict(1.0, bad), InvariantError);
}

TYPED_TEST(FilterConformanceTest, RejectsNonFiniteMeasurementsAndStaysUnchanged) {
  Simulation simulation(kMotion, kStart, 14);
  auto filter = TestFixture::Make(kStart);
  for (int step = 0; step < 3; ++step) {
    simulation.Step(1.0);
    filter->Predict(1.0);
    filter->Update(TestFixture::Measurements(simulation));
  }
  const TargetBelief before = filter->belief();
  const State mean_before = filter->mean();
  const StateMatrix covariance_before = filter->covariance();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Measurement nan_bearing = Measurement::FromSensor(Sensor::Bearing({0.0, -30.0}), nan);
  Measurement inf_range = Measurement::FromSensor(Sensor::Range({0.0, 40.0}), inf);
  Measurement nan_fix = Measurement::PositionFix({nan, 1.0}, Mat2::Identity());
  Mat2 inf_covariance = Mat2::Identity();
  inf_covariance(0, 0) = inf;
  Measurement inf_fix = Measurement::PositionFix({1.0, 1.0}, inf_covariance);
  const std::vector<Measurement> bad = {nan_bearing, inf_range, nan_fix, inf_fix};
  const UpdateReport report = filter->Update(bad);
  EXPECT_EQ(report.num_fused, 0);
  EXPECT_EQ(report.num_rejected, 4);

  EXPECT_EQ(filter->mean(), mean_before);
  EXPECT_EQ(filter->covariance(), covariance_before);
  const TargetBelief after = filter->belief();
  EXPECT_EQ(after.mean, before.mean);
  EXPECT_EQ(after.particles, before.particles);
  EXPECT_EQ(after.weights, before.weights);
}

TYPED_TEST(FilterConformanceTest, NonFiniteMeasurementInABatchIsDroppedAlone) {
  // Two filters from the same seed: one gets [NaN, good], the other [good].
  Simulation simulation(kMotion, kStart, 15);
  simulation.Step(1.0);
  const std::vector<Measurement> good = TestFixture::Measurements(simulation);
  std::vector<Measurement> mixed = good;
  mixed.insert(
      mixed.begin(),
      Measurement::PositionFix({std::numeric_limits<double>::quiet_NaN(), 0.0}, Mat2::Identity()));
  auto clean = TestFixture::Make(kStart, /*seed=*/5);
  auto dirty = TestFixture::Make(kStart, /*seed=*/5);
  clean->Predict(1.0);
  dirty->Predict(1.0);
  clean->Update(good);
  const UpdateReport report = dirty->Update(mixed);
  EXPECT_EQ(report.num_rejected, 1);
  EXPECT_EQ(report.num_fused, static_cast<int>(good.size()));
  EXPECT_EQ(dirty->mean(), clean->mean());
  EXPECT_EQ(dirty->covariance(), clean->covariance());
}

// A target just across the -pi/pi cut of camera A's bearings: half of the
// measured bearings read about +pi, half about -pi. Wrapped residuals (EKF),
// wrapped sigma-point means (UKF) and direction-based likelihoods (particle
// filter) see a 2-degree spread, not a 2 pi one. Camera B, south of the
// target, fixes the range. The estimate must settle on the target and stay
// there: 1 degree at 10 m is 0.17 m, and a few steps of both cameras bring it
// well inside 0.3 m.
TYPED_TEST(FilterConformanceTest, BearingsAcrossThePiCutAreWrapped) {
  if constexpr (!TestFixture::Traits::kFusesBearingsAndRanges) {
    GTEST_SKIP() << "the Kalman filter fuses position fixes only";
  } else {
    const Sensor camera_a = Sensor::Bearing({0.0, 0.0});
    const Sensor camera_b = Sensor::Bearing({-10.0, -10.0});
    const CV still{1e-6};
    const State target(-10.0, 0.0, 0.0, 0.0);  // bearing exactly pi from camera A
    const State prior_mean(-10.0, 0.5, 0.0, 0.0);
    const StateMatrix prior = State(1.0, 1.0, 1e-4, 1e-4).asDiagonal();
    Simulation simulation(still, target, 16);
    auto filter = FilterTraits<TypeParam>::Make(still, prior_mean, prior, 7, 4000);
    int near_minus_pi = 0;
    double worst_error = 0.0;
    for (int step = 0; step < 20; ++step) {
      filter->Predict(1.0);
      Measurement a = simulation.Observe(camera_a);
      a.value = WrapAngle(a.value);  // as a sensor reports it: in [-pi, pi)
      near_minus_pi += a.value < 0;
      const std::vector<Measurement> z = {a, simulation.Observe(camera_b)};
      const UpdateReport report = filter->Update(z);
      ASSERT_EQ(report.num_fused, 2);
      // A particle filter that compared raw angles would kill every particle
      // on the other side of the cut, one side after the other: collapses.
      EXPECT_FALSE(report.weight_collapse) << "step " << step;
      if (step >= 3) {
        const Vec2 error = filter->mean().template head<2>() - target.head<2>();
        worst_error = std::max(worst_error, error.norm());
      }
    }
    EXPECT_GE(near_minus_pi, 4);  // the cut was really crossed
    EXPECT_LE(near_minus_pi, 16);
    // From the fourth step on the estimate stays on the target; an unwrapped
    // residual of about 2 pi would throw it metres away at every crossing.
    EXPECT_LT(worst_error, 0.3);
    EXPECT_TRUE(IsSymmetricPsd(filter->covariance()));
  }
}

}  // namespace
}  // namespace foa::filters
