#include "foa/plugins/metrics/bearing_gdop_metric.h"

#include "foa/measurement_information.h"

namespace foa::plugins {

double BearingGdopMetric::PairError(const Sensor& a, const Sensor& b,
                                    const TargetBelief& belief) const {
  if (a.kind != SensorKind::kBearing || b.kind != SensorKind::kBearing) return kInfiniteError;
  // SineOfAngle is 0 for a target at a camera as well as for parallel lines.
  const double sine = SineOfAngle(a.position, belief.mean, b.position);
  if (!(sine > 0)) return kInfiniteError;
  const double r_a = (belief.mean - a.position).norm();
  const double r_b = (belief.mean - b.position).norm();
  return FiniteOrInfinite((a.sigma * b.sigma) * (r_a * r_b) / sine);
}

}  // namespace foa::plugins
