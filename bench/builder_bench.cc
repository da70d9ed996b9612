// The valid-track builder at city density: N cameras (120 degree fields of
// view, 80 m range) and N / 4 targets uniform on a square of 500 m^2 per
// camera (8,000 cameras on 2 km square at N = 8,000), with a building (a
// 10-30 m square) per 40 cameras. BM_BuildCandidates is the builder, which
// finds each target's cameras through its spatial index; BM_ScanVisibility
// is what it replaced, every camera tested with Scene::Sees, measured in the
// same run so the two compare. The metric is a product of distances, so the
// time is visibility and bookkeeping, not rating.
//
//   build/bin/foa_bench --benchmark_filter='Build|Scan'
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/scene.h"
#include "foa/target_belief.h"
#include "foa/testing/random_instances.h"
#include "foa/valid_track_builder.h"

namespace foa {
namespace {

struct City {
  Scene scene;
  std::vector<TargetBelief> beliefs;
};

const City& CityOf(int cameras) {
  static std::map<int, City> cache;
  auto found = cache.find(cameras);
  if (found != cache.end()) return found->second;
  std::mt19937_64 rng(1);
  const double side = std::sqrt(500.0 * cameras);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * testing::Uniform01(rng); };
  City city;
  for (int i = 0; i < cameras; ++i) {
    Sensor camera = Sensor::Bearing({uniform(0, side), uniform(0, side)});
    camera.heading = uniform(-kPi, kPi);
    camera.field_of_view = kTwoPi / 3;
    camera.max_range = 80.0;
    city.scene.sensors.push_back(camera);
  }
  for (int i = 0; i < cameras / 40; ++i) {
    const Vec2 corner(uniform(0, side), uniform(0, side));
    const double w = uniform(10, 30), h = uniform(10, 30);
    city.scene.occluders.push_back(
        Polygon{{corner, corner + Vec2(w, 0), corner + Vec2(w, h), corner + Vec2(0, h)}});
  }
  for (int k = 0; k < cameras / 4; ++k) {
    TargetBelief belief;
    belief.mean = Vec2(uniform(0, side), uniform(0, side));
    city.beliefs.push_back(std::move(belief));
  }
  return cache.emplace(cameras, std::move(city)).first->second;
}

class DistanceProduct final : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override {
    return (a.position - belief.mean).norm() * (b.position - belief.mean).norm();
  }
};

void BM_BuildCandidates(benchmark::State& state) {
  const City& city = CityOf(static_cast<int>(state.range(0)));
  const DistanceProduct metric;
  CandidateSet candidates;
  for (auto _ : state) {
    candidates = ValidTrackBuilder().Build(city.scene, city.beliefs, metric);
    benchmark::DoNotOptimize(candidates.size());
  }
  state.counters["candidates"] = candidates.size();
}

void BM_ScanVisibility(benchmark::State& state) {
  const City& city = CityOf(static_cast<int>(state.range(0)));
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
