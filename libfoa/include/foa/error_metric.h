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
// A metric whose every call has a fixed cost (one written in an interpreted
// language, one that launches a GPU kernel) may also override
// ErrorMetric::EvaluateBatch, the pairs of many targets in one call; the
// builder calls it once per thread's chunk of targets, and by default it
// calls EvaluatePairs once per target.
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
//  4. EvaluateBatch must give each target the errors EvaluatePairs gives it,
//     whatever else is in the batch: the builder's output does not depend on
//     how its targets were batched (thread count, chunk size).
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include "foa/scene.h"
#include "foa/sensor.h"
#include "foa/target_belief.h"

namespace foa {

inline constexpr double kInfiniteError = std::numeric_limits<double>::infinity();

// The pairs of several targets, for one ErrorMetric::EvaluateBatch call,
// as flat arrays: entry t (0 <= t < size()) is the target targets[t], whose
// belief is beliefs[targets[t]], seen by the sensors
// sensors[sensor_begin[t] .. sensor_begin[t + 1]) (indices into
// scene.sensors, ascending); its NumPairs(m) errors go to
// errors[pair_begin[t] .. pair_begin[t + 1]), in EvaluatePairs' order.
struct PairBatch {
  std::span<const TargetBelief> beliefs;       // every target of the step
  std::span<const int> targets;                // size() entries
  std::span<const int> sensors;                // sensor_begin[size()] sensors
  std::span<const std::int64_t> sensor_begin;  // size() + 1 offsets
  std::span<const std::int64_t> pair_begin;    // size() + 1 offsets
  std::span<double> errors;                    // pair_begin[size()] errors

  int size() const { return static_cast<int>(targets.size()); }
  const TargetBelief& belief(int t) const { return beliefs[targets[t]]; }
  std::span<const int> sensors_of(int t) const {
    return sensors.subspan(sensor_begin[t], sensor_begin[t + 1] - sensor_begin[t]);
  }
  std::span<double> errors_of(int t) const {
    return errors.subspan(pair_begin[t], pair_begin[t + 1] - pair_begin[t]);
  }
};

class ErrorMetric {
 public:
  virtual ~ErrorMetric() = default;

  // For the target `belief` and the sensors `sensors` (indices into
  // scene.sensors, ascending), writes the error of every pair to `errors`,
  // in the order (s0, s1), (s0, s2), ..., (s0, s[m-1]), (s1, s2), ...:
  // NumPairs(m) values.
  virtual void EvaluatePairs(const Scene& scene, const TargetBelief& belief,
                             std::span<const int> sensors, std::span<double> errors) const = 0;

  // Every entry of `batch` at once (warning 4). The default calls
  // EvaluatePairs once per entry, in order.
  virtual void EvaluateBatch(const Scene& scene, const PairBatch& batch) const;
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
