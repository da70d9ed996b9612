// UnscentedKalmanFilter: the Kalman update with the measurement moments
// taken from 2n + 1 sigma points instead of a Jacobian (Julier and Uhlmann,
// "Unscented filtering and nonlinear estimation", Proc. IEEE 92(3), 2004).
//
// Sigma points x, x +- sqrt(n) L_i (L L^T = P, the scaled transform with
// alpha = 1, beta = 2, kappa = 0): mean weights 0 and 1/(2n), covariance
// weights 2 and 1/(2n) — all non-negative, so every sigma-point covariance
// is PSD. Each point goes through the stacked h; the predicted measurement
// mean averages bearings as offsets from h(mean), wrapped to [-pi, pi), so
// sigma points straddling the -pi/pi cut average to the cut, not to 0.
//
// The update is written in Joseph form through the statistical
// linearisation H = P_xz^T P^-1 (the regression of the sigma-point
// measurements on the state) and its residual covariance
// Omega = P_zz - H P_xz (>= 0, a Schur complement of the sigma-point joint
// covariance):
//   S = H P H^T + R + Omega = P_zz + R,   K = P_xz S^-1,
//   P <- (I - K H) P (I - K H)^T + K (R + Omega) K^T,
// equal to the textbook P - K S K^T in exact arithmetic, but a sum of PSD
// terms under rounding. For a linear h, Omega = 0 and this is the Kalman
// filter. O(n^3 + n m^2 + m^3) per update.
//
//   foa::filters::UnscentedKalmanFilter<foa::filters::ConstantVelocity> ukf(
//       foa::filters::ConstantVelocity{0.1}, x0, P0);
//   ukf.Predict(1.0);
//   ukf.Update(bearings);
//
// Warnings:
//  1. The prediction is the linear Kalman one (exact for both motion
//     models, see gaussian_filter.h).
//  2. Compiled for RandomWalk and ConstantVelocity.
#pragma once

#include "foa/filters/gaussian_filter.h"

namespace foa::filters {

template <MotionModel Motion>
class UnscentedKalmanFilter final : public GaussianFilter<Motion> {
 public:
  using typename GaussianFilter<Motion>::State;
  using typename GaussianFilter<Motion>::StateMatrix;

  UnscentedKalmanFilter(Motion motion, const State& mean, const StateMatrix& covariance)
      : GaussianFilter<Motion>(motion, mean, covariance) {}

  UpdateReport Update(std::span<const Measurement> measurements) override;
};

extern template class UnscentedKalmanFilter<RandomWalk>;
extern template class UnscentedKalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
