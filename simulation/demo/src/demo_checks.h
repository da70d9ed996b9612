// The demo's input checks, made before any world is built: every name
// against the registries, the scenario's values, the replay's budget and
// the memory the run would take. Each throws foa::InputError naming the
// file and field (or the flag) at fault.
#pragma once

#include <cstddef>
#include <string>

#include "foa/registry.h"
#include "foa/simulation/demo.h"

namespace foa::simulation {

// Where strategy i came from, for its errors: "FILE:LINE" when the parser
// recorded the lines of these very strategies (demo_scenario.h, warning 3),
// else the file.
std::string StrategySource(const DemoScenario& scenario, std::size_t i);

// The metric (the --metric flag's or the scenario's) and every strategy
// exist, no strategy is listed twice, each maximises the number of tracks,
// and greedy, every world's reference and warm start, is registered.
// Returns the metric's name.
std::string CheckNames(const DemoScenario& scenario, const DemoOptions& options,
                       const MetricRegistry& metrics, const AssignerRegistry& assigners);

// The scene, the motion, the filter's values, the threshold, and every
// target starting inside the region.
void ValidateScenario(const DemoScenario& scenario);

// The replay's options are in range and its budget holds one step (too
// many particles a target for this many targets and strategies fails).
void CheckReplay(const DemoScenario& scenario, const ReplayOptions& replay);

// The run holds at most kMaxDemoBytes at its peak: the truth, (steps + 1) x
// targets positions of 16 bytes; the step records, twice (each world's
// list, then DemoResult::records); the replay, twice (its recording, then
// its bytes), at most its budget; and every world's particles. The error
// names the part that dominates. (In double, so that no product of the
// counts can overflow.)
void CheckMemory(const DemoScenario& scenario, const DemoOptions& options, int steps);

}  // namespace foa::simulation
