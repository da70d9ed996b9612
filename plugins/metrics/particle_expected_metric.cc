#include "foa/plugins/metrics/particle_expected_metric.h"

#include <limits>

#include "metrics/line_of_sight_sums.h"

namespace foa::plugins {

std::optional<Mat2> ParticleAveragedInformation(const Sensor& sensor,
                                                const Eigen::Matrix2Xd& particles,
                                                const Eigen::VectorXd& weights) {
  FOA_DCHECK(particles.cols() == weights.size());
  // The information of measurement_information.h without its 1 / sigma^2,
  // applied once below: a range gives u u^T = d d^T / r^2, a bearing
  // u_perp u_perp^T / r^2, whose entries are those of d d^T / r^4
  // rearranged.
  const bool bearing = sensor.kind == SensorKind::kBearing;
  const internal::LineOfSightSums sums = internal::SumLinesOfSight(
      sensor.kind, sensor.position.x(), sensor.position.y(), particles.data(), weights.data(),
      static_cast<int>(particles.cols()));
  if (!(sums.weight > 0)) return std::nullopt;
  Mat2 information;
  if (bearing) {
    // d_perp = (-dy, dx): d_perp d_perp^T = [dy^2 -dx dy; -dx dy dx^2].
    information << sums.yy, -sums.xy, -sums.xy, sums.xx;
  } else {
    information << sums.xx, sums.xy, sums.xy, sums.yy;
  }
  information /= sums.weight * sensor.sigma * sensor.sigma;
  if (!information.allFinite()) return std::nullopt;
  return information;
}

std::optional<Mat2> ParticleCovariance(const Eigen::Matrix2Xd& particles,
                                       const Eigen::VectorXd& weights) {
  FOA_DCHECK(particles.cols() == weights.size());
  const double total = weights.sum();
  if (!(total > 0) || !std::isfinite(total)) return std::nullopt;
  const Vec2 mean = particles * weights / total;
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (Eigen::Index p = 0; p < particles.cols(); ++p) {
    const double dx = particles(0, p) - mean.x();
    const double dy = particles(1, p) - mean.y();
    xx += weights[p] * dx * dx;
    xy += weights[p] * dx * dy;
    yy += weights[p] * dy * dy;
  }
  Mat2 covariance;
  covariance << xx, xy, xy, yy;
  covariance /= total;
  if (!covariance.allFinite()) return std::nullopt;
  return covariance;
}

std::unique_ptr<ErrorMetric> MakeParticleExpectedMetric(CovarianceFunctional functional) {
  switch (functional) {
    case CovarianceFunctional::kDeterminant:
      return std::make_unique<ParticleExpectedMetric<Determinant>>();
    case CovarianceFunctional::kTrace:
      return std::make_unique<ParticleExpectedMetric<Trace>>();
    case CovarianceFunctional::kMaxEigenvalue:
      return std::make_unique<ParticleExpectedMetric<MaxEigenvalue>>();
  }
  FOA_CHECK(false) << "unknown CovarianceFunctional " << static_cast<int>(functional);
  return nullptr;
}

}  // namespace foa::plugins
