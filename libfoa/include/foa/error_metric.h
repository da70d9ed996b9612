// ErrorMetric: the expected error of estimating a target's position with a
// pair of sensors — the cost c(i, j, k) of the paper's section 3.1.
//
// Two levels, as Ceres' CostFunction / AutoDiffCostFunction:
//  * ErrorMetric::EvaluatePairs, the low-level interface: all pairs of the
//    sensors that see one target at once, so a metric can do its per-(sensor,
//    target) work once (an information matrix, a particle average) and then
//    each pair in O(1) — build once, query many.
//  * PairErrorMetric, the convenient adapter: implement one method that
//    rates a single pair.
//
//   class BaselineMetric : public foa::PairErrorMetric {
//    public:
//     double PairError(const foa::Sensor& a, const foa::Sensor& b,
//                      const foa::TargetBelief&) const override {
//       double baseline = (a.position - b.position).norm();
//       return baseline > 0 ? 1.0 / baseline : foa::kInfiniteError;
//     }
//   };
//
// Warnings:
//  1. Thread safety: the builder calls one metric object from several
//     threads at once, for different targets. Evaluate must be const and
//     keep no mutable state.
//  2. +inf means "this pair cannot estimate this target" (degenerate
//     geometry, a sensor of the wrong kind). A metric never returns NaN or a
//     negative value; the conformance kit (foa/testing/metric_conformance.h)
//     checks it.
//  3. Errors are symmetric: the pair (a, b) and (b, a) rate the same.
#pragma once

#include <limits>
#include <span>

#include "foa/scene.h"
#include "foa/sensor.h"
#include "foa/target_belief.h"

namespace foa {

inline constexpr double kInfiniteError = std::numeric_limits<double>::infinity();

class ErrorMetric {
 public:
  virtual ~ErrorMetric() = default;

  // For the target `belief` and the sensors `sensors` (indices into
  // scene.sensors, ascending), writes the error of every pair to `errors`,
  // in the order (s0, s1), (s0, s2), ..., (s0, s[m-1]), (s1, s2), ...:
  // NumPairs(m) values.
  virtual void EvaluatePairs(const Scene& scene, const TargetBelief& belief,
                             std::span<const int> sensors, std::span<double> errors) const = 0;
};

// Rates one pair at a time; EvaluatePairs loops over the pairs.
class PairErrorMetric : public ErrorMetric {
 public:
  // The error of estimating `belief` with sensors a and b: finite >= 0 or
  // +inf, never NaN, symmetric in a and b.
  virtual double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const = 0;

  void EvaluatePairs(const Scene& scene, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const final;
};

// m (m - 1) / 2: the number of pairs of m sensors.
constexpr long long NumPairs(long long m) { return m * (m - 1) / 2; }

// The error of the single pair (a, b), a != b, through EvaluatePairs.
double PairError(const ErrorMetric& metric, const Scene& scene, const TargetBelief& belief, int a,
                 int b);

}  // namespace foa
