// The Kalman measurement update in Joseph form, shared by the Kalman
// filter, the EKF and the UKF.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "foa/filters/filter.h"
#include "foa/logger.h"
#include "linear_algebra.h"

namespace foa::filters::internal {

template <int N>
using MeasurementMatrix = Eigen::Matrix<double, Eigen::Dynamic, N>;

// With S = H P H^T + R and K = P H^T S^-1:
//   mean <- mean + K residual,  P <- (I - K H) P (I - K H)^T + K R K^T.
// The Joseph form is a sum of two PSD terms, so P stays PSD under rounding
// (the short form (I - K H) P does not); it is symmetrised exactly. False,
// with mean and P untouched, when S is not positive definite or the result
// is not finite.
template <int N>
bool JosephUpdate(const MeasurementMatrix<N>& H, const Eigen::MatrixXd& R,
                  const Eigen::VectorXd& residual, Eigen::Matrix<double, N, 1>* mean,
                  Eigen::Matrix<double, N, N>* P) {
  using StateMatrix = Eigen::Matrix<double, N, N>;
  const Eigen::MatrixXd PHt = *P * H.transpose();
  const Eigen::LLT<Eigen::MatrixXd> S(Symmetrized(Eigen::MatrixXd(H * PHt + R)));
  if (S.info() != Eigen::Success) return false;
  // K = P H^T S^-1 = (S^-1 H P)^T, S and P symmetric.
  const Eigen::Matrix<double, N, Eigen::Dynamic> K = S.solve(PHt.transpose()).transpose();
  const Eigen::Matrix<double, N, 1> updated_mean = *mean + K * residual;
  const StateMatrix A = StateMatrix::Identity() - K * H;
  const StateMatrix updated_P =
      Symmetrized(StateMatrix(A * *P * A.transpose() + K * R * K.transpose()));
  if (!updated_mean.allFinite() || !updated_P.allFinite()) return false;
  *mean = updated_mean;
  *P = updated_P;
  return true;
}

// JosephUpdate; when it fails, a warning naming `filter`, and the measurements
// counted as fused in *report are counted as rejected instead.
template <int N>
void FuseOrReject(const char* filter, const MeasurementMatrix<N>& H, const Eigen::MatrixXd& R,
                  const Eigen::VectorXd& residual, Eigen::Matrix<double, N, 1>* mean,
                  Eigen::Matrix<double, N, N>* P, UpdateReport* report) {
  if (JosephUpdate<N>(H, R, residual, mean, P)) return;
  logger()->warn("{}: the update is numerically singular; {} measurements rejected", filter,
                 report->num_fused);
  report->num_rejected += report->num_fused;
  report->num_fused = 0;
}

}  // namespace foa::filters::internal
