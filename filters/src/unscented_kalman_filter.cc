#include "foa/filters/unscented_kalman_filter.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "internal/joseph_update.h"
#include "internal/linear_algebra.h"
#include "internal/measurement_selection.h"
#include "internal/stacked_measurements.h"

namespace foa::filters {

template <MotionModel Motion>
UpdateReport UnscentedKalmanFilter<Motion>::Update(std::span<const Measurement> measurements) {
  UpdateReport report;
  std::vector<Measurement> kept = internal::SelectMeasurements(
      measurements, "UnscentedKalmanFilter", internal::AcceptAll, &report);
  if (kept.empty()) return report;
  const internal::StackedMeasurements stack(std::move(kept));

  constexpr int n = Motion::kStateSize;
  const int m = stack.dimension();
  const State& x = this->mean_;
  const StateMatrix& P = this->covariance_;
  // alpha = 1, beta = 2, kappa = 0, so lambda = alpha^2 (n + kappa) - n = 0:
  // the 2n outer points x +- sqrt(n) L_j carry weight 1 / (2n) each; the
  // centre has mean weight lambda / (n + lambda) = 0 and covariance weight
  // 1 - alpha^2 + beta = 2.
  const StateMatrix spread = std::sqrt(static_cast<double>(n)) * internal::SquareRoot(P);
  const double outer_weight = 1.0 / (2 * n);
  constexpr double kCentreCovarianceWeight = 2.0;

  // Outer point j is x + spread_j for j < n and x - spread_(j-n) after.
  auto offset_of = [&spread](int j) -> State {
    return j < n ? State(spread.col(j)) : State(-spread.col(j - n));
  };
  const Eigen::VectorXd centre = stack.Predict(x.template head<2>());
  Eigen::MatrixXd outer(m, 2 * n);
  for (int j = 0; j < 2 * n; ++j) {
    outer.col(j) = stack.Predict((x + offset_of(j)).template head<2>());
  }

  // The mean of the bearings as wrapped offsets from h(x): a cloud across
  // the -pi/pi cut averages to the cut.
  Eigen::VectorXd z_mean = centre;
  for (int j = 0; j < 2 * n; ++j) z_mean += outer_weight * stack.Difference(outer.col(j), centre);

  const Eigen::VectorXd centre_deviation = stack.Difference(centre, z_mean);
  Eigen::MatrixXd P_zz = kCentreCovarianceWeight * centre_deviation * centre_deviation.transpose();
  Eigen::Matrix<double, n, Eigen::Dynamic> P_xz =
      Eigen::Matrix<double, n, Eigen::Dynamic>::Zero(n, m);
  for (int j = 0; j < 2 * n; ++j) {
    const Eigen::VectorXd deviation = stack.Difference(outer.col(j), z_mean);
    P_zz += outer_weight * deviation * deviation.transpose();
    P_xz += outer_weight * offset_of(j) * deviation.transpose();
  }

  // Statistical linearisation: H = P_xz^T P^-1 and the part of P_zz it does
  // not explain, Omega = P_zz - H P_xz >= 0 (clamped against rounding).
  const internal::MeasurementMatrix<n> H = P.ldlt().solve(P_xz).transpose();
  const Eigen::MatrixXd omega = internal::PsdProjection(Eigen::MatrixXd(P_zz - H * P_xz));
  const Eigen::VectorXd residual = stack.Difference(stack.values(), z_mean);
  internal::FuseOrReject<n>("UnscentedKalmanFilter", H, stack.noise() + omega, residual,
                            &this->mean_, &this->covariance_, &report);
  return report;
}

template class UnscentedKalmanFilter<RandomWalk>;
template class UnscentedKalmanFilter<ConstantVelocity>;

}  // namespace foa::filters
