#include "foa/filters/kalman_filter.h"

#include "internal/joseph_update.h"
#include "internal/measurement_selection.h"

namespace foa::filters {

template <MotionModel Motion>
UpdateReport KalmanFilter<Motion>::Update(std::span<const Measurement> measurements) {
  UpdateReport report;
  auto fixes_only = [](const Measurement& measurement, std::string* why) {
    if (measurement.kind == MeasurementKind::kPositionFix) return true;
    *why = "the Kalman filter fuses position fixes only; use the EKF, UKF or particle filter";
    return false;
  };
  const std::vector<Measurement> fixes =
      internal::SelectMeasurements(measurements, "KalmanFilter", fixes_only, &report);
  if (fixes.empty()) return report;

  // z = H x + v: each fix observes the position, the first two components.
  const int dimension = 2 * static_cast<int>(fixes.size());
  internal::MeasurementMatrix<Motion::kStateSize> H =
      internal::MeasurementMatrix<Motion::kStateSize>::Zero(dimension, Motion::kStateSize);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(dimension, dimension);
  Eigen::VectorXd residual(dimension);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const int at = 2 * static_cast<int>(i);
    H.template block<2, 2>(at, 0) = Mat2::Identity();
    R.block<2, 2>(at, at) = fixes[i].fix_covariance;
    residual.segment<2>(at) = fixes[i].fix - this->mean_.template head<2>();
  }
  internal::FuseOrReject<Motion::kStateSize>("KalmanFilter", H, R, residual, &this->mean_,
                                             &this->covariance_, &report);
  return report;
}

template class KalmanFilter<RandomWalk>;
template class KalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
