// BearingGdopMetric: the spread of the position fix from two bearings,
// sqrt(det P) with P the covariance of the triangulated position (Appendix
// A's determinant criterion, equation A.1, for two bearing sensors).
//
// Each bearing contributes the information u_perp u_perp^T / (sigma^2 r^2)
// (measurement_information.h); for two of them det P^-1 =
// sin^2 theta / (sigma_a^2 r_a^2 sigma_b^2 r_b^2), so
//
//   sqrt(det P) = sigma_a sigma_b r_a r_b / |sin theta|,   in m^2,
//
// with r the distances to the target and theta the angle a-k-b. It is the
// area scale of the error ellipse: it grows with distance and as the lines of
// sight become parallel, everywhere in the plane, which makes it the bearing
// metric for general geometry (the stereo metric assumes targets well clear
// of the cameras' line). Equal to sqrt of "posterior-det" for a target
// without a prior covariance.
//
//   foa::plugins::BearingGdopMetric metric;
//   foa::Sensor a = foa::Sensor::Bearing({0, 0}), b = foa::Sensor::Bearing({4, 0});
//   a.sigma = b.sigma = 0.01;
//   foa::TargetBelief target;
//   target.mean = {2, 2};
//   double error = metric.PairError(a, b, target);   // 0.01^2 * 8 / 1 = 8e-4 m^2
//
// Warnings:
//  1. +inf when sin theta == 0 (the target on the cameras' line, or
//     coincident cameras), when the target is at a camera, and for a pair
//     with a range sensor.
//  2. The belief's covariance is ignored: this is the error of the two
//     bearings alone. "posterior-det" fuses the prior.
#pragma once

#include "foa/error_metric.h"

namespace foa::plugins {

class BearingGdopMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override;
};

}  // namespace foa::plugins
