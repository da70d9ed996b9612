// The demo's input checks (demo_checks.h).
#include "demo_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>

#include "foa/assigner.h"
#include "foa/error_metric.h"
#include "foa/input_error.h"

namespace foa::simulation {
namespace {

// "<source>:<line>" when the line is known (> 0), else the source alone.
std::string Located(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

// The most bytes a step of the replay takes (ReplayRecorder::BytesPerStep).
long long ReplayStepBytes(const DemoScenario& scenario, const ReplayOptions& replay) {
  return ReplayRecorder::BytesPerStep(scenario.scene.num_sensors(),
                                      static_cast<int>(scenario.targets.size()),
                                      static_cast<int>(scenario.strategies.size()), replay);
}

// The bytes one particle of one world holds: the filter's state (a
// structure of arrays of state-size doubles) and its log-weight (a double),
// and the belief the metric reads (x, y and weight: 3 doubles). 48 bytes
// for a random walk, 64 for constant velocity. (A step's scratch arrays are
// each thread's, one target's worth: particle_filter.h.)
double BytesPerParticle(TruthMotion motion) {
  const int state_size = motion == TruthMotion::kRandomWalk ? 2 : 4;
  return 8.0 * (state_size + 1 + 3);
}

}  // namespace

std::string StrategySource(const DemoScenario& scenario, std::size_t i) {
  const bool known = scenario.strategy_lines.size() == scenario.strategies.size();
  return Located(scenario.source, known ? scenario.strategy_lines[i] : 0);
}

std::string CheckNames(const DemoScenario& scenario, const DemoOptions& options,
                       const MetricRegistry& metrics, const AssignerRegistry& assigners) {
  if (options.metric) {
    metrics.Create(*options.metric, "command line", "--metric");
  } else {
    metrics.Create(scenario.metric, Located(scenario.source, scenario.metric_line), "/metric");
  }
  if (scenario.strategies.empty()) {
    throw InputError(scenario.source, "/strategies", "needs at least one assigner name");
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < scenario.strategies.size(); ++i) {
    const std::string& name = scenario.strategies[i];
    const std::string source = StrategySource(scenario, i);
    const std::string location = "/strategies/" + std::to_string(i);
    if (!seen.insert(name).second) {
      throw InputError(source, location, "'" + name + "' is listed twice");
    }
    const std::unique_ptr<Assigner> assigner = assigners.Create(name, source, location);
    if (!assigner->traits().Supports(Objective::kMaxTracks)) {
      throw InputError(source, location,
                       "assigner '" + name + "' does not maximise the number of tracks");
    }
  }
  assigners.Create("greedy", "registry", "greedy");  // every world's reference and warm start
  return options.metric.value_or(scenario.metric);
}

void ValidateScenario(const DemoScenario& scenario) {
  std::string why;
  const auto fail = [&scenario](const std::string& location, const std::string& message) {
    throw InputError(scenario.source, location, message);
  };
  if (!scenario.scene.IsValid(&why)) fail("", why);
  if (!scenario.motion.IsValid(&why)) fail("", why);
  if (scenario.particles_per_target < 1) fail("/filter/particles", "must be >= 1");
  if (!(scenario.initial_sigma > 0) || !std::isfinite(scenario.initial_sigma)) {
    fail("/filter/initial_sigma", "must be finite and > 0");
  }
  if (!(scenario.threshold >= 0)) fail("/threshold", "must be >= 0");
  for (std::size_t k = 0; k < scenario.targets.size(); ++k) {
    if (!scenario.motion.region.Contains(scenario.targets[k].position)) {
      fail("/targets/" + std::to_string(k), "starts outside the region");
    }
  }
}

void CheckReplay(const DemoScenario& scenario, const ReplayOptions& replay) {
  std::string why;
  if (!replay.IsValid(&why)) throw InputError("demo options", "replay", why);
  const long long step_bytes = ReplayStepBytes(scenario, replay);
  if (step_bytes <= replay.max_bytes) return;
  constexpr double kMiB = 1 << 20;
  std::ostringstream message;
  message << std::fixed << std::setprecision(1) << "a step of the replay would take "
          << step_bytes / kMiB << " MiB with " << replay.particles_per_target
          << " particles a target, more than its " << replay.max_bytes / kMiB << " MiB budget";
  throw InputError("command line", "--replay-particles", message.str());
}

void CheckMemory(const DemoScenario& scenario, const DemoOptions& options, int steps) {
  const double targets = static_cast<double>(scenario.targets.size());
  const double worlds = static_cast<double>(scenario.strategies.size());
  double replay_bytes = 0.0;
  if (options.replay) {
    replay_bytes =
        2.0 * std::min(static_cast<double>(options.replay->max_bytes),
                       static_cast<double>(ReplayStepBytes(scenario, *options.replay)) * steps);
  }
  const double step_bytes = (steps + 1.0) * targets * sizeof(Vec2) +
                            2.0 * steps * worlds * sizeof(DemoStepRecord) + replay_bytes;
  const double particle_bytes =
      worlds * targets * scenario.particles_per_target * BytesPerParticle(scenario.motion.motion);
  const double bytes = step_bytes + particle_bytes;
  if (bytes <= static_cast<double>(kMaxDemoBytes)) return;
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  std::ostringstream message;  // numbers as the scenario's messages show them
  message << "needs about " << std::round(10 * bytes / kGiB) / 10
          << " GiB of memory, more than the " << static_cast<double>(kMaxDemoBytes) / kGiB
          << " GiB limit";
  if (particle_bytes >= step_bytes) {
    throw InputError(scenario.source, "/filter/particles", message.str());
  }
  if (options.steps) throw InputError("command line", "--steps", message.str());
  throw InputError(scenario.source, "/steps", message.str());
}

}  // namespace foa::simulation
