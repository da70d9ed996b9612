#include "runs/line_benchmark.h"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "foa/check.h"
#include "foa/plugins/line/line_assignment.h"
#include "foa/testing/random_instances.h"

namespace foa::bench {

BenchmarkTiming RunLineBenchmark(int targets, std::uint64_t seed) {
  FOA_CHECK(targets >= 1) << "targets is " << targets;
  std::mt19937_64 rng(seed);
  std::vector<double> positions(2 * static_cast<std::size_t>(targets));
  std::vector<double> depths(targets);
  for (double& x : positions) x = 1000.0 * testing::Uniform01(rng);
  for (double& z : depths) z = 1.0 + 99.0 * testing::Uniform01(rng);

  BenchmarkTiming timing;
  timing.targets = targets;
  timing.seconds = std::numeric_limits<double>::infinity();
  for (int repetition = 0; repetition < kBenchmarkRepetitions; ++repetition) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<plugins::SensorTriple> tracks = plugins::AssignTable1(positions, depths);
    timing.seconds = std::min(timing.seconds, SecondsSince(start));
    FOA_CHECK(static_cast<int>(tracks.size()) == targets) << tracks.size() << " tracks";
  }
  timing.sort_seconds = SecondsToSortDoubles(targets, seed + 1);
  return timing;
}

}  // namespace foa::bench
