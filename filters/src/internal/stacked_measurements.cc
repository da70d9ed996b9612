#include "stacked_measurements.h"

#include <utility>

#include "foa/check.h"

namespace foa::filters::internal {

StackedMeasurements::StackedMeasurements(std::vector<Measurement> measurements)
    : measurements_(std::move(measurements)) {
  FOA_CHECK(!measurements_.empty()) << "no measurement to stack";
  int dimension = 0;
  for (const Measurement& measurement : measurements_) {
    offsets_.push_back(dimension);
    dimension += measurement.dimension();
  }
  values_.resize(dimension);
  noise_ = Eigen::MatrixXd::Zero(dimension, dimension);
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const Measurement& measurement = measurements_[i];
    const int at = offsets_[i];
    if (measurement.kind == MeasurementKind::kPositionFix) {
      values_.segment<2>(at) = measurement.fix;
      noise_.block<2, 2>(at, at) = measurement.fix_covariance;
    } else {
      values_[at] = measurement.value;
      noise_(at, at) = measurement.sigma * measurement.sigma;
    }
  }
}

Eigen::VectorXd StackedMeasurements::Predict(const Vec2& position) const {
  Eigen::VectorXd predicted(dimension());
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const Measurement& measurement = measurements_[i];
    if (measurement.kind == MeasurementKind::kPositionFix) {
      predicted.segment<2>(offsets_[i]) = position;
    } else {
      predicted[offsets_[i]] = PredictScalar(measurement, position);
    }
  }
  return predicted;
}

Eigen::VectorXd StackedMeasurements::Difference(const Eigen::VectorXd& a,
                                                const Eigen::VectorXd& b) const {
  Eigen::VectorXd difference = a - b;
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    if (measurements_[i].kind == MeasurementKind::kBearing) {
      difference[offsets_[i]] = WrapAngle(difference[offsets_[i]]);
    }
  }
  return difference;
}

Eigen::MatrixX2d StackedMeasurements::Jacobian(const Vec2& position) const {
  Eigen::MatrixX2d H(dimension(), 2);
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const Measurement& measurement = measurements_[i];
    if (measurement.kind == MeasurementKind::kPositionFix) {
      H.block<2, 2>(offsets_[i], 0) = Mat2::Identity();
    } else {
      H.row(offsets_[i]) = filters::Jacobian(measurement, position);
    }
  }
  return H;
}

}  // namespace foa::filters::internal
