#include "internal/experiment_scenario.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/experiment.h"

namespace foa::simulation::internal {

std::string FormatNumber(double value) {
  char text[32];
  const std::to_chars_result result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

int ReadSteps(const YamlReader& node) {
  return static_cast<int>(node.Integer(1, kMaxExperimentSteps));
}

std::uint64_t ReadSeed(const YamlReader& node) {
  return static_cast<std::uint64_t>(node.Integer(0, std::numeric_limits<long long>::max()));
}

std::vector<Vec2> ReadStarts(const YamlReader& node, int count, const Region& region) {
  const std::vector<YamlReader> elements = node.Elements();
  if (static_cast<int>(elements.size()) != count) {
    node.Fail("must list " + std::to_string(count) + " points, one a target, got " +
              std::to_string(elements.size()));
  }
  std::vector<Vec2> starts;
  starts.reserve(elements.size());
  for (const YamlReader& element : elements) {
    const Vec2 point = element.Point();
    if (!region.Contains(point)) element.Fail("must lie inside the region");
    starts.push_back(point);
  }
  return starts;
}

std::vector<TargetStart> MakeStarts(const std::vector<Vec2>& explicit_starts, int count,
                                    const Region& region, double speed, std::uint64_t seed) {
  const CommonRandomNumbers random(seed);
  const bool disc = region.shape == Region::Shape::kDisc;
  const Vec2 low = disc ? Vec2(region.center.array() - region.radius) : region.min;
  const Vec2 high = disc ? Vec2(region.center.array() + region.radius) : region.max;
  std::vector<TargetStart> starts(count);
  for (int target = 0; target < count; ++target) {
    TargetStart& start = starts[target];
    if (!explicit_starts.empty()) {
      start.position = explicit_starts[target];
    } else {
      // Rejection from the bounding box: the attempt is the key's "step", so
      // each target's draws are independent of the others'. A disc accepts
      // pi / 4 of the attempts.
      for (long long attempt = 0;; ++attempt) {
        const Vec2 unit(random.Uniform(attempt, kStartStream, target, 0),
                        random.Uniform(attempt, kStartStream, target, 1));
        start.position = low + (high - low).cwiseProduct(unit);
        if (region.Contains(start.position)) break;
      }
    }
    const double heading = kTwoPi * random.Uniform(0, kStartStream, target, 2);
    start.velocity = speed * Vec2(std::cos(heading), std::sin(heading));
  }
  return starts;
}

}  // namespace foa::simulation::internal
