#include "foa/plugins/metrics/range_gdop_metric.h"

#include "foa/measurement_information.h"

namespace foa::plugins {

double RangeGdopMetric::PairError(const Sensor& a, const Sensor& b,
                                  const TargetBelief& belief) const {
  if (a.kind != SensorKind::kRange || b.kind != SensorKind::kRange) return kInfiniteError;
  // SineOfAngle is 0 for a target at a sensor as well as for parallel lines.
  const double sine = SineOfAngle(a.position, belief.mean, b.position);
  return sine > 0 ? 1.0 / sine : kInfiniteError;
}

}  // namespace foa::plugins
