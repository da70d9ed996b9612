// The metric conformance kit: the checks every ErrorMetric must pass, as a
// public GoogleTest header, so the author of a plugin metric runs the same
// suite the built-in metrics do (as Ceres' manifold_test_utils.h does for
// manifolds).
//
// ExpectMetricConformance(metric, scene, beliefs) evaluates every pair of
// the scene's sensors for every belief and checks that
//  1. range: every error is finite >= 0 or +inf, never NaN, and every slot
//     of the output is written (slots start as NaN);
//  2. single pair: EvaluatePairs over all m sensors gives, at each position
//     of its (s0, s1), (s0, s2), ... order, the error foa::PairError() gets
//     for that pair alone — per-target work is shared, never mixed up;
//  3. subset: evaluating a subset of the sensors gives the same errors as the
//     full call for the pairs they share;
//  4. symmetry: the pair rated with its sensors swapped (in a two-sensor copy
//     of the scene) gives the same error;
//  5. thread safety: several std::threads evaluating all targets at once get
//     bitwise the sequential result;
//  6. batch: one EvaluateBatch over every belief, in reverse order (all
//     sensors for one, the subset for the next, in turn), gives each target
//     bitwise its own EvaluatePairs result;
// and that EvaluatePairs with fewer than two sensors writes nothing and does
// not crash. Each check reports one failure naming how many pairs failed and
// the first of them. ExpectErrorGrowsAsGeometryWorsens() checks the one
// property only the author can state: for caller-given geometries ordered
// from best to worst, the error never decreases.
//
//   #include "foa/testing/metric_conformance.h"
//
//   TEST(MyMetric, Conforms) {
//     const foa::testing::MetricConformanceCase instance =
//         foa::testing::RandomMetricConformanceCase(12, 8, /*seed=*/1);
//     foa::testing::ExpectMetricConformance(MyMetric(), instance.scene, instance.beliefs);
//   }
//
//   TEST(MyMetric, FartherIsWorse) {
//     foa::testing::PairGeometry near{foa::Sensor::Bearing({0, 0}),
//                                     foa::Sensor::Bearing({4, 0}), {}};
//     near.belief.mean = {2, 2};
//     foa::testing::PairGeometry far = near;
//     far.belief.mean = {2, 20};
//     const foa::testing::PairGeometry best_to_worst[] = {near, far};
//     foa::testing::ExpectErrorGrowsAsGeometryWorsens(MyMetric(), best_to_worst);
//   }
//
// Warnings:
//  1. Link GoogleTest (GTest::gtest) into the test that includes this header;
//     foa::core itself does not depend on it.
//  2. Comparisons 2-4 allow a relative difference of
//     MetricConformanceOptions::relative_tolerance (for metrics whose rounding
//     depends on the order of their operands); +inf must match +inf exactly.
//     Check 5 is exact: a const, stateless metric is deterministic.
//  3. A passing thread-safety check is evidence, not proof: a race may not
//     show in one run. Run the tests under ThreadSanitizer as well.
//  4. The cost is O(n m^2) metric evaluations for n beliefs and m sensors, times
//     the number of rounds of the thread check: keep scenes to a few dozen
//     sensors.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/sensor.h"
#include "foa/target_belief.h"
#include "foa/testing/random_instances.h"

