#include "foa/filters/kalman_filter.h"

#include <gtest/gtest.h>

#include <vector>

#include "foa/check.h"
#include "foa/sensor.h"

namespace foa::filters {
namespace {

TEST(KalmanFilterTest, HandComputedFixUpdate) {
  // P = 4 I, R = I, z - x = (1, 2): S = 5 I, K = 0.8 I, x = (0.8, 1.6),
  // P = (I - K)^2 4 + K^2 = 0.16 + 0.64 = 0.8 I (= 4 * 1 / (4 + 1)).
  KalmanFilter<RandomWalk> kf(RandomWalk{1.0}, Vec2::Zero(), 4.0 * Mat2::Identity());
  const std::vector<Measurement> fix = {Measurement::PositionFix({1.0, 2.0}, Mat2::Identity())};
  const UpdateReport report = kf.Update(fix);
  EXPECT_EQ(report.num_fused, 1);
  EXPECT_TRUE(kf.mean().isApprox(Vec2(0.8, 1.6), 1e-15));
  EXPECT_TRUE(kf.covariance().isApprox(0.8 * Mat2::Identity(), 1e-15));
  // Predict: P + diffusion dt I = 0.8 + 1 * 2.
  kf.Predict(2.0);
  EXPECT_TRUE(kf.covariance().isApprox(2.8 * Mat2::Identity(), 1e-15));
  EXPECT_TRUE(kf.mean().isApprox(Vec2(0.8, 1.6), 1e-15));
}

TEST(KalmanFilterTest, TwoFixesAreOneStackedUpdate) {
  // Fusing two fixes at once equals fusing them one after the other (exact
  // for a linear-Gaussian model).
  Mat2 R1;
  R1 << 2.0, 0.5, 0.5, 1.0;
  const Measurement a = Measurement::PositionFix({1.0, -1.0}, R1);
  const Measurement b = Measurement::PositionFix({2.0, 0.5}, Mat2::Identity() * 3.0);
  KalmanFilter<ConstantVelocity> both(ConstantVelocity{1.0}, ConstantVelocity::State::Zero(),
                                      ConstantVelocity::StateMatrix::Identity());
  KalmanFilter<ConstantVelocity> sequential = both;
  const std::vector<Measurement> ab = {a, b};
  both.Update(ab);
  sequential.Update(std::vector<Measurement>{a});
  sequential.Update(std::vector<Measurement>{b});
  EXPECT_TRUE(both.mean().isApprox(sequential.mean(), 1e-12));
  EXPECT_TRUE(both.covariance().isApprox(sequential.covariance(), 1e-12));
}

TEST(KalmanFilterTest, RejectsBearingsAndRanges) {
  KalmanFilter<RandomWalk> kf(RandomWalk{1.0}, Vec2(5.0, 5.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(Sensor::Bearing({0, 0}), 0.7),
                                      Measurement::FromSensor(Sensor::Range({0, 0}), 7.0)};
  const UpdateReport report = kf.Update(z);
  EXPECT_EQ(report.num_fused, 0);
  EXPECT_EQ(report.num_rejected, 2);
  EXPECT_EQ(kf.mean(), Vec2(5.0, 5.0));
  EXPECT_EQ(kf.covariance(), Mat2::Identity());
}

TEST(KalmanFilterTest, ChecksItsInitialBelief) {
  Mat2 lopsided;
  lopsided << 1.0, 0.2, 0.1, 1.0;
  EXPECT_THROW(KalmanFilter<RandomWalk>(RandomWalk{}, Vec2::Zero(), lopsided), InvariantError);
  EXPECT_THROW(KalmanFilter<RandomWalk>(RandomWalk{}, Vec2::Zero(), -Mat2::Identity()),
               InvariantError);
  EXPECT_THROW(KalmanFilter<RandomWalk>(RandomWalk{-1.0}, Vec2::Zero(), Mat2::Identity()),
               InvariantError);
  KalmanFilter<RandomWalk> kf(RandomWalk{}, Vec2::Zero(), Mat2::Identity());
  EXPECT_THROW(kf.Predict(std::numeric_limits<double>::quiet_NaN()), InvariantError);
}

}  // namespace
}  // namespace foa::filters
