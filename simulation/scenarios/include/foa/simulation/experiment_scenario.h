// The scenarios of the paper's two tracking experiments (`foa experiment
// line|circle`, experiment.h) and their YAML files: what a run simulates —
// the sensors, the targets and how they move, the noise — but not how the
// strategies track them.
//  * LineScenario: bearing cameras on the line y = 0, targets on a random
//    walk in a box in front of them (paper 3.2.3; line_experiment.h);
//  * CircleScenario: range sensors equally spaced on a circle, robots at
//    constant velocity inside it (paper 3.3.1; circle_experiment.h).
//
//   foa::simulation::LineScenario line =
//       foa::simulation::LoadLineScenario("scenarios/line.yaml");
//   foa::simulation::CircleScenario circle;      // the paper's 16 sensors, 8 robots
//   circle.steps = 1000;
//   foa::Scene cameras = foa::simulation::LineScene(line);
//
// The line scenario file (every key optional; a missing key keeps the
// default below, which scenarios/line.yaml repeats; unknown keys are errors):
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
// The circle scenario file (every key optional; missing keys keep the
// defaults below, which scenarios/circle.yaml repeats; unknown keys are
// errors):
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
//  2. Each IsValid() checks the ranges its fields state and says why one
//     fails; the readers report each field with its line instead. It is for
//     scenarios built in code, which Run*Experiment() checks (FOA_CHECK).
//  3. Line: sigma_deg 0 simulates exact bearings; the cameras still declare
//     1 degree to the triangulation, whose crossing does not depend on it.
//     So does a sigma_deg so small that it is 0 radians (5e-324). The
//     cameras look along +y with a 180 degree field of view; the region
//     must lie in front of them (min y > 0, the paper's clearance).
//  4. Circle: sigma 0 simulates exact ranges; the filters still weigh them
//     as 1 m. The robots truly move at constant velocity with white-noise
//     acceleration, mirrored at the region's edge (trajectory.h); the
//     filters know only the odometry.
//  5. Coordinates and lengths are at most 1e9 m in magnitude, so that
//     squared errors summed over a run stay finite.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/io/text_file.h"
#include "foa/scene.h"

namespace foa::simulation {

// The most steps a scenario or --steps may ask for (the record keeps every
// step: about 50 bytes a step, target and strategy).
inline constexpr int kMaxExperimentSteps = 1'000'000;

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

  // The ranges above (warning 2).
  bool IsValid(std::string* why) const;

  bool operator==(const LineScenario& other) const;
};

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

  // The ranges above (warning 2).
  bool IsValid(std::string* why) const;

  bool operator==(const CircleScenario& other) const;
};

// The scenario in `text`; `source` names it in errors (a file name).
LineScenario ParseLineScenario(const std::string& text, const std::string& source);
CircleScenario ParseCircleScenario(const std::string& text, const std::string& source);

// The file at `path`, of at most `max_input_bytes` (io::ReadTextFile; a
// missing file is an InputError naming it).
LineScenario LoadLineScenario(const std::string& path,
                              std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);
CircleScenario LoadCircleScenario(const std::string& path,
                                  std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);

// The scenes. Line: one bearing camera per camera_x, looking along +y.
// Circle: range sensor s at radius (cos, sin)(2 pi s / num_sensors).
Scene LineScene(const LineScenario& scenario);
Scene CircleScene(const CircleScenario& scenario);

}  // namespace foa::simulation
