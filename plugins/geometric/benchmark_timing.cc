#include "geometric/benchmark_timing.h"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "foa/testing/random_instances.h"

namespace foa::plugins {

double SecondsToSortDoubles(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> values(count);
  for (double& value : values) value = testing::Uniform01(rng);
  double best = std::numeric_limits<double>::infinity();
  for (int repetition = 0; repetition < kBenchmarkRepetitions; ++repetition) {
    std::vector<double> copy = values;
    const auto start = std::chrono::steady_clock::now();
    std::sort(copy.begin(), copy.end());
    best = std::min(best, SecondsSince(start));
  }
  return best;
}

}  // namespace foa::plugins
