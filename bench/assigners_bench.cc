// Assigner benchmarks on the foundation's random family: 2n sensors and n
// targets in the unit square, each target's candidates all pairs of its 20
// nearest sensors (N = 190 n candidates). Parameterised by n so the cost's
// growth with N is visible; every run reports the figures of its answer.
//
//   build/bin/foa_bench --benchmark_filter=Assign
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "foa/assigner.h"
#include "foa/plugins/builtins.h"
#include "foa/registry.h"
#include "foa/testing/random_instances.h"
#include "naive_two_local.h"

namespace foa {
namespace {

constexpr int kNearest = 20;

const CandidateSet& Instance(int num_targets) {
  static std::map<int, CandidateSet> cache;
  auto found = cache.find(num_targets);
  if (found == cache.end()) {
    found = cache
                .emplace(num_targets,
                         testing::NearestSensorCandidates(num_targets, kNearest, /*seed=*/1))
                .first;
  }
  return found->second;
}

const AssignerRegistry& Assigners() {
  static const AssignerRegistry registry = [] {
    AssignerRegistry filled;
    plugins::RegisterBuiltinAssigners(filled);
    return filled;
  }();
  return registry;
}

void Report(benchmark::State& state, const CandidateSet& candidates, int num_tracks,
            long long swaps) {
  state.counters["candidates"] = candidates.size();
  state.counters["tracks"] = num_tracks;
  state.counters["swaps"] = static_cast<double>(swaps);
}

// Times Assigner::Solve(), whose `seconds` includes any greedy start.
void BM_Assign(benchmark::State& state, const char* name, const Parameters& parameters = {},
               Objective objective = Objective::kMaxTracks) {
  const CandidateSet& candidates = Instance(static_cast<int>(state.range(0)));
  const std::unique_ptr<Assigner> assigner = Assigners().Create(name, parameters);
  AssignmentResult result;
  for (auto _ : state) {
    result = assigner->Solve({.candidates = candidates, .objective = objective});
    benchmark::DoNotOptimize(result.num_tracks);
  }
  Report(state, candidates, result.num_tracks,
         result.stats.figures.Integer("improving_swaps").value_or(0));
  if (result.stats.gap) state.counters["gap"] = *result.stats.gap;
}

// The paper's Table 4 written directly, from the same greedy start.
void BM_AssignNaiveTwoLocal(benchmark::State& state) {
  const CandidateSet& candidates = Instance(static_cast<int>(state.range(0)));
  const std::unique_ptr<Assigner> greedy = Assigners().Create("greedy");
  bench::NaiveTwoLocalResult result;
  for (auto _ : state) {
    result = bench::NaiveTwoLocal(candidates, greedy->Solve({.candidates = candidates}).track_ids);
    benchmark::DoNotOptimize(result.track_ids.data());
  }
  Report(state, candidates, static_cast<int>(result.track_ids.size()), result.improving_swaps);
}

// n = 53, 527, 5264 targets: N = 10,070, 100,130 and 1,000,160 candidates.
BENCHMARK_CAPTURE(BM_Assign, greedy, "greedy")
    ->Arg(53)
    ->Arg(527)
    ->Arg(5264)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Assign, two_local, "2-local")
    ->Arg(53)
    ->Arg(527)
    ->Arg(5264)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Assign, three_local, "3-local")
    ->Arg(53)
    ->Arg(527)
    ->Arg(5264)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Assign, three_local_swap_size_4, "3-local", Parameters{{"swap-size", 4}})
    ->Arg(53)
    ->Arg(527)
    ->Arg(5264)
    ->Unit(benchmark::kMillisecond);
// The certified assigner's goals (docs/PERFORMANCE.md): 100 and 1,000
// targets, least total error, proven gap.
BENCHMARK_CAPTURE(BM_Assign, lagrangian_min_error, "lagrangian", Parameters{}, Objective::kMinError)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AssignNaiveTwoLocal)->Arg(53)->Arg(527)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foa
