#include "foa/filters/extended_kalman_filter.h"

#include <gtest/gtest.h>

#include <vector>

#include "foa/sensor.h"

namespace foa::filters {
namespace {

TEST(ExtendedKalmanFilterTest, HandComputedBearingUpdate) {
  // Target believed at (10, 0), P = I; a camera at the origin, sigma 0.01,
  // reads 0.01 rad. H = (-dy, dx) / r^2 = (0, 0.1); S = 0.01 + 1e-4 = 0.0101;
  // K = P H^T / S = (0, 0.1 / 0.0101); x_y = K_y * 0.01 = 0.0990099...;
  // P_yy = 1 - K_y H_y = 1 - 0.01 / 0.0101 = 1/101; x_x and P_xx unchanged.
  Sensor camera = Sensor::Bearing({0.0, 0.0});
  camera.sigma = 0.01;
  ExtendedKalmanFilter<RandomWalk> ekf(RandomWalk{1.0}, Vec2(10.0, 0.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(camera, 0.01)};
  EXPECT_EQ(ekf.Update(z).num_fused, 1);
  EXPECT_DOUBLE_EQ(ekf.mean().x(), 10.0);
  EXPECT_NEAR(ekf.mean().y(), 0.001 / 0.0101, 1e-15);
  EXPECT_NEAR(ekf.covariance()(1, 1), 1.0 / 101.0, 1e-15);
  EXPECT_NEAR(ekf.covariance()(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(ekf.covariance()(0, 1), 0.0, 1e-15);
}

TEST(ExtendedKalmanFilterTest, HandComputedRangeUpdate) {
  // Target believed at (3, 4), P = 2 I; a ranger at the origin, sigma 1,
  // reads 6. H = (0.6, 0.8), S = 2 + 1 = 3, K = 2 H^T / 3, residual 1:
  // x = (3, 4) + (0.4, 0.5333...), P = 2 I - (4/3) H^T H.
  ExtendedKalmanFilter<RandomWalk> ekf(RandomWalk{1.0}, Vec2(3.0, 4.0), 2.0 * Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(Sensor::Range({0.0, 0.0}), 6.0)};
  ekf.Update(z);
  const Vec2 H(0.6, 0.8);
  EXPECT_TRUE(ekf.mean().isApprox(Vec2(3.4, 4.0 + 1.6 / 3.0), 1e-14));
  EXPECT_TRUE(ekf.covariance().isApprox(
      Mat2(2.0 * Mat2::Identity() - 4.0 / 3.0 * H * H.transpose()), 1e-14));
}

TEST(ExtendedKalmanFilterTest, ResidualIsWrappedAcrossThePiCut) {
  // Predicted bearing pi (target at (-10, 0)), measured -pi + 0.001: the
  // residual is 0.001, a nudge, not -2 pi + 0.001.
  Sensor camera = Sensor::Bearing({0.0, 0.0});
  camera.sigma = 0.01;
  ExtendedKalmanFilter<RandomWalk> ekf(RandomWalk{1.0}, Vec2(-10.0, 0.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(camera, -kPi + 0.001)};
  ekf.Update(z);
  // H = (0, -0.1): K_y = -0.1 / 0.0101, y = K_y * 0.001 = -0.0099.
  EXPECT_NEAR(ekf.mean().y(), -0.0001 / 0.0101, 1e-12);
  EXPECT_DOUBLE_EQ(ekf.mean().x(), -10.0);
}

TEST(ExtendedKalmanFilterTest, RejectsABearingFromTheEstimatedPosition) {
  // The camera sits where the target is believed to be: no Jacobian. The
  // fix in the same batch is still fused.
  ExtendedKalmanFilter<RandomWalk> ekf(RandomWalk{1.0}, Vec2(2.0, 3.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(Sensor::Bearing({2.0, 3.0}), 0.5),
                                      Measurement::PositionFix({2.5, 3.0}, Mat2::Identity())};
  const UpdateReport report = ekf.Update(z);
  EXPECT_EQ(report.num_rejected, 1);
  EXPECT_EQ(report.num_fused, 1);
  EXPECT_TRUE(ekf.mean().isApprox(Vec2(2.25, 3.0), 1e-15));  // K = 1/2
}

}  // namespace
}  // namespace foa::filters
