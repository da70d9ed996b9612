// KalmanFilter: the linear Kalman filter, for position fixes — a pair's
// bearings or ranges already merged into a position with a 2x2 covariance
// (triangulation.h; the paper's direct estimator, 3.2.3).
//
// z = H x + v with H = [I 0] (the position part of the state) and v ~ N(0, R):
//   S = H P H^T + R,  K = P H^T S^-1,  x <- x + K (z - H x),
//   P <- (I - K H) P (I - K H)^T + K R K^T        (Joseph form)
// — the optimal estimator for a linear-Gaussian system, and the reference the
// nonlinear filters are tested against. Several fixes in one Update() are
// stacked into one update. O(n^3) for an n-dimensional state.
//
//   foa::filters::KalmanFilter<foa::filters::ConstantVelocity> kf(
//       foa::filters::ConstantVelocity{0.1}, x0, P0);
//   kf.Predict(1.0);
//   std::vector<foa::filters::Measurement> fix = {
//       foa::filters::Measurement::PositionFix({3.1, 4.2}, 0.04 * foa::Mat2::Identity())};
//   kf.Update(fix);
//
// Warnings:
//  1. Bearing and range measurements are nonlinear: the Kalman filter
//     rejects them with a warning (use the EKF, the UKF or the particle
//     filter, or triangulate the pair first).
//  2. Compiled for RandomWalk and ConstantVelocity.
#pragma once

#include "foa/filters/gaussian_filter.h"

namespace foa::filters {

template <MotionModel Motion>
class KalmanFilter final : public GaussianFilter<Motion> {
 public:
  using typename GaussianFilter<Motion>::State;
  using typename GaussianFilter<Motion>::StateMatrix;

  KalmanFilter(Motion motion, const State& mean, const StateMatrix& covariance)
      : GaussianFilter<Motion>(motion, mean, covariance) {}

  UpdateReport Update(std::span<const Measurement> measurements) override;
};

extern template class KalmanFilter<RandomWalk>;
extern template class KalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
