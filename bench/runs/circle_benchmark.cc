#include "runs/circle_benchmark.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/plugins/circle/circle_assignment.h"
#include "foa/testing/random_instances.h"

namespace foa::bench {

BenchmarkTiming RunCircleBenchmark(int targets, std::uint64_t seed) {
  FOA_CHECK(targets >= 1) << "targets is " << targets;
  constexpr double kRadius = 1000.0;
  const Vec2 centre(3.0, -2.0);
  std::mt19937_64 rng(seed);
  const int num_sensors = 4 * ((targets + 1) / 2);
  const double start = kTwoPi * testing::Uniform01(rng);
  std::vector<int> slots(num_sensors);
  std::iota(slots.begin(), slots.end(), 0);
  std::shuffle(slots.begin(), slots.end(), rng);
  std::vector<Vec2> sensors(num_sensors);
  for (int s = 0; s < num_sensors; ++s) {
    const double angle = start + kTwoPi * slots[s] / num_sensors;
    sensors[s] = centre + kRadius * Vec2(std::cos(angle), std::sin(angle));
  }
  std::vector<Vec2> positions(targets);
  for (Vec2& p : positions) {
    const double r = kRadius * std::sqrt(testing::Uniform01(rng));
    const double angle = kTwoPi * testing::Uniform01(rng);
    p = centre + r * Vec2(std::cos(angle), std::sin(angle));
  }

  BenchmarkTiming timing;
  timing.targets = targets;
  timing.seconds = std::numeric_limits<double>::infinity();
  for (int repetition = 0; repetition < kBenchmarkRepetitions; ++repetition) {
    std::string why;
    const auto begin = std::chrono::steady_clock::now();
    const std::optional<std::vector<plugins::SensorTriple>> tracks =
        plugins::AssignOnCircle(sensors, positions, &why);
    timing.seconds = std::min(timing.seconds, SecondsSince(begin));
    FOA_CHECK(tracks && static_cast<int>(tracks->size()) == targets) << why;
  }
  timing.sort_seconds = SecondsToSortDoubles(targets, seed + 1);
  return timing;
}

}  // namespace foa::bench
