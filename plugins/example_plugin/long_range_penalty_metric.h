// LongRangePenaltyMetric: the example plugin's metric, "long-range-penalty"
// — the spread of a pair's position fix, penalised when the sensors are far
// from the target.
//
// The information model (measurement_information.h) says that a range
// sensor is as good at 100 m as at 1 m, and a camera loses accuracy only as
// r^2. Real sensors also lose signal, resolution and association with
// distance. This metric charges for that on top of the model:
//
//   E(a, b, k) = sqrt(det P) * (1 + (r_a + r_b) / (2 L)),   in m^2,
//
// with P = (P0^-1 + I_a + I_b)^-1 the posterior position covariance (the
// target's prior fused with both measurements, foa::PosteriorCovariance),
// r_a, r_b the distances from the sensors to the target's mean, and L the
// penalty scale: a pair at a mean range of L counts twice its spread. For two
// bearings and no prior, sqrt(det P) is the built-in "bearing-gdop"
// sigma_a sigma_b r_a r_b / |sin theta|; for two ranges, sigma_a sigma_b / |sin theta|.
//
//   foa::plugins::LongRangePenaltyMetric metric;          // L = 10 m
//   foa::Sensor a = foa::Sensor::Range({0, 0}), b = foa::Sensor::Range({4, 0});
//   foa::TargetBelief target;
//   target.mean = {2, 2};
//   double error = metric.PairError(a, b, target);   // 1 * (1 + sqrt(8) / 10) = 1.2828 m^2
//
// It is written on the PairErrorMetric adapter (error_metric.h): one method
// rating one pair. A plugin author starts here; the per-target "build once,
// query many" interface (ErrorMetric::EvaluatePairs) is for metrics whose
// per-sensor work is expensive.
//
// Warnings:
//  1. +inf when the target is at a sensor or the pair cannot fix the position
//     (no prior and parallel lines of sight), as for the built-in posterior
//     metrics; never NaN.
//  2. Occluders and fields of view are not consulted: visibility is the
//     ValidTrackBuilder's job.
#pragma once

#include "foa/error_metric.h"

namespace foa::plugins {

class LongRangePenaltyMetric : public PairErrorMetric {
 public:
  // `scale`: L in the formula, m, finite and > 0.
  explicit LongRangePenaltyMetric(double scale = 10.0);

  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override;

  double scale() const { return scale_; }

 private:
  double scale_;
};

}  // namespace foa::plugins
