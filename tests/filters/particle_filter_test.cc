#include "foa/filters/particle_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "filter_test_utils.h"
#include "foa/check.h"
#include "foa/sensor.h"

namespace foa::filters {
namespace {

using testing::IsSymmetricPsd;

using CV = ConstantVelocity;

// Two bearing sensors that both see (20, 20) exactly, sigma 1 degree.
std::vector<Measurement> BearingsOf(const Vec2& target) {
  std::vector<Measurement> z;
  for (const Vec2& position : {Vec2(100.0, 0.0), Vec2(0.0, 100.0)}) {
    const Vec2 offset = target - position;
    z.push_back(
        Measurement::FromSensor(Sensor::Bearing(position), std::atan2(offset.y(), offset.x())));
  }
  return z;
}

TEST(ParticleFilterTest, ResultsDoNotDependOnTheThreadCount) {
  // 10000 particles are 5 blocks; with 1, 2 and 3 threads the blocks run on
  // different threads in different orders, and every bit must agree.
  const CV motion{0.1};
  const CV::State start(0.0, 0.0, 1.0, 1.0);
  const CV::StateMatrix prior = CV::State(4.0, 4.0, 1.0, 1.0).asDiagonal();
  std::vector<std::vector<double>> reference;
  for (int threads : {1, 2, 3}) {
    ParticleFilterOptions options;
    options.num_particles = 10000;
    options.num_threads = threads;
    options.seed = 99;
    ParticleFilter<CV> filter(motion, start, prior, options);
    for (int step = 1; step <= 5; ++step) {
      // Every other step with a control input, whose noise each particle
      // draws from its block's stream too.
      if (step % 2 == 0) {
        filter.Predict(1.0, {.value = Vec2(0.5, -0.2), .covariance = 0.01 * Mat2::Identity()});
      } else {
        filter.Predict(1.0);
      }
      filter.Update(BearingsOf(Vec2(step, step)));
    }
    std::vector<std::vector<double>> result;
    for (int k = 0; k < 4; ++k) {
      result.emplace_back(filter.particles(k).begin(), filter.particles(k).end());
    }
    result.push_back(filter.weights());
    if (reference.empty()) {
      reference = result;
    } else {
      EXPECT_EQ(result, reference) << threads << " threads";
    }
  }
}

TEST(ParticleFilterTest, ANoiselessControlInputShiftsEveryParticleByIt) {
  // A random walk without diffusion and an odometry displacement without
  // noise: each particle moves by exactly the displacement, even at dt = 0
  // (a displacement takes no time), and the weights stay as they were.
  ParticleFilterOptions options;
  options.num_particles = 3000;
  ParticleFilter<RandomWalk> filter(RandomWalk{0.0}, Vec2(5.0, 7.0), 4.0 * Mat2::Identity(),
                                    options);
  filter.Update(BearingsOf(Vec2(5.0, 7.0)));  // unequal weights
  const std::vector<double> x(filter.particles(0).begin(), filter.particles(0).end());
  const std::vector<double> y(filter.particles(1).begin(), filter.particles(1).end());
  const std::vector<double> weights = filter.weights();
  const ControlInput odometry{.value = Vec2(2.5, -1.0)};
  filter.Predict(1.0, odometry);
  filter.Predict(0.0, odometry);
  for (int i = 0; i < options.num_particles; ++i) {
    EXPECT_EQ(filter.particles(0)[i], x[i] + 2.5 + 2.5) << i;
    EXPECT_EQ(filter.particles(1)[i], y[i] - 1.0 - 1.0) << i;
  }
  EXPECT_EQ(filter.weights(), weights);
}

TEST(ParticleFilterTest, SeedsReproduceAndDiffer) {
  auto final_mean = [](std::uint64_t seed) {
    ParticleFilterOptions options;
    options.num_particles = 500;
    options.seed = seed;
    ParticleFilter<RandomWalk> filter(RandomWalk{0.5}, Vec2(20.0, 20.0), Mat2::Identity(), options);
    for (int step = 0; step < 3; ++step) {
      filter.Predict(1.0);
      filter.Update(BearingsOf(Vec2(20.0, 20.0)));
    }
    return filter.mean();
  };
  EXPECT_EQ(final_mean(4), final_mean(4));
  EXPECT_NE(final_mean(4), final_mean(5));
}

TEST(ParticleFilterTest, TinyLikelihoodsDoNotUnderflow) {
  // The cloud sits about 40 sigma off both bearings (42 degrees at 1 degree
  // each): every likelihood is about e^-1700, far below the smallest double,
  // yet the log-weights rank the particles and the estimate moves toward the
  // measurements.
  ParticleFilterOptions options;
  options.num_particles = 2000;
  options.gate_sigmas = 100.0;
  options.seed = 3;
  const Vec2 prior_mean(20.0, 20.0);
  ParticleFilter<RandomWalk> filter(RandomWalk{0.0}, prior_mean, Mat2::Identity(), options);
  const Vec2 target(60.0, 60.0);
  const UpdateReport report = filter.Update(BearingsOf(target));
  EXPECT_FALSE(report.weight_collapse);
  ASSERT_TRUE(report.effective_sample_size.has_value());
  EXPECT_GE(*report.effective_sample_size, 1.0);
  const TargetBelief belief = filter.belief();
  std::string why;
  ASSERT_TRUE(belief.IsValid(&why)) << why;
  EXPECT_LT((belief.mean - target).norm(), (prior_mean - target).norm());
}

TEST(ParticleFilterTest, RecoversFromAWeightCollapse) {
  // A tight cloud at (0, 0) and bearings of a target at (20, 20): with a
  // 5-sigma gate no particle is possible. The filter re-spreads around its
  // estimate, each collapse widening the cloud threefold, until particles
  // reach the target; then it tracks it.
  ParticleFilterOptions options;
  options.num_particles = 4000;
  options.gate_sigmas = 5.0;
  options.seed = 8;
  ParticleFilter<RandomWalk> filter(RandomWalk{0.01}, Vec2(0.0, 0.0), Mat2::Identity() * 1e-2,
                                    options);
  const Vec2 target(20.0, 20.0);
  const UpdateReport first = filter.Update(BearingsOf(target));
  EXPECT_TRUE(first.weight_collapse);
  EXPECT_EQ(filter.num_collapses(), 1);
  // The cloud was re-spread with 3 times the standard deviation.
  const double spread = std::sqrt(filter.belief().covariance->trace() / 2.0);
  EXPECT_GT(spread, 0.1 * 2.0);
  int steps = 0;
  for (; steps < 40 && (filter.mean() - target).norm() > 1.0; ++steps) {
    filter.Predict(1.0);
    filter.Update(BearingsOf(target));
    ASSERT_TRUE(filter.mean().allFinite());
    ASSERT_TRUE(IsSymmetricPsd(filter.covariance()));
  }
  EXPECT_LT((filter.mean() - target).norm(), 1.0) << "after " << steps << " steps";
  // Once found, the target is tracked without further collapses.
  const int collapses = filter.num_collapses();
  EXPECT_GT(collapses, 1);
  for (int step = 0; step < 5; ++step) {
    filter.Predict(1.0);
    EXPECT_FALSE(filter.Update(BearingsOf(target)).weight_collapse);
  }
  EXPECT_EQ(filter.num_collapses(), collapses);
}

TEST(ParticleFilterTest, ResamplesWhenTheEffectiveSampleSizeDrops) {
  ParticleFilterOptions options;
  options.num_particles = 1000;
  options.seed = 9;
  // A 4 m cloud against 1-degree bearings at 82 m (1.4 m across): each
  // bearing alone leaves an ESS of about N/2, both about N/4, below the
  // threshold N/2; resampling resets the weights.
  ParticleFilter<RandomWalk> filter(RandomWalk{0.0}, Vec2(20.0, 20.0), Mat2::Identity() * 16.0,
                                    options);
  const UpdateReport report = filter.Update(BearingsOf(Vec2(20.0, 20.0)));
  ASSERT_TRUE(report.effective_sample_size.has_value());
  EXPECT_LT(*report.effective_sample_size, 500.0);
  EXPECT_TRUE(report.resampled);
  for (double w : filter.weights()) ASSERT_DOUBLE_EQ(w, 1.0 / 1000);

  // With a threshold of 0 it never resamples, and the weights carry the
  // measurement instead.
  options.resample_threshold = 0.0;
  ParticleFilter<RandomWalk> keeper(RandomWalk{0.0}, Vec2(20.0, 20.0), Mat2::Identity() * 16.0,
                                    options);
  const UpdateReport kept = keeper.Update(BearingsOf(Vec2(20.0, 20.0)));
  EXPECT_FALSE(kept.resampled);
  EXPECT_NEAR(EffectiveSampleSize(keeper.weights()), *kept.effective_sample_size, 1e-9 * 1000);
}

TEST(ParticleFilterTest, BeliefCarriesTheParticles) {
  ParticleFilterOptions options;
  options.num_particles = 300;
  options.seed = 10;
  ParticleFilter<CV> filter(CV{0.1}, CV::State(1.0, 2.0, 0.0, 0.0),
                            CV::State(1.0, 1.0, 1.0, 1.0).asDiagonal(), options);
  filter.Predict(0.5);
  const TargetBelief belief = filter.belief();
  ASSERT_EQ(belief.particles.cols(), 300);
  ASSERT_EQ(belief.weights.size(), 300);
  EXPECT_NEAR(belief.weights.sum(), 1.0, 1e-12);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(belief.particles(0, i), filter.particles(0)[i]);
    EXPECT_EQ(belief.particles(1, i), filter.particles(1)[i]);
  }
  // The belief's mean is the weighted particle mean.
  EXPECT_TRUE(belief.mean.isApprox(belief.particles * belief.weights, 1e-12));
  EXPECT_TRUE(belief.mean.isApprox(filter.mean().head<2>(), 1e-12));
}

TEST(ParticleFilterTest, OptionsAreChecked) {
  std::string why;
  ParticleFilterOptions options;
  EXPECT_TRUE(options.IsValid(&why));
  options.num_particles = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("num_particles"), std::string::npos);
  options = {};
  options.resample_threshold = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  options = {};
  options.gate_sigmas = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  options = {};
  options.recovery_inflation = 0.5;
  EXPECT_FALSE(options.IsValid(&why));
  options = {};
  options.num_threads = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_THROW(ParticleFilter<RandomWalk>(RandomWalk{}, Vec2::Zero(), Mat2::Identity(), options),
               InvariantError);
  EXPECT_THROW(ParticleFilter<RandomWalk>(RandomWalk{}, Vec2::Zero(), -Mat2::Identity()),
               InvariantError);
  ParticleFilter<RandomWalk> filter(RandomWalk{}, Vec2::Zero(), Mat2::Identity());
  EXPECT_THROW(filter.Predict(-1.0), InvariantError);
}

}  // namespace
}  // namespace foa::filters
