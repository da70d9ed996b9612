// Metric benchmarks on the scene of runs/metric_benchmark.h: T
// targets each seen by 20 sensors, N = 190 T candidate (pair, target)
// triples. "expected-posterior" is parameterised by N, so the linear growth
// is visible (the goal: N = 10^6 in <= 50 ms); "particle-expected"
// by the particle count at N = 10^5, where the O(m P) averaging per target
// takes over from the O(m^2) pairs.
//
//   build/bin/foa_bench --benchmark_filter=Metric
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "foa/plugins/metrics/expected_posterior_metric.h"
#include "foa/plugins/metrics/particle_expected_metric.h"
#include "runs/metric_benchmark.h"

namespace foa {
namespace {

const bench::MetricBenchmarkScene& CachedScene(long long candidates, int particles) {
  static std::map<std::pair<long long, int>, bench::MetricBenchmarkScene> cache;
  auto found = cache.find({candidates, particles});
  if (found == cache.end()) {
    found = cache
                .emplace(std::pair(candidates, particles),
                         bench::MakeMetricBenchmarkScene(candidates, particles, /*seed=*/1))
                .first;
  }
  return found->second;
}

void Run(benchmark::State& state, const ErrorMetric& metric,
         const bench::MetricBenchmarkScene& scene) {
  std::vector<double> errors(scene.num_candidates());
  for (auto _ : state) {
    bench::EvaluateMetricBenchmarkScene(metric, scene, errors);
    benchmark::DoNotOptimize(errors.data());
    benchmark::ClobberMemory();
  }
  state.counters["candidates"] = static_cast<double>(scene.num_candidates());
  state.SetItemsProcessed(state.iterations() * scene.num_candidates());
}

void BM_MetricExpectedPosterior(benchmark::State& state) {
  const std::unique_ptr<ErrorMetric> metric = plugins::MakeExpectedPosteriorMetric();
  Run(state, *metric, CachedScene(state.range(0), 0));
}

void BM_MetricParticleExpected(benchmark::State& state) {
  const std::unique_ptr<ErrorMetric> metric = plugins::MakeParticleExpectedMetric();
  Run(state, *metric, CachedScene(state.range(0), static_cast<int>(state.range(1))));
}

BENCHMARK(BM_MetricExpectedPosterior)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MetricParticleExpected)
    ->Args({100'000, 0})
    ->Args({100'000, 100})
    ->Args({100'000, 1000})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foa
