#include "foa/filters/extended_kalman_filter.h"

#include "internal/joseph_update.h"
#include "internal/measurement_selection.h"
#include "internal/stacked_measurements.h"

namespace foa::filters {

template <MotionModel Motion>
UpdateReport ExtendedKalmanFilter<Motion>::Update(std::span<const Measurement> measurements) {
  UpdateReport report;
  const Vec2 position = this->mean_.template head<2>();
  auto linearisable = [&position](const Measurement& measurement, std::string* why) {
    if (measurement.kind == MeasurementKind::kPositionFix ||
        Jacobian(measurement, position).allFinite()) {
      return true;
    }
    *why = "the predicted position is at the sensor, where the measurement has no Jacobian";
    return false;
  };
  std::vector<Measurement> kept =
      internal::SelectMeasurements(measurements, "ExtendedKalmanFilter", linearisable, &report);
  if (kept.empty()) return report;

  const internal::StackedMeasurements stack(std::move(kept));
  // H = [dh/dposition 0]: the measurements see the position only.
  internal::MeasurementMatrix<Motion::kStateSize> H =
      internal::MeasurementMatrix<Motion::kStateSize>::Zero(stack.dimension(), Motion::kStateSize);
  H.template leftCols<2>() = stack.Jacobian(position);
  const Eigen::VectorXd residual = stack.Difference(stack.values(), stack.Predict(position));
  internal::FuseOrReject<Motion::kStateSize>("ExtendedKalmanFilter", H, stack.noise(), residual,
                                             &this->mean_, &this->covariance_, &report);
  return report;
}

template class ExtendedKalmanFilter<RandomWalk>;
template class ExtendedKalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
