#include "foa/target_belief.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace foa {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

}  // namespace

bool TargetBelief::IsValid(std::string* why) const {
  if (!mean.allFinite()) return Fail(why, "position: must be finite");
  if (covariance) {
    const Mat2& c = *covariance;
    if (!c.allFinite()) return Fail(why, "covariance: must be finite");
    const double scale = c.cwiseAbs().maxCoeff();
    if (std::abs(c(0, 1) - c(1, 0)) > 1e-9 * scale) {
      return Fail(why, "covariance: must be symmetric");
    }
    const double smallest = Eigen::SelfAdjointEigenSolver<Mat2>(c).eigenvalues().minCoeff();
    if (smallest < -1e-12 * scale) {
      return Fail(why, "covariance: must be positive semi-definite (an eigenvalue is " +
                           std::to_string(smallest) + ")");
    }
  }
  if (particles.cols() != weights.size()) {
    return Fail(why, "particles: count differs from the weights' count");
  }
  if (!particles.allFinite() || !weights.allFinite()) {
    return Fail(why, "particles: must be finite");
  }
  if (weights.size() > 0 && weights.minCoeff() < 0) {
    return Fail(why, "weights: must be >= 0");
  }
  return true;
}

}  // namespace foa
