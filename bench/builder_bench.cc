// The valid-track builder at city density (runs/city_scene.h): N cameras
// and N / 4 targets, 8,000 cameras on a 2 km square at N = 8,000. BM_BuildCandidates is the
// builder, which finds each target's cameras through its spatial index; BM_ScanVisibility is what
// it replaced, every camera tested with Scene::Sees, measured in the same run so the two compare.
// The metric is a product of distances, so the time is visibility and bookkeeping, not rating.
//
//   build/bin/foa_bench --benchmark_filter='Build|Scan'
#include <benchmark/benchmark.h>

#include <map>

#include "foa/error_metric.h"
#include "foa/valid_track_builder.h"
#include "runs/city_scene.h"

namespace foa {
namespace {

const bench::CityScene& CityOf(int cameras) {
  static std::map<int, bench::CityScene> cache;
  auto found = cache.find(cameras);
  if (found == cache.end()) found = cache.emplace(cameras, bench::MakeCityScene(cameras, 1)).first;
  return found->second;
}

class DistanceProduct final : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override {
    return (a.position - belief.mean).norm() * (b.position - belief.mean).norm();
  }
};

void BM_BuildCandidates(benchmark::State& state) {
  const bench::CityScene& city = CityOf(static_cast<int>(state.range(0)));
  const DistanceProduct metric;
  CandidateSet candidates;
  for (auto _ : state) {
    candidates = ValidTrackBuilder().Build(city.scene, city.beliefs, metric);
    benchmark::DoNotOptimize(candidates.size());
  }
  state.counters["candidates"] = candidates.size();
}

void BM_ScanVisibility(benchmark::State& state) {
  const bench::CityScene& city = CityOf(static_cast<int>(state.range(0)));
  long long seen = 0;
  for (auto _ : state) {
    seen = 0;
    for (const TargetBelief& belief : city.beliefs) {
      for (int s = 0; s < city.scene.num_sensors(); ++s) seen += city.scene.Sees(s, belief.mean);
    }
    benchmark::DoNotOptimize(seen);
  }
  state.counters["sightings"] = static_cast<double>(seen);
}

BENCHMARK(BM_BuildCandidates)->Arg(1000)->Arg(8000)->Arg(32000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScanVisibility)->Arg(1000)->Arg(8000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foa