namespace foa::testing {

struct MetricConformanceOptions {
  // Largest relative difference, >= 0, between two evaluations of one pair
  // in the single-pair, subset and symmetry checks; 0 demands equality.
  double relative_tolerance = 1e-12;
  // Threads evaluating concurrently in the thread-safety check, >= 2.
  int num_threads = 4;
  // Passes each thread makes over all the beliefs, >= 1.
  int num_rounds = 3;
};

// One pair of sensors and a target, for ExpectErrorGrowsAsGeometryWorsens.
struct PairGeometry {
  Sensor a;
  Sensor b;
  TargetBelief belief;
};

// A scene and beliefs to run the kit on.
struct MetricConformanceCase {
  Scene scene;
  std::vector<TargetBelief> beliefs;
};

namespace internal {

// Equal, or within a relative tolerance when both are finite.
inline bool SameError(double x, double y, double relative_tolerance) {
  if (x == y) return true;  // +inf == +inf too
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  return std::abs(x - y) <= relative_tolerance * std::max(std::abs(x), std::abs(y));
}

// Every pair of `sensors`, the output prefilled with NaN so that a slot the
// metric does not write shows up in the range check.
inline std::vector<double> EvaluateAllPairs(const ErrorMetric& metric, const Scene& scene,
                                            const TargetBelief& belief,
                                            std::span<const int> sensors) {
  std::vector<double> errors(static_cast<std::size_t>(NumPairs(sensors.size())),
                             std::numeric_limits<double>::quiet_NaN());
  metric.EvaluatePairs(scene, belief, sensors, errors);
  return errors;
}

// Counts the failures of each named check and keeps the first one's detail,
// so a broken metric yields one readable failure per check.
class FailureLog {
 public:
  void Add(const std::string& check, const std::string& detail) {
    auto [entry, inserted] = failures_.try_emplace(check, 0, detail);
    ++entry->second.first;
  }
  void Report(long long num_pairs) const {
    for (const auto& [check, failure] : failures_) {
      ADD_FAILURE() << "metric conformance, " << check << ": " << failure.first << " of "
                    << num_pairs << " pair evaluations failed; first: " << failure.second;
    }
  }

