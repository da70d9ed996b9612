#include "internal/experiment_scenario.h"

#include <cmath>
#include <string>

#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/experiment.h"

namespace foa::simulation::internal {

int ReadSteps(const YamlReader& node) {
  return static_cast<int>(node.Integer(1, kMaxExperimentSteps));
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
  std::vector<TargetStart> starts(count);
  for (int target = 0; target < count; ++target) {
    TargetStart& start = starts[target];
    if (!explicit_starts.empty()) {
      start.position = explicit_starts[target];
    } else {
      // The attempt is the key's "step", so each target's draws are
      // independent of the others'.
      start.position = region.UniformPoint([&random, target](int attempt, int axis) {
        return random.Uniform(attempt, kStartStream, target, axis);
      });
    }
    const double heading = kTwoPi * random.Uniform(0, kStartStream, target, 2);
    start.velocity = speed * Vec2(std::cos(heading), std::sin(heading));
  }
  return starts;
}

}  // namespace foa::simulation::internal
