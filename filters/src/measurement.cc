#include "foa/filters/measurement.h"

#include <cmath>

namespace foa::filters {

const char* MeasurementKindName(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::kBearing:
      return "bearing";
    case MeasurementKind::kRange:
      return "range";
    case MeasurementKind::kPositionFix:
      return "position-fix";
  }
  return "unknown";
}

Measurement Measurement::FromSensor(const Sensor& sensor, double value) {
  Measurement measurement;
  measurement.kind =
      sensor.kind == SensorKind::kBearing ? MeasurementKind::kBearing : MeasurementKind::kRange;
  measurement.sensor_position = sensor.position;
  measurement.sigma = sensor.sigma;
  measurement.value = value;
  return measurement;
}

Measurement Measurement::PositionFix(const Vec2& position, const Mat2& covariance) {
  Measurement measurement;
  measurement.kind = MeasurementKind::kPositionFix;
  measurement.fix = position;
  measurement.fix_covariance = covariance;
  return measurement;
}

bool Measurement::IsUsable(std::string* why) const {
  auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (kind == MeasurementKind::kPositionFix) {
    if (!fix.allFinite()) return fail("position fix is not finite");
    const Mat2& R = fix_covariance;
    if (!R.allFinite()) return fail("position fix covariance is not finite");
    if (R(0, 1) != R(1, 0)) return fail("position fix covariance is not symmetric");
    // A symmetric 2x2 matrix is positive definite iff R00 > 0 and det > 0.
    if (!(R(0, 0) > 0) || !(R(0, 0) * R(1, 1) - R(0, 1) * R(1, 0) > 0)) {
      return fail("position fix covariance is not positive definite");
    }
    return true;
  }
  if (!std::isfinite(value)) return fail("measured value is not finite");
  if (!sensor_position.allFinite()) return fail("sensor position is not finite");
  if (!std::isfinite(sigma) || !(sigma > 0)) return fail("sigma must be finite and > 0");
  return true;
}

double PredictScalar(const Measurement& measurement, const Vec2& position) {
  const Vec2 offset = position - measurement.sensor_position;
  return measurement.kind == MeasurementKind::kBearing ? std::atan2(offset.y(), offset.x())
                                                       : offset.norm();
}

double Residual(const Measurement& measurement, double predicted) {
  const double residual = measurement.value - predicted;
  return measurement.kind == MeasurementKind::kBearing ? WrapAngle(residual) : residual;
}

Eigen::RowVector2d Jacobian(const Measurement& measurement, const Vec2& position) {
  const Vec2 offset = position - measurement.sensor_position;
  const double r2 = offset.squaredNorm();
  if (measurement.kind == MeasurementKind::kBearing) {
    // d atan2(dy, dx) = (dx ddy - dy ddx) / r^2.
    return Eigen::RowVector2d(-offset.y(), offset.x()) / r2;
  }
  return offset.transpose() / std::sqrt(r2);
}

}  // namespace foa::filters