 private:
  std::map<std::string, std::pair<long long, std::string>> failures_;
};

inline std::string Describe(int target, int a, int b, double error) {
  std::ostringstream out;
  out.precision(17);
  out << "target " << target << ", sensors (" << a << ", " << b << "): " << error;
  return out.str();
}

}  // namespace internal

// The checks 1-6 of the header comment over every pair of the scene's
// sensors and every belief.
inline void ExpectMetricConformance(const ErrorMetric& metric, const Scene& scene,
                                    std::span<const TargetBelief> beliefs,
                                    const MetricConformanceOptions& options = {}) {
  ASSERT_GE(options.relative_tolerance, 0.0);
  ASSERT_GE(options.num_threads, 2);
  ASSERT_GE(options.num_rounds, 1);
  const int num_sensors = scene.num_sensors();
  const int num_beliefs = static_cast<int>(beliefs.size());
  const double tolerance = options.relative_tolerance;
  std::vector<int> all(num_sensors);
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> even;  // a subset: sensors 0, 2, 4, ...
  for (int s = 0; s < num_sensors; s += 2) even.push_back(s);
  // A two-sensor copy of the scene for the symmetry check.
  Scene pair_scene;
  pair_scene.occluders = scene.occluders;
  pair_scene.sensors.resize(2);

  internal::FailureLog failures;
  std::vector<std::vector<double>> sequential(num_beliefs);
  for (int target = 0; target < num_beliefs; ++target) {
    const TargetBelief& belief = beliefs[target];
    if (num_sensors > 0) {
      // Fewer than two sensors: no pairs, nothing written.
      metric.EvaluatePairs(scene, belief, std::span<const int>(all.data(), 1), {});
    }
    sequential[target] = internal::EvaluateAllPairs(metric, scene, belief, all);
    const std::vector<double> subset = internal::EvaluateAllPairs(metric, scene, belief, even);
    const std::vector<double>& errors = sequential[target];
    std::size_t next = 0;
    for (int a = 0; a < num_sensors; ++a) {
      for (int b = a + 1; b < num_sensors; ++b) {
        const double error = errors[next++];
        if (!(error >= 0)) {
          failures.Add("range (finite >= 0 or +inf, never NaN; NaN may be a slot not written)",
                       internal::Describe(target, a, b, error));
        }
        const double single = PairError(metric, scene, belief, a, b);
        if (!internal::SameError(single, error, tolerance)) {
          failures.Add("single pair (foa::PairError differs from EvaluatePairs over all sensors)",
                       internal::Describe(target, a, b, error) + " over all sensors, " +
                           std::to_string(single) + " alone");
        }
        if (a % 2 == 0 && b % 2 == 0) {
          // Position of the pair (a/2, b/2) in the subset's pair order.
          const long long i = a / 2, j = b / 2, k = static_cast<long long>(even.size());
          const double in_subset = subset[i * k - i * (i + 1) / 2 + (j - i - 1)];
          if (!internal::SameError(in_subset, error, tolerance)) {
            failures.Add("subset (EvaluatePairs over sensors 0, 2, 4, ... differs)",
                         internal::Describe(target, a, b, error) + " over all sensors, " +
                             std::to_string(in_subset) + " over the subset");
          }
        }
        pair_scene.sensors[0] = scene.sensors[b];
        pair_scene.sensors[1] = scene.sensors[a];
        const double swapped = PairError(metric, pair_scene, belief, 0, 1);
        if (!internal::SameError(swapped, error, tolerance)) {
          failures.Add(
              "symmetry (the pair rated as (b, a) differs)",
              internal::Describe(target, a, b, error) + ", swapped " + std::to_string(swapped));
        }
      }
    }
  }

  // Batch: every belief in one call, last first, all sensors and the subset
  // in turn, against the per-target calls above.
  std::vector<int> batch_targets;
  std::vector<int> batch_sensors;
  std::vector<std::int64_t> sensor_begin = {0};
  std::vector<std::int64_t> pair_begin = {0};
  for (int target = num_beliefs - 1; target >= 0; --target) {
    const std::vector<int>& sensors = target % 2 == 0 ? all : even;
    batch_targets.push_back(target);
    batch_sensors.insert(batch_sensors.end(), sensors.begin(), sensors.end());
    sensor_begin.push_back(static_cast<std::int64_t>(batch_sensors.size()));
    pair_begin.push_back(pair_begin.back() + NumPairs(sensors.size()));
  }
  std::vector<double> batch_errors(static_cast<std::size_t>(pair_begin.back()),
                                   std::numeric_limits<double>::quiet_NaN());
  const PairBatch batch{.beliefs = beliefs,
                        .targets = batch_targets,
                        .sensors = batch_sensors,
                        .sensor_begin = sensor_begin,
                        .pair_begin = pair_begin,
                        .errors = batch_errors};
  metric.EvaluateBatch(scene, batch);
  for (int t = 0; t < batch.size(); ++t) {
    const int target = batch.targets[t];
    const std::vector<double> alone =
        target % 2 == 0 ? sequential[target]
                        : internal::EvaluateAllPairs(metric, scene, beliefs[target], even);
    const std::span<const double> batched = batch.errors_of(t);
    for (std::size_t k = 0; k < alone.size(); ++k) {
      if (!internal::SameError(batched[k], alone[k], 0.0) &&
          !(std::isnan(batched[k]) && std::isnan(alone[k]))) {
        failures.Add("batch (EvaluateBatch differs from EvaluatePairs per target)",
                     "target " + std::to_string(target) + ", pair " + std::to_string(k) + ": " +
                         std::to_string(alone[k]) + " alone, " + std::to_string(batched[k]) +
                         " in the batch");
      }
    }
  }

  // Thread safety: every thread evaluates every target, each starting at a
  // different one, and must reproduce the sequential result exactly.
  std::vector<std::vector<std::vector<double>>> concurrent(options.num_threads);
  std::vector<std::exception_ptr> thrown(options.num_threads);
  std::vector<std::thread> threads;
  for (int t = 0; t < options.num_threads; ++t) {
    threads.emplace_back([&, t] {
      try {
        concurrent[t].resize(num_beliefs);
        for (int round = 0; round < options.num_rounds; ++round) {
          for (int step = 0; step < num_beliefs; ++step) {
            const int target = (step + t) % num_beliefs;
            concurrent[t][target] = internal::EvaluateAllPairs(metric, scene, beliefs[target], all);
          }
        }
      } catch (...) {
        thrown[t] = std::current_exception();
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < options.num_threads; ++t) {
    if (thrown[t]) {
      failures.Add("thread safety (an evaluation threw)", "thread " + std::to_string(t));
      continue;
    }
    for (int target = 0; target < num_beliefs; ++target) {
      std::size_t next = 0;
      for (int a = 0; a < num_sensors; ++a) {
        for (int b = a + 1; b < num_sensors; ++b, ++next) {
          const double expected = sequential[target][next];
          const double got = concurrent[t][target][next];
          if (!internal::SameError(got, expected, 0.0) &&
              !(std::isnan(got) && std::isnan(expected))) {
            failures.Add("thread safety (a concurrent evaluation differs from the sequential one)",
                         internal::Describe(target, a, b, expected) + " sequentially, " +
                             std::to_string(got) + " in thread " + std::to_string(t));
          }
        }
      }
    }
  }
  failures.Report(static_cast<long long>(num_beliefs) * NumPairs(num_sensors));
}

// For `best_to_worst`, geometries the caller ranks from best to worst, checks
// that each one's error is >= the previous one's (+inf >= +inf holds).
inline void ExpectErrorGrowsAsGeometryWorsens(const ErrorMetric& metric,
                                              std::span<const PairGeometry> best_to_worst) {
  Scene pair_scene;
  pair_scene.sensors.resize(2);
  double previous = 0.0;
  for (std::size_t i = 0; i < best_to_worst.size(); ++i) {
    const PairGeometry& geometry = best_to_worst[i];
    pair_scene.sensors = {geometry.a, geometry.b};
    const double error = PairError(metric, pair_scene, geometry.belief, 0, 1);
    if (i > 0) {
      EXPECT_GE(error, previous) << "geometry " << i << " is listed as worse than geometry "
                                 << i - 1 << " but rates lower";
    }
    previous = error;
  }
}

// A seeded scene of `num_sensors` sensors (bearing or range, random noise)
// and `num_targets` beliefs (no covariance, a full one, a singular one, a
// zero one, in turn) in a 10 m square, with degenerate geometry planted:
// sensor 1 at sensor 0's position, target 0 at sensor 0, and target 1 on the
// line through sensors 2 and 3. The plants need num_sensors >= 4 and
// num_targets >= 2; smaller cases are simply random.
inline MetricConformanceCase RandomMetricConformanceCase(int num_sensors, int num_targets,
                                                         std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto coordinate = [&rng] { return 10.0 * Uniform01(rng); };
  MetricConformanceCase instance;
  for (int s = 0; s < num_sensors; ++s) {
    const Vec2 position(coordinate(), coordinate());
    Sensor sensor = Uniform01(rng) < 0.5 ? Sensor::Bearing(position) : Sensor::Range(position);
    sensor.sigma *= 0.5 + Uniform01(rng);
    instance.scene.sensors.push_back(sensor);
  }
  for (int t = 0; t < num_targets; ++t) {
    TargetBelief belief;
    belief.mean = {coordinate(), coordinate()};
    const Vec2 v(Uniform01(rng) - 0.5, Uniform01(rng) - 0.5);
    switch (t % 4) {
      case 0:
        break;
      case 1: {
        Mat2 lower;
        lower << Uniform01(rng) + 0.1, 0.0, Uniform01(rng) - 0.5, Uniform01(rng) + 0.1;
        belief.covariance = lower * lower.transpose();
        break;
      }
      case 2:
        belief.covariance = v * v.transpose();  // rank 1
        break;
      default:
        belief.covariance = Mat2::Zero();  // the position is known exactly
    }
    instance.beliefs.push_back(belief);
  }
  std::vector<Sensor>& sensors = instance.scene.sensors;
  if (num_sensors >= 4 && num_targets >= 2) {
    sensors[1].position = sensors[0].position;
    instance.beliefs[0].mean = sensors[0].position;
    // A horizontal line, so that collinearity is exact in floating point.
    sensors[3].position.y() = sensors[2].position.y();
    instance.beliefs[1].mean.y() = sensors[2].position.y();
  }
  return instance;
}

}  // namespace foa::testing
