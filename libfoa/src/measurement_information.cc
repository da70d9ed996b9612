#include "foa/measurement_information.h"

#include <algorithm>
#include <cmath>

namespace foa {

std::optional<Mat2> MeasurementInformation(const Sensor& sensor, const Vec2& at) {
  const Vec2 offset = at - sensor.position;
  const double r = offset.norm();
  if (!(r > 0) || !std::isfinite(r)) return std::nullopt;
  const Vec2 u = offset / r;
  Mat2 information;
  if (sensor.kind == SensorKind::kBearing) {
    // H = u_perp^T / r: a bearing senses motion across the line of sight.
    const Vec2 u_perp(-u.y(), u.x());
    information = u_perp * u_perp.transpose() / (sensor.sigma * sensor.sigma * r * r);
  } else {
    // H = u^T: a range senses motion along the line of sight.
    information = u * u.transpose() / (sensor.sigma * sensor.sigma);
  }
  if (!information.allFinite()) return std::nullopt;
  return information;
}

std::optional<Mat2> PosteriorCovariance(const std::optional<Mat2>& prior_covariance,
                                        const Mat2& information) {
  // Closed-form 2x2 inverse: M^-1 = adj(M) / det(M).
  auto inverse = [](const Mat2& m) -> std::optional<Mat2> {
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    if (!(det > 0) || !std::isfinite(det)) return std::nullopt;
    Mat2 adjugate;
    adjugate << m(1, 1), -m(0, 1), -m(1, 0), m(0, 0);
    return adjugate / det;
  };
  std::optional<Mat2> posterior;
  if (!prior_covariance) {
    posterior = inverse(information);
  } else {
    // (P0^-1 + I)^-1 = (Id + P0 I)^-1 P0. The eigenvalues of P0 I are those
    // of P0^1/2 I P0^1/2 >= 0, so det(Id + P0 I) >= 1: always invertible.
    const Mat2& prior = *prior_covariance;
    const std::optional<Mat2> gain = inverse(Mat2::Identity() + prior * information);
    if (gain) posterior = *gain * prior;
  }
  if (!posterior || !posterior->allFinite()) return std::nullopt;
  // Exact arithmetic gives a symmetric matrix; rounding may not.
  const double off_diagonal = 0.5 * ((*posterior)(0, 1) + (*posterior)(1, 0));
  (*posterior)(0, 1) = (*posterior)(1, 0) = off_diagonal;
  return posterior;
}

double SineOfAngle(const Vec2& a, const Vec2& k, const Vec2& b) {
  const Vec2 to_a = a - k;
  const Vec2 to_b = b - k;
  // |Cross(u, v)| = |u| |v| |sin|. Swapping a and b negates the cross product
  // exactly, so the result is bitwise symmetric.
  const double sine = std::abs(Cross(to_a, to_b)) / (to_a.norm() * to_b.norm());
  return std::isfinite(sine) ? std::min(sine, 1.0) : 0.0;
}

}  // namespace foa
