// Solves a three-candidate instance through the installed foa: the chain
// (0,1 | t0), (1,2 | t1), (2,3 | t2) packs (0,1 | t0) and (2,3 | t2). Then
// parses the embedded demo scenario, which needs foa::simulation's
// dependencies (yaml-cpp, cairo) found through the package.
#include <cstdio>

#include "foa/assigner.h"
#include "foa/plugins/builtins.h"
#include "foa/simulation/demo_scenario.h"

int main() {
  foa::MetricRegistry metrics;
  foa::AssignerRegistry assigners;
  foa::plugins::RegisterBuiltins(metrics, assigners);
  const foa::CandidateSet candidates(4, 3, {{0, 1, 0, 1.0}, {1, 2, 1, 0.5}, {2, 3, 2, 1.0}});
  const foa::AssignmentResult result =
      assigners.Create("2-local")->Solve({.candidates = candidates});
  std::printf("%s\n", result.BriefReport().c_str());
  const foa::simulation::DemoScenario scenario = foa::simulation::DefaultDemoScenario();
  std::printf("demo scenario '%s': %d cameras, %zu targets\n", scenario.name.c_str(),
              scenario.scene.num_sensors(), scenario.targets.size());
  return result.num_tracks == 2 && !scenario.targets.empty() ? 0 : 1;
}
