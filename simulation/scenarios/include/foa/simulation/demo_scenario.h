// DemoScenario: everything the plane-scattered camera demo (paper 3.5.1,
// `foa demo`) runs on — the scene, the targets and how they move, the
// trackers, the valid-track threshold and the strategies compared — and its
// YAML file format (docs/scenarios.md: every key, unit, default and range).
//
//   foa::simulation::DemoScenario scenario =
//       foa::simulation::LoadDemoScenario("scenarios/demo.yaml");
//   foa::simulation::DemoScenario fallback = foa::simulation::DefaultDemoScenario();
//
// The file (every key but `cameras`/`scatter_cameras` and
// `targets`/`scatter_targets` has a default; unknown keys are errors):
//
//   name: default
//   steps: 200                     # time steps, >= 1
//   seed: 1                        # of the truth, the noise and the filters
//   dt: 1.0                        # s per step
//   threshold: 0.3                 # delta_0, in the metric's unit
//   metric: particle-expected      # a registered metric name
//   strategies: [greedy, 2-local]  # assigner names, each its own tracker
//   region: {min: [0, 0], max: [100, 100]}      # where targets move, m
//       # or {center: [50, 50], radius: 40}
//   motion: {model: random-walk, step_sigma: 1.0}
//       # or {model: constant-velocity, acceleration_noise: 0.05,
//       #     max_speed: 2.0}; truth and filters share it
//   filter: {particles: 1000, initial_sigma: 2.0, resampling: systematic}
//   cameras:                       # explicit bearing cameras...
//     - {position: [10, 20], heading_deg: 45, fov_deg: 90, range: 60, sigma_deg: 1}
//     - {kind: range, position: [90, 20], range: 80, sigma: 0.5}  # ...or range sensors
//   scatter_cameras: {count: 20, fov_deg: 90, range: 60, sigma_deg: 1, jitter: 0.3}
//       # ...and/or cameras on a jittered grid over the region's bounding
//       # box, random headings, drawn from the seed, after the explicit ones
//   occluders:
//     - {disc: {center: [50, 50], radius: 5}}
//     - {polygon: [[20, 20], [30, 20], [25, 28]]}
//     - {segment: [[60, 10], [60, 30]]}
//   targets:                       # explicit initial states...
//     - {position: [30, 40], velocity: [0.5, 0]}
//   scatter_targets: {count: 10, speed: 0.5}
//       # ...and/or targets drawn uniformly in the region, random headings;
//       # velocity and speed matter under constant-velocity only (a random
//       # walk ignores them)
//
// Warnings:
//  1. Angles in the file are in degrees (`_deg` keys); DemoScenario holds
//     radians, as foa::Sensor does.
//  2. A bad file throws foa::InputError whose what() is
//     "<file>:<line>: /<field path>: <what is wrong>"; nothing is simulated.
//  3. The metric and strategy names are checked against the registries by
//     the demo (RunDemo), not here: plugins may add names. The parser keeps
//     their lines (metric_line, strategy_lines) so that those errors still
//     name "<file>:<line>"; code that changes `metric` or `strategies` after
//     parsing should reset them (0, empty), or the errors point at the old
//     lines.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/filters/resampling.h"
#include "foa/io/text_file.h"
#include "foa/scene.h"
#include "foa/simulation/region.h"
#include "foa/simulation/trajectory.h"

namespace foa::simulation {

struct DemoScenario {
  std::string name = "default";
  // Where the scenario came from ("embedded default" or the file name), for
  // messages.
  std::string source = "embedded default";
  int steps = 200;  // >= 1
  std::uint64_t seed = 1;
  // Sensors (bearing cameras, range sensors) and occluders. Scattered
  // cameras are already expanded into scene.sensors.
  Scene scene;
  // Initial true states; scattered targets already expanded.
  std::vector<TargetStart> targets;
  // How the targets truly move (region, model, noise, dt); the particle
  // filters use the same model.
  TrajectoryOptions motion;
  int particles_per_target = 1000;  // >= 1
  // The filters start at N(true initial position, initial_sigma^2 I), m, > 0;
  // a constant-velocity filter's velocity at N(0, initial_sigma^2 I) m/s.
  double initial_sigma = 2.0;
  filters::ResamplingScheme resampling = filters::ResamplingScheme::kSystematic;
  double threshold = 0.3;  // delta_0, >= 0, in the metric's unit
  std::string metric = "particle-expected";
  std::vector<std::string> strategies = {"greedy", "2-local", "lagrangian"};  // distinct, >= 1
  // The 1-based lines of `metric` and of each strategy in the file, for the
  // demo's name errors (warning 3); 0 and empty when not read from a file.
  int metric_line = 0;
  std::vector<int> strategy_lines;
};

// The scenario in `text`; `source` names it in errors (a file name).
DemoScenario ParseDemoScenario(const std::string& text, const std::string& source);
// The file at `path`, of at most `max_input_bytes` (io::ReadTextFile; a
// missing file is an InputError naming it).
DemoScenario LoadDemoScenario(const std::string& path,
                              std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);

// The default scenario, compiled into the library; the same text as
// scenarios/demo.yaml (a test checks they agree).
const std::string& DefaultDemoScenarioText();
DemoScenario DefaultDemoScenario();

}  // namespace foa::simulation
