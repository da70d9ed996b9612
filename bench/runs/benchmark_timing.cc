#include "runs/benchmark_timing.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "foa/testing/random_instances.h"

namespace foa::bench {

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

std::string ProcessorModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

}  // namespace foa::bench
