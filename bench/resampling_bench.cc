// Systematic resampling of N = 10^5 particles whose log-weights are
// -z^2 / 2 for z normal with standard deviation `spread` / 100, in random
// order: spread 0 gives equal weights (ESS = N), larger spreads uneven ones
// (the counter `ess` is the effective sample size over N). Resample merges
// while ESS >= 0.9 N and counts below (resampling.cc); the figures are in
// docs/PERFORMANCE.md.
//
//   build/bin/foa_bench --benchmark_filter=Resample
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "foa/filters/resampling.h"

namespace foa {
namespace {

void BM_ResampleSystematic(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double spread = state.range(1) / 100.0;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  std::vector<double> weights(n);
  for (double& w : weights) {
    const double z = spread * normal(rng);
    w = std::exp(-0.5 * z * z);
  }
  std::vector<int> ancestors(n);
  for (auto _ : state) {
    filters::Resample(filters::ResamplingScheme::kSystematic, weights, rng, ancestors);
    benchmark::DoNotOptimize(ancestors.data());
    benchmark::ClobberMemory();
  }
  state.counters["ess"] = filters::EffectiveSampleSize(weights) / n;
  state.SetItemsProcessed(state.iterations() * n);
}

BENCHMARK(BM_ResampleSystematic)
    ->ArgsProduct({{100'000}, {0, 30, 60, 80, 100, 200, 400}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace foa
