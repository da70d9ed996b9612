// Ground truth: the true positions of simulated targets at every step,
// drawn once from a seed, before any tracking, so that every strategy of an
// experiment sees the same targets (common random numbers).
//
// Each target follows its motion model (a random walk, or constant velocity
// with white-noise acceleration) inside a region: a step that would leave
// the region is mirrored (the random walk's displacement, or the velocity,
// changes sign), and a target whose mirrored step still leaves stays put.
//
//   foa::simulation::TrajectoryOptions options;
//   options.region = foa::simulation::Region::Box({0, 0}, {100, 100});
//   options.motion = foa::simulation::TruthMotion::kRandomWalk;
//   options.step_sigma = 0.5;                          // m per step per axis
//   foa::simulation::Trajectories truth =
//       foa::simulation::GenerateTrajectories(options, initial, /*steps=*/100, /*seed=*/7);
//   foa::Vec2 where = truth.position(/*step=*/10, /*target=*/3);
//
// Warnings:
//  1. Step 0 is the initial state; positions exist for steps 0 .. steps.
//  2. Initial positions outside the region are a broken precondition
//     (FOA_CHECK): callers validate user input first.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/simulation/region.h"

namespace foa::simulation {

enum class TruthMotion { kRandomWalk, kConstantVelocity };

struct TargetStart {
  Vec2 position = Vec2::Zero();  // m
  Vec2 velocity = Vec2::Zero();  // m/s; constant velocity only
};

struct TrajectoryOptions {
  Region region;
  TruthMotion motion = TruthMotion::kRandomWalk;
  // Seconds per step, > 0.
  double dt = 1.0;
  // Random walk: the standard deviation of one step's displacement per axis,
  // m, >= 0 (variance step_sigma^2 per step, i.e. diffusion step_sigma^2 / dt).
  double step_sigma = 1.0;
  // Constant velocity: the acceleration noise's spectral density, m^2/s^3,
  // >= 0 (the exact discretisation of foa::filters::ConstantVelocity).
  double acceleration_noise = 0.0;
  // Constant velocity: speeds are clipped to this, m/s, > 0.
  double max_speed = 1e300;

  bool IsValid(std::string* why) const;
};

class Trajectories {
 public:
  Trajectories(int num_steps, int num_targets);

  int num_steps() const { return num_steps_; }  // positions exist for 0 .. num_steps
  int num_targets() const { return num_targets_; }
  const Vec2& position(int step, int target) const {
    return positions_[static_cast<std::size_t>(step) * num_targets_ + target];
  }
  Vec2& position(int step, int target) {
    return positions_[static_cast<std::size_t>(step) * num_targets_ + target];
  }

 private:
  int num_steps_;
  int num_targets_;
  std::vector<Vec2> positions_;  // (num_steps + 1) x num_targets, step-major
};

Trajectories GenerateTrajectories(const TrajectoryOptions& options,
                                  std::span<const TargetStart> initial, int steps,
                                  std::uint64_t seed);

}  // namespace foa::simulation
