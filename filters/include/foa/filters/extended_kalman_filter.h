// ExtendedKalmanFilter: the Kalman update with the measurement models
// linearised at the predicted mean — bearings, ranges and position fixes.
//
// All the measurements of one Update() are stacked into z, with h(x), the
// Jacobian H = dh/dx at the predicted mean and R block-diagonal; the
// residual z - h(x) has its bearing components wrapped to [-pi, pi), so a
// target across the -pi/pi cut of a bearing is no jump. Then the Joseph-form
// update of kalman_filter.h. For a position fix h is linear and H exact: on
// a linear-Gaussian problem the EKF is the Kalman filter. O(n^3 + m^3) for
// an n-dimensional state and m stacked measurement components.
//
//   foa::filters::ExtendedKalmanFilter<foa::filters::ConstantVelocity> ekf(
//       foa::filters::ConstantVelocity{0.1}, x0, P0);
//   ekf.Predict(1.0);
//   std::vector<foa::filters::Measurement> z = {
//       foa::filters::Measurement::FromSensor(camera_a, 0.31),
//       foa::filters::Measurement::FromSensor(camera_b, 1.72)};
//   ekf.Update(z);
//
// Warnings:
//  1. Linearisation: with a prior much wider than the measurement's
//     curvature scale (a bearing sensor closer than the prior's spread) the
//     EKF can be overconfident; the UKF or the particle filter cope better.
//  2. A bearing or range whose sensor sits at the predicted position has no
//     Jacobian: it is rejected with a warning.
//  3. Compiled for RandomWalk and ConstantVelocity.
#pragma once

#include "foa/filters/gaussian_filter.h"

namespace foa::filters {

template <MotionModel Motion>
class ExtendedKalmanFilter final : public GaussianFilter<Motion> {
 public:
  using typename GaussianFilter<Motion>::State;
  using typename GaussianFilter<Motion>::StateMatrix;

  ExtendedKalmanFilter(Motion motion, const State& mean, const StateMatrix& covariance)
      : GaussianFilter<Motion>(motion, mean, covariance) {}

  UpdateReport Update(std::span<const Measurement> measurements) override;
};

extern template class ExtendedKalmanFilter<RandomWalk>;
extern template class ExtendedKalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
