// RangeGdopMetric: the geometric dilution of precision of a pair of range
// sensors, 1 / |sin theta| with theta the angle a-k-b at the target — the
// paper's cost for range sensors on a circle (section 3.3; Appendix A.2,
// equation A.5: the Jacobian of the two ranges has |det| = |sin theta|).
//
// 1 at right angles, growing without bound as the lines of sight become
// parallel. The paper's 1.42-approximation for sensors on a circle is stated
// for this metric.
//
//   foa::plugins::RangeGdopMetric metric;
//   foa::Sensor a = foa::Sensor::Range({0, 0}), b = foa::Sensor::Range({4, 0});
//   foa::TargetBelief target;
//   target.mean = {2, 2};
//   double error = metric.PairError(a, b, target);   // theta = 90 deg: 1
//
// Warnings:
//  1. +inf when sin theta == 0 (the target on the line through the sensors,
//     or coincident sensors), when the target is at a sensor, and for a pair
//     with a bearing sensor.
//  2. Dimensionless; sensor noise (sigma) and distances are ignored, as in
//     the paper. For noise-aware rating use "posterior-det" or "posterior-trace".
#pragma once

#include "foa/error_metric.h"

namespace foa::plugins {

class RangeGdopMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override;
};

}  // namespace foa::plugins
