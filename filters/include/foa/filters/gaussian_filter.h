// GaussianFilter: the part the Kalman filter, the EKF and the UKF share — a
// Gaussian belief N(mean, covariance) over a motion model's state, and its
// prediction.
//
// Both motion models are linear (motion_model.h), so the prediction is the
// Kalman one for all three filters, with the control input u ~ N(value, U)
// through the input gain G (filter.h):
//   mean <- F mean + G u,   covariance <- F covariance F^T + Q + G U G^T.
// For the UKF this is not a shortcut: the unscented transform of a linear
// map is exact, so sigma points would give the same moments.
//
//   foa::filters::ExtendedKalmanFilter<foa::filters::RandomWalk> ekf(
//       foa::filters::RandomWalk{0.5}, foa::Vec2(3, 4), 0.25 * foa::Mat2::Identity());
//   ekf.Predict(1.0);
//   Eigen::Matrix2d P = ekf.covariance();
//
// Warnings:
//  1. The covariance is kept exactly symmetric and, through the Joseph-form
//     update, positive semi-definite; the constructor checks that the
//     initial covariance is symmetric PSD and finite (FOA_CHECK).
//  2. Compiled for RandomWalk and ConstantVelocity.
#pragma once

#include "foa/filters/filter.h"
#include "foa/filters/motion_model.h"

namespace foa::filters {

template <MotionModel Motion>
class GaussianFilter : public Filter {
 public:
  using State = typename Motion::State;
  using StateMatrix = typename Motion::StateMatrix;
  static constexpr int kStateSize = Motion::kStateSize;

  using Filter::Predict;
  void Predict(double dt, const ControlInput& control) final;
  TargetBelief belief() const final;
  Vec2 PositionMean() const final { return mean_.template head<2>(); }

  const State& mean() const { return mean_; }
  const StateMatrix& covariance() const { return covariance_; }
  const Motion& motion() const { return motion_; }

 protected:
  GaussianFilter(Motion motion, const State& mean, const StateMatrix& covariance);

  Motion motion_;
  State mean_;
  StateMatrix covariance_;
};

extern template class GaussianFilter<RandomWalk>;
extern template class GaussianFilter<ConstantVelocity>;

}  // namespace foa::filters
