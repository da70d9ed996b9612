// The metric benchmark: how long a metric takes to rate N candidate
// (pair, target) triples, the figure `foa bench metric --candidates N`
// prints. The goal for "expected-posterior": 10^6 candidates in at
// most 50 ms.
//
// The scene: T targets, each seen by m sensors, so N = T m (m - 1) / 2;
// m = 20 (190 pairs per target, the foundation's benchmark family), fewer
// when N < 190. There are 2T sensors (at least m), half bearing (sigma 1
// degree) and half range (sigma 0.5 m), uniform in a square of 100 m^2 per
// target, and each target sees m distinct sensors drawn at random; each
// belief has a covariance (0.3-1 m standard deviations, random
// orientation) and, when asked, a particle cloud drawn from it. A metric's
// cost depends on m, T and the particle count, not on where things are.
//
//   foa::bench::MetricBenchmarkResult result =
//       foa::bench::RunMetricBenchmark(1'000'000, /*seed=*/1);
//   // {"candidates": result.candidates, "seconds": result.seconds}
//
// For other metrics, or to time repeatedly (Google Benchmark):
//
//   const foa::bench::MetricBenchmarkScene scene =
//       foa::bench::MakeMetricBenchmarkScene(100'000, /*particles_per_target=*/100, 1);
//   std::vector<double> errors(scene.num_candidates());
//   foa::bench::EvaluateMetricBenchmarkScene(*metric, scene, errors);
//
// Warnings:
//  1. N is rounded up to whole targets: `candidates` is what was evaluated,
//     between N and N + 189.
//  2. `seconds` is the wall time of the evaluation alone, one pass over all
//     targets on the calling thread; building the scene is not timed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "foa/error_metric.h"
#include "foa/scene.h"
#include "foa/target_belief.h"

namespace foa::bench {

struct MetricBenchmarkScene {
  Scene scene;
  std::vector<TargetBelief> beliefs;
  // m: the number of sensors seeing each target.
  int sensors_per_target = 0;
  // The sensors seeing target k, ascending: entries [k m, (k + 1) m).
  std::vector<int> target_sensors;

  int num_targets() const { return static_cast<int>(beliefs.size()); }
  long long num_candidates() const {
    return static_cast<long long>(beliefs.size()) * NumPairs(sensors_per_target);
  }
};

// A seeded scene with at least `candidates` (>= 0) candidate triples, and
// `particles_per_target` (>= 0) equally weighted particles in each belief.
MetricBenchmarkScene MakeMetricBenchmarkScene(long long candidates, int particles_per_target,
                                              std::uint64_t seed);

// Rates every pair of every target's sensors: `errors` (num_candidates()
// values) holds target 0's pairs in EvaluatePairs order, then target 1's, ...
void EvaluateMetricBenchmarkScene(const ErrorMetric& metric, const MetricBenchmarkScene& scene,
                                  std::span<double> errors);

struct MetricBenchmarkResult {
  long long candidates = 0;    // triples evaluated (warning 1)
  int targets = 0;             // T
  int sensors_per_target = 0;  // m
  double seconds = 0.0;        // wall time of the evaluation (warning 2)
  long long infinite = 0;      // triples rated +inf: 0 here, every belief has a covariance
};

// Times "expected-posterior" (the determinant) on a scene of
// MakeMetricBenchmarkScene(candidates, 0, seed).
MetricBenchmarkResult RunMetricBenchmark(long long candidates, std::uint64_t seed);

}  // namespace foa::bench
