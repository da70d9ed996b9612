// Measurement: one observation of a target that a filter fuses — a bearing
// or a range from a sensor, or a position fix — and the measurement models
// h(position) the filters linearise, sample or weigh with.
//
//  * bearing from a sensor at s: h = atan2(y - s_y, x - s_x), rad, noise sigma;
//  * range from a sensor at s:   h = |p - s|, m, noise sigma;
//  * position fix:               h = p, m, noise covariance R (2x2) — for
//    instance a pair's bearings merged by triangulation (paper 3.2.3).
// A pair's observation of a target is two measurements, one per sensor; the
// noise of different measurements is independent.
//
//   std::vector<foa::filters::Measurement> z = {
//       foa::filters::Measurement::FromSensor(camera_a, 0.31),   // rad
//       foa::filters::Measurement::FromSensor(camera_b, 1.72)};
//   filter.Update(z);
//
// Warnings:
//  1. Bearings live on the circle: residuals are wrapped to [-pi, pi) by
//     Residual(); a bearing value need not be wrapped itself.
//  2. A measurement with a non-finite value, sensor position or noise, a
//     sigma <= 0, or a fix covariance that is not symmetric positive definite
//     is unusable (IsUsable()); the filters reject it with a warning.
//  3. Bearing and range are undefined at the sensor itself: Jacobian() is then
//     non-finite, and an EKF rejects the measurement.
#pragma once

#include <Eigen/Core>
#include <string>

#include "foa/geometry.h"
#include "foa/sensor.h"

namespace foa::filters {

enum class MeasurementKind { kBearing, kRange, kPositionFix };

// "bearing", "range" or "position-fix".
const char* MeasurementKindName(MeasurementKind kind);

struct Measurement {
  MeasurementKind kind = MeasurementKind::kPositionFix;
  // Bearing and range: the sensor's position, m, and noise standard
  // deviation (rad for bearing, m for range), > 0.
  Vec2 sensor_position = Vec2::Zero();
  double sigma = 0.0;
  // Bearing and range: the measured value, rad or m.
  double value = 0.0;
  // Position fix: the measured position, m, and its noise covariance, m^2,
  // symmetric positive definite.
  Vec2 fix = Vec2::Zero();
  Mat2 fix_covariance = Mat2::Identity();

  // A bearing or range measured by `sensor` (its kind, position and sigma).
  static Measurement FromSensor(const Sensor& sensor, double value);
  static Measurement PositionFix(const Vec2& position, const Mat2& covariance);

  // 1 for bearing and range, 2 for a position fix.
  int dimension() const { return kind == MeasurementKind::kPositionFix ? 2 : 1; }

  // False, with why in *why (when not null), for the unusable measurements
  // of warning 2.
  bool IsUsable(std::string* why) const;
};

// h(position) for a bearing or range measurement: rad in (-pi, pi] or m.
double PredictScalar(const Measurement& measurement, const Vec2& position);

// measured - predicted for a bearing or range measurement; a bearing
// residual is wrapped to [-pi, pi), so measured pi - 0.01 against predicted
// -pi + 0.01 gives -0.02, not 2 pi - 0.02.
double Residual(const Measurement& measurement, double predicted);

// dh/dposition of a bearing or range measurement at `position`:
//  bearing (-dy, dx) / r^2, range (dx, dy) / r, with (dx, dy) = position - sensor.
// Non-finite (NaN) at the sensor, where the measurement is undefined.
Eigen::RowVector2d Jacobian(const Measurement& measurement, const Vec2& position);

}  // namespace foa::filters
