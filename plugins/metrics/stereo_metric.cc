#include "foa/plugins/metrics/stereo_metric.h"

#include <cmath>

#include "foa/check.h"
#include "foa/geometry.h"
#include "foa/measurement_information.h"

namespace foa::plugins {

StereoMetric::StereoMetric(int depth_power) : depth_power_(depth_power) {
  FOA_CHECK(depth_power == 1 || depth_power == 2)
      << "depth_power is " << depth_power << "; the stereo metric is Z / b (1) or Z^2 / b (2)";
}

double StereoMetric::PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const {
  if (a.kind != SensorKind::kBearing || b.kind != SensorKind::kBearing) return kInfiniteError;
  const double baseline = (a.position - b.position).norm();
  // |Cross(a - k, b - k)| is twice the area of the triangle a-k-b, baseline
  // times depth; written with k as the corner it is bitwise symmetric in a, b.
  const double twice_area = std::abs(Cross(a.position - belief.mean, b.position - belief.mean));
  if (!(baseline > 0) || !(twice_area > 0)) return kInfiniteError;
  const double depth = twice_area / baseline;
  return FiniteOrInfinite((depth_power_ == 1 ? depth : depth * depth) / baseline);
}

}  // namespace foa::plugins
