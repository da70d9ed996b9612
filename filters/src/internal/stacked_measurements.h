// Several measurements of one update stacked into one vector, as the EKF and
// the UKF fuse them: z, h(position), the position Jacobian and the
// block-diagonal noise covariance R. Bearing components are angles: their
// differences are wrapped.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "foa/filters/measurement.h"

namespace foa::filters::internal {

class StackedMeasurements {
 public:
  // Usable measurements (Measurement::IsUsable), at least one.
  explicit StackedMeasurements(std::vector<Measurement> measurements);

  int dimension() const { return static_cast<int>(values_.size()); }
  // z.
  const Eigen::VectorXd& values() const { return values_; }
  // R: sigma^2 for a bearing or range, the fix covariance for a fix.
  const Eigen::MatrixXd& noise() const { return noise_; }

  // h(position).
  Eigen::VectorXd Predict(const Vec2& position) const;
  // a - b with the bearing components wrapped to [-pi, pi).
  Eigen::VectorXd Difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // dh/dposition, dimension() x 2; non-finite rows for a bearing or range
  // whose sensor is at `position`.
  Eigen::MatrixX2d Jacobian(const Vec2& position) const;

 private:
  std::vector<Measurement> measurements_;
  std::vector<int> offsets_;  // first component of each measurement
  Eigen::VectorXd values_;
  Eigen::MatrixXd noise_;
};

}  // namespace foa::filters::internal
