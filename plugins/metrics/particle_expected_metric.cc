#include "foa/plugins/metrics/particle_expected_metric.h"

#include <limits>

namespace foa::plugins {
namespace {

// The weighted sums over the particles of d d^T / r^2 (range) or
// d d^T / r^4 (bearing), d = x_p - sensor, r = |d|, and the weight summed.
struct LineOfSightSums {
  double xx = 0.0;
  double xy = 0.0;
  double yy = 0.0;
  double weight = 0.0;
};

// One pass over the flat particle array (column-major: x0 y0 x1 y1 ...). The
// information of measurement_information.h without its 1 / sigma^2, which
// the caller applies once: a range gives u u^T = d d^T / r^2, a bearing
// u_perp u_perp^T / r^2, whose entries are those of d d^T / r^4 rearranged.
template <SensorKind kKind>
LineOfSightSums SumLinesOfSight(const Vec2& sensor, const Eigen::Matrix2Xd& particles,
                                const Eigen::VectorXd& weights) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double* position = particles.data();
  const double* weight = weights.data();
  const Eigen::Index count = particles.cols();
  LineOfSightSums sums;
  for (Eigen::Index p = 0; p < count; ++p) {
    const double dx = position[2 * p] - sensor.x();
    const double dy = position[2 * p + 1] - sensor.y();
    const double r2 = dx * dx + dy * dy;
    // At the sensor (r = 0) or beyond double range: no defined measurement.
    if (!(r2 > 0) || !(r2 < kInfinity)) continue;
    const double scale = kKind == SensorKind::kRange ? weight[p] / r2 : weight[p] / (r2 * r2);
    const double xx = scale * dx * dx;
    const double yy = scale * dy * dy;
    // A bearing so close that 1 / r^4 overflows: its information is not finite.
    if (!std::isfinite(xx + yy)) continue;
    sums.xx += xx;
    sums.xy += scale * dx * dy;
    sums.yy += yy;
    sums.weight += weight[p];
  }
  return sums;
}

}  // namespace

std::optional<Mat2> ParticleAveragedInformation(const Sensor& sensor,
                                                const Eigen::Matrix2Xd& particles,
                                                const Eigen::VectorXd& weights) {
  FOA_DCHECK(particles.cols() == weights.size());
  const bool bearing = sensor.kind == SensorKind::kBearing;
  const LineOfSightSums sums =
      bearing ? SumLinesOfSight<SensorKind::kBearing>(sensor.position, particles, weights)
              : SumLinesOfSight<SensorKind::kRange>(sensor.position, particles, weights);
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
