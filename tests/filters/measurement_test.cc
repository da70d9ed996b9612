#include "foa/filters/measurement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace foa::filters {
namespace {

TEST(MeasurementTest, FromSensorTakesKindPositionAndSigma) {
  Sensor camera = Sensor::Bearing({1.0, 2.0});
  camera.sigma = 0.01;
  const Measurement bearing = Measurement::FromSensor(camera, 0.5);
  EXPECT_EQ(bearing.kind, MeasurementKind::kBearing);
  EXPECT_EQ(bearing.sensor_position, Vec2(1.0, 2.0));
  EXPECT_EQ(bearing.sigma, 0.01);
  EXPECT_EQ(bearing.value, 0.5);
  EXPECT_EQ(bearing.dimension(), 1);
  const Measurement range = Measurement::FromSensor(Sensor::Range({3.0, 4.0}), 5.0);
  EXPECT_EQ(range.kind, MeasurementKind::kRange);
  EXPECT_EQ(range.sigma, Sensor::kDefaultRangeSigma);
  EXPECT_EQ(Measurement::PositionFix({1, 1}, Mat2::Identity()).dimension(), 2);
}

TEST(MeasurementTest, HandComputedPredictions) {
  const Measurement bearing = Measurement::FromSensor(Sensor::Bearing({1.0, 1.0}), 0.0);
  const Measurement range = Measurement::FromSensor(Sensor::Range({1.0, 1.0}), 0.0);
  // From (1, 1) to (4, 5): offset (3, 4), bearing atan2(4, 3), range 5.
  EXPECT_DOUBLE_EQ(PredictScalar(bearing, {4.0, 5.0}), std::atan2(4.0, 3.0));
  EXPECT_DOUBLE_EQ(PredictScalar(range, {4.0, 5.0}), 5.0);
  // Jacobians: bearing (-dy, dx) / r^2 = (-4, 3) / 25, range (dx, dy) / r = (3, 4) / 5.
  EXPECT_TRUE(Jacobian(bearing, {4.0, 5.0}).isApprox(Eigen::RowVector2d(-0.16, 0.12)));
  EXPECT_TRUE(Jacobian(range, {4.0, 5.0}).isApprox(Eigen::RowVector2d(0.6, 0.8)));
  // At the sensor neither is defined.
  EXPECT_FALSE(Jacobian(bearing, {1.0, 1.0}).allFinite());
  EXPECT_FALSE(Jacobian(range, {1.0, 1.0}).allFinite());
}

TEST(MeasurementTest, JacobianMatchesCentralDifferences) {
  const Vec2 at(-3.0, 7.5);
  const double h = 1e-6;
  for (const Sensor& sensor : {Sensor::Bearing({2.0, -1.0}), Sensor::Range({2.0, -1.0})}) {
    const Measurement z = Measurement::FromSensor(sensor, 0.0);
    const Eigen::RowVector2d J = Jacobian(z, at);
    for (int i = 0; i < 2; ++i) {
      const Vec2 step = h * Vec2::Unit(i);
      const double numeric = (PredictScalar(z, at + step) - PredictScalar(z, at - step)) / (2 * h);
      EXPECT_NEAR(J[i], numeric, 1e-8) << SensorKindName(sensor.kind) << " " << i;
    }
  }
}

TEST(MeasurementTest, BearingResidualsAreWrapped) {
  Measurement bearing = Measurement::FromSensor(Sensor::Bearing({0.0, 0.0}), kPi - 0.01);
  // Measured just below +pi, predicted just above -pi: across the cut they
  // are 0.02 apart, the measurement clockwise of the prediction, so the
  // residual is -0.02, not 2 pi - 0.02.
  EXPECT_NEAR(Residual(bearing, -kPi + 0.01), -0.02, 1e-12);
  bearing.value = -kPi + 0.01;
  EXPECT_NEAR(Residual(bearing, kPi - 0.01), 0.02, 1e-12);
  bearing.value = 0.3 + 4 * kPi;  // an unwrapped value is fine too
  EXPECT_NEAR(Residual(bearing, 0.1), 0.2, 1e-12);
  // Ranges are not angles.
  const Measurement range = Measurement::FromSensor(Sensor::Range({0.0, 0.0}), 10.0);
  EXPECT_DOUBLE_EQ(Residual(range, 3.0), 7.0);
}

TEST(MeasurementTest, UsabilityChecks) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::string why;
  EXPECT_TRUE(Measurement::FromSensor(Sensor::Bearing({0, 0}), 1.0).IsUsable(&why));
  EXPECT_FALSE(Measurement::FromSensor(Sensor::Bearing({0, 0}), nan).IsUsable(&why));
  EXPECT_NE(why.find("not finite"), std::string::npos);
  EXPECT_FALSE(Measurement::FromSensor(Sensor::Range({0, inf}), 1.0).IsUsable(&why));
  Sensor noiseless = Sensor::Range({0, 0});
  noiseless.sigma = 0.0;
  EXPECT_FALSE(Measurement::FromSensor(noiseless, 1.0).IsUsable(&why));
  EXPECT_NE(why.find("sigma"), std::string::npos);

  EXPECT_TRUE(Measurement::PositionFix({1, 2}, Mat2::Identity()).IsUsable(&why));
  EXPECT_FALSE(Measurement::PositionFix({1, nan}, Mat2::Identity()).IsUsable(&why));
  Mat2 lopsided;
  lopsided << 1.0, 0.5, 0.4, 1.0;
  EXPECT_FALSE(Measurement::PositionFix({1, 2}, lopsided).IsUsable(&why));
  EXPECT_NE(why.find("symmetric"), std::string::npos);
  Mat2 singular;
  singular << 1.0, 1.0, 1.0, 1.0;  // det 0
  EXPECT_FALSE(Measurement::PositionFix({1, 2}, singular).IsUsable(&why));
  EXPECT_NE(why.find("positive definite"), std::string::npos);
}

}  // namespace
}  // namespace foa::filters
