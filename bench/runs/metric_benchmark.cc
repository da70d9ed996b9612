#include "runs/metric_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "foa/check.h"
#include "foa/geometry.h"
#include "foa/plugins/metrics/expected_posterior_metric.h"
#include "foa/testing/random_instances.h"

namespace foa::bench {
namespace {

using foa::testing::StandardNormal;
using foa::testing::Uniform01;

constexpr int kSensorsPerTarget = 20;

}  // namespace

MetricBenchmarkScene MakeMetricBenchmarkScene(long long candidates, int particles_per_target,
                                              std::uint64_t seed) {
  FOA_CHECK(candidates >= 0) << "candidates is " << candidates;
  FOA_CHECK(particles_per_target >= 0) << "particles_per_target is " << particles_per_target;
  MetricBenchmarkScene bench;
  // m = 20, or the fewest sensors whose pairs cover a small request.
  int m = kSensorsPerTarget;
  while (m > 2 && NumPairs(m - 1) >= candidates) --m;
  const long long pairs = NumPairs(m);
  const long long num_targets = (candidates + pairs - 1) / pairs;
  FOA_CHECK(num_targets <= (1 << 29)) << candidates << " candidates is too many";
  bench.sensors_per_target = m;

  std::mt19937_64 rng(seed);
  const double side = 10.0 * std::sqrt(static_cast<double>(num_targets));  // 100 m^2 per target
  auto point = [&] { return Vec2(side * Uniform01(rng), side * Uniform01(rng)); };
  const int num_sensors = static_cast<int>(std::max<long long>(m, 2 * num_targets));
  bench.scene.sensors.reserve(num_sensors);
  for (int s = 0; s < num_sensors; ++s) {
    Sensor sensor = s % 2 == 0 ? Sensor::Bearing(point()) : Sensor::Range(point());
    if (sensor.kind == SensorKind::kRange) sensor.sigma = 0.5;
    bench.scene.sensors.push_back(sensor);
  }

  bench.beliefs.resize(num_targets);
  bench.target_sensors.reserve(num_targets * m);
  std::vector<int> seen;
  for (TargetBelief& belief : bench.beliefs) {
    belief.mean = point();
    // C = R diag(s1^2, s2^2) R^T, standard deviations s in [0.3, 1) m.
    const double angle = kPi * Uniform01(rng);
    Mat2 rotation;
    rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    const Mat2 root =
        rotation *
        Eigen::Vector2d(0.3 + 0.7 * Uniform01(rng), 0.3 + 0.7 * Uniform01(rng)).asDiagonal();
    belief.covariance = root * root.transpose();
    belief.particles.resize(2, particles_per_target);
    for (int p = 0; p < particles_per_target; ++p) {
      belief.particles.col(p) = belief.mean + root * Vec2(StandardNormal(rng), StandardNormal(rng));
    }
    belief.weights = Eigen::VectorXd::Constant(particles_per_target, 1.0 / particles_per_target);
    // m distinct sensors, by rejection: with 2T >= 2m sensors, under 2m draws expected.
    seen.clear();
    while (static_cast<int>(seen.size()) < m) {
      const int s = static_cast<int>(rng() % static_cast<std::uint64_t>(num_sensors));
      if (std::find(seen.begin(), seen.end(), s) == seen.end()) seen.push_back(s);
    }
    std::sort(seen.begin(), seen.end());
    bench.target_sensors.insert(bench.target_sensors.end(), seen.begin(), seen.end());
  }
  return bench;
}

void EvaluateMetricBenchmarkScene(const ErrorMetric& metric, const MetricBenchmarkScene& scene,
                                  std::span<double> errors) {
  FOA_CHECK(static_cast<long long>(errors.size()) == scene.num_candidates())
      << errors.size() << " slots for " << scene.num_candidates() << " candidates";
  const std::size_t m = scene.sensors_per_target;
  const std::size_t pairs = NumPairs(scene.sensors_per_target);
  for (std::size_t k = 0; k < scene.beliefs.size(); ++k) {
    metric.EvaluatePairs(scene.scene, scene.beliefs[k],
                         std::span<const int>(scene.target_sensors).subspan(k * m, m),
                         errors.subspan(k * pairs, pairs));
  }
}

MetricBenchmarkResult RunMetricBenchmark(long long candidates, std::uint64_t seed) {
  const MetricBenchmarkScene scene = MakeMetricBenchmarkScene(candidates, 0, seed);
  const std::unique_ptr<ErrorMetric> metric = plugins::MakeExpectedPosteriorMetric();
  std::vector<double> errors(scene.num_candidates());  // zero-filled: its pages are touched
  const auto start = std::chrono::steady_clock::now();
  EvaluateMetricBenchmarkScene(*metric, scene, errors);
  const auto stop = std::chrono::steady_clock::now();

  MetricBenchmarkResult result;
  result.candidates = scene.num_candidates();
  result.targets = scene.num_targets();
  result.sensors_per_target = scene.sensors_per_target;
  result.seconds = std::chrono::duration<double>(stop - start).count();
  result.infinite =
      std::count_if(errors.begin(), errors.end(), [](double error) { return std::isinf(error); });
  return result;
}

}  // namespace foa::bench
