// The cameras-on-a-line experiment (paper 3.2.3, Fig. 5; `foa experiment
// line`): bearing cameras on the line y = 0 track targets that random-walk
// in a box in front of them. Each step every strategy assigns a disjoint
// pair of cameras to every target from its current estimates, rated by the
// paper's Z / b ("stereo-z-over-b"), and each target's new estimate is the
// triangulation of its pair's two noisy bearings (no filter: the paper's
// direct estimator). The camera positions are known exactly.
//
// The strategies (docs/experiments.md says why these):
//  * static: the exact optimum ("exact", least total Z / b) at step 0,
//    kept for the whole run — the paper's "initially assigned each target
//    to the best available pair and kept this assignment fixed";
//  * greedy: reassigned each step by the greedy of 3.2.1 ("line-greedy":
//    the deepest target takes the longest free baseline), or, with
//    `greedy: greedy` in the scenario, by Table 3's least-error-first greedy;
//  * line-2approx: reassigned each step by Table 1 (Theorem 7).
// The assignment of step 0 is made on the true initial positions (the
// targets are known where they start); every later one on the previous
// step's estimates. A triangulation whose status is not ok keeps the
// previous estimate and counts as a fallback.
//
//   foa::simulation::LineScenario scenario =
//       foa::simulation::LoadLineScenario("scenarios/line.yaml");
//   scenario.steps = 1000;
//   foa::simulation::ExperimentResult result = foa::simulation::RunLineExperiment(scenario);
//
// The scenario file (every key optional; a missing key keeps the default
// below, which scenarios/line.yaml repeats; unknown keys are errors):
//
//   steps: 10000                 # time steps, in [1, 1000000]
//   seed: 1                      # truth and noise, 0 to 2^64 - 1
//   cameras:
//     x: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90]   # on y = 0, m, 2 to 32, distinct
//     sigma_deg: 1.0             # bearing noise, degrees, >= 0
//   targets:
//     count: 5                   # in [1, cameras / 2]
//     region: {min: [0, 10], max: [90, 100]}      # the box they walk in, m; min y > 0
//     step_sigma: 1.0            # random-walk step per axis, m, >= 0
//     start: [[10, 20], ...]     # optional: `count` starts inside the region;
//                                # by default uniform in it, drawn from the seed
//   greedy: line-greedy          # or greedy: the assigner of the greedy strategy
//
// Warnings:
//  1. A bad file throws foa::InputError "<file>:<line>: /<field>: <what>".
//  2. sigma_deg 0 simulates exact bearings; the cameras still declare 1
//     degree to the triangulation, whose crossing does not depend on it. So
//     does a sigma_deg so small that it is 0 radians (5e-324).
//  3. The cameras look along +y with a 180 degree field of view; the region
//     must lie in front of them (min y > 0, the paper's clearance).
//  4. Coordinates and lengths are at most 1e9 m in magnitude, so that
//     squared errors summed over a run stay finite.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/io/text_file.h"
#include "foa/scene.h"
#include "foa/simulation/experiment.h"
#include "foa/simulation/progress.h"

namespace foa::simulation {

struct LineScenario {
  // Which assigner runs the greedy strategy.
  enum class Greedy {
    kLineGreedy,  // "line-greedy": paper 3.2.1, farthest target, longest baseline
    kGreedy       // "greedy": paper Table 3, least Z / b first
  };

  // Where the scenario came from ("built-in default" or the file), for
  // messages; not compared by ==.
  std::string source = "built-in default";
  int steps = 10'000;  // [1, kMaxExperimentSteps]
  std::uint64_t seed = 1;
  // Camera positions on the line y = 0, m: 2 to 32, distinct, finite (the
  // exact optimum of step 0 grows fast with the size).
  std::vector<double> camera_x = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90};
  double bearing_sigma_deg = 1.0;  // >= 0, degrees
  int num_targets = 5;             // [1, camera_x.size() / 2]
  // The box the targets random-walk in, m; region_min.y() > 0.
  Vec2 region_min = Vec2(0, 10);
  Vec2 region_max = Vec2(90, 100);
  double step_sigma = 1.0;  // m per step per axis, >= 0
  // Initial positions, num_targets of them inside the box; empty: uniform
  // in the box, drawn from the seed.
  std::vector<Vec2> starts;
  Greedy greedy = Greedy::kLineGreedy;

  // The ranges above; otherwise false with why in *why (when not null). The
  // reader reports each field with its line; this is for scenarios built in
  // code, which Run*Experiment() checks (FOA_CHECK).
  bool IsValid(std::string* why) const;

  bool operator==(const LineScenario& other) const;
};

LineScenario ParseLineScenario(const std::string& text, const std::string& source);
// The file at `path`, of at most `max_input_bytes` (io::ReadTextFile; a
// missing file is an InputError naming it).
LineScenario LoadLineScenario(const std::string& path,
                              std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);

// The scene: one bearing camera per camera_x, looking along +y.
Scene LineScene(const LineScenario& scenario);

ExperimentResult RunLineExperiment(const LineScenario& scenario,
                                   const ProgressCallback& progress = {},
                                   const StrategyChoice& strategies = {});

}  // namespace foa::simulation
