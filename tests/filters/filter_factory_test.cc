#include "foa/filters/filter_factory.h"

#include <gtest/gtest.h>

#include <vector>

#include "foa/check.h"
#include "foa/filters/extended_kalman_filter.h"
#include "foa/filters/kalman_filter.h"
#include "foa/filters/unscented_kalman_filter.h"

namespace foa::filters {
namespace {

constexpr FilterType kTypes[] = {FilterType::kKalman, FilterType::kExtendedKalman,
                                 FilterType::kUnscentedKalman, FilterType::kParticle};
constexpr MotionType kMotions[] = {MotionType::kRandomWalk, MotionType::kConstantVelocity};

template <MotionModel Motion>
bool IsOfType(const Filter& filter, FilterType type) {
  switch (type) {
    case FilterType::kKalman:
      return dynamic_cast<const KalmanFilter<Motion>*>(&filter) != nullptr;
    case FilterType::kExtendedKalman:
      return dynamic_cast<const ExtendedKalmanFilter<Motion>*>(&filter) != nullptr;
    case FilterType::kUnscentedKalman:
      return dynamic_cast<const UnscentedKalmanFilter<Motion>*>(&filter) != nullptr;
    case FilterType::kParticle:
      return dynamic_cast<const ParticleFilter<Motion>*>(&filter) != nullptr;
  }
  return false;
}

TEST(FilterFactoryTest, BuildsEveryFilterOverEveryMotionModel) {
  TargetBelief prior;
  prior.mean = {3.0, 4.0};
  prior.covariance = Mat2::Identity() * 0.25;
  for (FilterType type : kTypes) {
    for (MotionType motion : kMotions) {
      FilterOptions options;
      options.type = type;
      options.motion = motion;
      options.particle.num_particles = 20000;
      const std::unique_ptr<Filter> filter = MakeFilter(options, prior);
      const std::string name = std::string(FilterTypeName(type)) + "/" + MotionTypeName(motion);
      ASSERT_NE(filter, nullptr) << name;
      EXPECT_TRUE(motion == MotionType::kRandomWalk ? IsOfType<RandomWalk>(*filter, type)
                                                    : IsOfType<ConstantVelocity>(*filter, type))
          << name;
      // The belief starts as the prior (a particle cloud of 20000 draws
      // within 5 standard errors: 5 * 0.5 / sqrt(20000) = 0.018 m).
      const TargetBelief belief = filter->belief();
      const double tolerance = type == FilterType::kParticle ? 0.018 : 0.0;
      EXPECT_NEAR(belief.mean.x(), 3.0, tolerance) << name;
      EXPECT_NEAR(belief.mean.y(), 4.0, tolerance) << name;
      ASSERT_TRUE(belief.covariance.has_value());
      EXPECT_NEAR((*belief.covariance)(0, 0), 0.25, type == FilterType::kParticle ? 0.01 : 0.0);
      // Every filter fuses a position fix.
      filter->Predict(1.0);
      const std::vector<Measurement> fix = {Measurement::PositionFix({3.5, 4.0}, Mat2::Identity())};
      EXPECT_EQ(filter->Update(fix).num_fused, 1) << name;
    }
  }
}

TEST(FilterFactoryTest, ConstantVelocityStartsAtRestWithTheGivenSpeedSpread) {
  TargetBelief prior;
  prior.mean = {1.0, 2.0};
  prior.covariance = Mat2::Identity();
  FilterOptions options;
  options.motion = MotionType::kConstantVelocity;
  options.initial_speed_sigma = 3.0;
  const std::unique_ptr<Filter> filter = MakeFilter(options, prior);
  const auto& ekf = dynamic_cast<const ExtendedKalmanFilter<ConstantVelocity>&>(*filter);
  EXPECT_EQ(ekf.mean(), ConstantVelocity::State(1.0, 2.0, 0.0, 0.0));
  EXPECT_EQ(ekf.covariance(), ConstantVelocity::StateMatrix(
                                  ConstantVelocity::State(1.0, 1.0, 9.0, 9.0).asDiagonal()));
}

TEST(FilterFactoryTest, ChecksOptionsAndPrior) {
  std::string why;
  FilterOptions options;
  EXPECT_TRUE(options.IsValid(&why));
  options.process_noise = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("process_noise"), std::string::npos);
  options = {};
  options.initial_speed_sigma = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  options = {};
  options.type = FilterType::kParticle;
  options.particle.num_particles = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("particle.num_particles"), std::string::npos);

  TargetBelief no_covariance;
  EXPECT_THROW(MakeFilter(FilterOptions{}, no_covariance), InvariantError);
  TargetBelief prior;
  prior.covariance = Mat2::Identity();
  EXPECT_THROW(MakeFilter(options, prior), InvariantError);
}

}  // namespace
}  // namespace foa::filters
