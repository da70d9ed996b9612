// The range-sensors-on-a-circle experiment (paper 3.3.1, Fig. 12; `foa
// experiment circle`): robots move on pseudo-random trajectories inside a
// circle of equally spaced range sensors, and each localises itself with an
// extended Kalman filter — predicted by its noisy odometry (the true
// displacement plus Gaussian noise) as a control input, updated by the two
// ranges of the pair of sensors assigned to it; each strategy's filters are
// a FilterBank. Each step every strategy assigns the pairs on the filters'
// predictions, rated by the paper's 1 / sin theta ("range-gdop").
//
// The strategies, all starting from the exact optimum at step 0 (the
// paper's "each initiated with a globally optimal assignment"):
//  * static: that assignment, kept;
//  * greedy: Table 3's greedy, least GDOP first, reassigned each step;
//  * circle-1.42: the algorithm of 3.3 (the "circle-1.42" assigner),
//    restricted as 3.3.1 describes: "the sensor pairs assigned to every two
//    targets were chosen from the initial four sensors assigned to the
//    targets". The sensors form n groups of four a quarter turn apart
//    (sensors g, g + n, g + 2n, g + 3n of 4n); which two targets share a
//    group is fixed once, by the least-GDOP assignment that uses only
//    quarter-turn pairs on the step-0 estimates ("exact" on those
//    candidates). From step 1 the assigner runs warm-started at the pairs
//    of the step before (at step 1, that assignment), which keeps the
//    groups and starts each group's defective-region swaps from its
//    arrangement (the paper's "assign the targets arbitrarily" made "as
//    they were"), so a pair changes only when a target enters its pair's
//    defective region. Every target then sees its pair at a sine >=
//    sin(3 pi / 4) while the estimates are inside the circle (Theorem 16);
//    a step with an estimate outside, which the assigner refuses, keeps the
//    pairs of the step before.
// The metric and the assigners are looked up by name (StrategyChoice's
// registries, or the built-ins).
//
//   foa::simulation::CircleScenario scenario;      // the paper's 16 sensors, 8 robots
//   scenario.steps = 1000;
//   foa::simulation::ExperimentResult result = foa::simulation::RunCircleExperiment(scenario);
//
// The scenario file (every key optional; missing keys keep the defaults
// below, which scenarios/circle.yaml repeats; unknown keys are errors):
//
//   steps: 10000                 # time steps, in [1, 1000000]
//   seed: 1                      # truth, starts and noise, 0 to 2^64 - 1
//   dt: 1.0                      # s per step, > 0
//   sensors:
//     count: 16                  # a multiple of 4 in [4, 32]; sensor s at angle 2 pi s / count
//     radius: 50                 # m, about the origin
//     sigma: 1.0                 # range noise, m, >= 0
//   robots:
//     count: 8                   # in [1, sensors / 2]
//     region_radius: 45          # they move inside this disc about the origin, m, < radius
//     speed: 1.0                 # initial speed, m/s, >= 0, random headings from the seed
//     acceleration_noise: 0.05   # white-noise acceleration, m^2/s^3, >= 0
//     max_speed: 2.0             # m/s, > 0
//     start: [[0, 10], ...]      # optional: `count` starts inside the region;
//                                # by default uniform in it, drawn from the seed
//   odometry_sigma: 0.2          # noise of each odometry displacement per axis, m, >= 0
//   initial_sigma: 1.0           # filters start at truth + N(0, s^2 I), covariance s^2 I, m, >= 0
//
// Warnings:
//  1. A bad file throws foa::InputError "<file>:<line>: /<field>: <what>".
//  2. sigma 0 simulates exact ranges; the filters still weigh them as 1 m.
//  3. The robots truly move at constant velocity with white-noise
//     acceleration, mirrored at the region's edge (trajectory.h); the
//     filters know only the odometry.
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

struct CircleScenario {
  std::string source = "built-in default";  // not compared by ==
  int steps = 10'000;                       // [1, kMaxExperimentSteps]
  std::uint64_t seed = 1;
  double dt = 1.0;                   // s, > 0
  int num_sensors = 16;              // a multiple of 4 in [4, 32] (the exact optimum of step 0
                                     // grows fast with the size)
  double radius = 50.0;              // m, > 0
  double range_sigma = 1.0;          // m, >= 0
  int num_robots = 8;                // [1, num_sensors / 2]
  double region_radius = 45.0;       // m, in (0, radius)
  double speed = 1.0;                // m/s, >= 0
  double acceleration_noise = 0.05;  // m^2/s^3, >= 0
  double max_speed = 2.0;            // m/s, > 0
  std::vector<Vec2> starts;          // empty: uniform in the region
  double odometry_sigma = 0.2;       // m, >= 0
  double initial_sigma = 1.0;        // m, >= 0

  // The ranges above; otherwise false with why in *why (when not null). The
  // reader reports each field with its line; this is for scenarios built in
  // code, which Run*Experiment() checks (FOA_CHECK).
  bool IsValid(std::string* why) const;

  bool operator==(const CircleScenario& other) const;
};

CircleScenario ParseCircleScenario(const std::string& text, const std::string& source);
// The file at `path`, of at most `max_input_bytes` (io::ReadTextFile).
CircleScenario LoadCircleScenario(const std::string& path,
                                  std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);

// The scene: range sensor s at radius (cos, sin)(2 pi s / num_sensors).
Scene CircleScene(const CircleScenario& scenario);

ExperimentResult RunCircleExperiment(const CircleScenario& scenario,
                                     const ProgressCallback& progress = {},
                                     const StrategyChoice& strategies = {});

}  // namespace foa::simulation
