#include "foa/filters/unscented_kalman_filter.h"

#include <gtest/gtest.h>

#include <vector>

#include "foa/filters/extended_kalman_filter.h"
#include "foa/sensor.h"

namespace foa::filters {
namespace {

TEST(UnscentedKalmanFilterTest, AgreesWithTheEkfWhenTheModelIsNearlyLinear) {
  // A 0.1 m prior 1 km from the sensors: across the sigma points (0.2 m) h
  // bends by about (0.2 / 1000)^2 relative, so the two updates agree to
  // about 1e-7.
  Sensor camera = Sensor::Bearing({0.0, 0.0});
  camera.sigma = 1e-4;
  const Sensor ranger = Sensor::Range({1000.0, -1000.0});
  const ConstantVelocity motion{0.01};
  const ConstantVelocity::State mean(1000.0, 20.0, 1.0, 0.0);
  const ConstantVelocity::StateMatrix prior =
      ConstantVelocity::State(0.01, 0.01, 0.01, 0.01).asDiagonal();
  UnscentedKalmanFilter<ConstantVelocity> ukf(motion, mean, prior);
  ExtendedKalmanFilter<ConstantVelocity> ekf(motion, mean, prior);
  const std::vector<Measurement> z = {Measurement::FromSensor(camera, 0.02003),
                                      Measurement::FromSensor(ranger, 1020.2)};
  ukf.Update(z);
  ekf.Update(z);
  EXPECT_TRUE(ukf.mean().isApprox(ekf.mean(), 1e-6)) << ukf.mean().transpose() << "\n"
                                                     << ekf.mean().transpose();
  EXPECT_TRUE(ukf.covariance().isApprox(ekf.covariance(), 1e-4));
}

TEST(UnscentedKalmanFilterTest, SigmaPointsStraddlingThePiCutAverageToTheCut) {
  // Prior (-10, 0), 1 m: the sigma points at y = +-sqrt(2) read bearings
  // pi - 0.14 and -pi + 0.14. Their wrapped mean is pi, so a measurement of
  // pi leaves the mean in place and shrinks the cross-range variance to
  // about (sigma r)^2 = 0.01. A plain average (about 0) would give a
  // residual of pi and throw the estimate metres away.
  Sensor camera = Sensor::Bearing({0.0, 0.0});
  camera.sigma = 0.01;
  UnscentedKalmanFilter<RandomWalk> ukf(RandomWalk{1.0}, Vec2(-10.0, 0.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(camera, -kPi)};
  EXPECT_EQ(ukf.Update(z).num_fused, 1);
  EXPECT_NEAR(ukf.mean().y(), 0.0, 1e-9);
  EXPECT_NEAR(ukf.mean().x(), -10.0, 1e-9);
  EXPECT_LT(ukf.covariance()(1, 1), 0.02);
  EXPECT_GT(ukf.covariance()(1, 1), 0.005);
  EXPECT_NEAR(ukf.covariance()(0, 0), 1.0, 1e-9);  // a bearing says nothing about range
}

TEST(UnscentedKalmanFilterTest, FusesARangeFromThePredictedPosition) {
  // The ranger sits on the predicted position, where the EKF has no
  // Jacobian. The UKF's sigma points all read sqrt(2): symmetric about the
  // sensor, they carry no direction (P_xz = 0), so the update is fused
  // without a NaN and leaves the belief where it was.
  UnscentedKalmanFilter<RandomWalk> ukf(RandomWalk{1.0}, Vec2(0.0, 0.0), Mat2::Identity());
  const std::vector<Measurement> z = {Measurement::FromSensor(Sensor::Range({0.0, 0.0}), 0.5)};
  const UpdateReport report = ukf.Update(z);
  EXPECT_EQ(report.num_fused, 1);
  EXPECT_TRUE(ukf.mean().isZero(1e-15));
  EXPECT_TRUE(ukf.covariance().isApprox(Mat2::Identity(), 1e-15));
}

}  // namespace
}  // namespace foa::filters
