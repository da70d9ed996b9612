// StereoMetric: the stereo-reconstruction error of a pair of cameras, depth
// over baseline — the paper's cost for cameras on a line (section 3.2,
// Z_k / l_ij) and its better approximation Z^2 / b (footnote 1, Appendix A.1,
// equation A.3: sigma_z = Z^2 / b sigma_delta).
//
// Z is the distance from the target's mean to the line through the two
// cameras and b = |a - b| the baseline; the error is Z / b (depth power 1,
// registered as "stereo-z-over-b") or Z^2 / b (power 2, "stereo-z2-over-b").
// Use it for rectified stereo pairs and for the paper's cameras-on-a-line
// setting, whose 2-approximation (Table 1) is stated for Z / b.
//
//   foa::plugins::StereoMetric metric(/*depth_power=*/1);
//   foa::Sensor a = foa::Sensor::Bearing({0, 0}), b = foa::Sensor::Bearing({4, 0});
//   foa::TargetBelief target;
//   target.mean = {2, 3};
//   double error = metric.PairError(a, b, target);   // Z / b = 3 / 4
//
// Warnings:
//  1. The paper assumes a clearance delta > 0 below every target (Z > delta).
//     Without it the metric is optimistic near the cameras' line: Z / b goes
//     to 0 as the target approaches the line, where triangulation actually
//     breaks down. For general geometry prefer "bearing-gdop" or the
//     "posterior-*" metrics, which grow there instead.
//  2. +inf for coincident cameras (b == 0), for a target exactly on the line
//     (Z == 0: triangulation is degenerate) and for a pair with a range sensor.
//  3. Units: Z / b is dimensionless, Z^2 / b is in metres. Sensor noise
//     (sigma) is ignored, as in the paper.
#pragma once

#include "foa/error_metric.h"

namespace foa::plugins {

class StereoMetric : public PairErrorMetric {
 public:
  // depth_power: 1 for Z / b, 2 for Z^2 / b; anything else fails a check.
  explicit StereoMetric(int depth_power);

  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override;

  int depth_power() const { return depth_power_; }

 private:
  int depth_power_;
};

}  // namespace foa::plugins
