// CommonRandomNumbers: the measurement noise of a simulation as a pure
// function of (step, sensor, target), so that two strategies compared in
// one run see the same noise whenever the same sensor measures the same
// target at the same step, however differently they assign (common random
// numbers: the comparison is paired, and its variance is that of the
// difference, not of the sum).
//
// Counter-based: the value is a hash (SplitMix64 finaliser) of the seed and
// the three indices, turned into a standard normal by Box-Muller, so there
// is no stream state to keep in step across strategies, and the draws do
// not depend on the order or the thread that asks.
//
//   foa::simulation::CommonRandomNumbers noise(seed);
//   double bearing = truth_bearing + sigma * noise.Normal(step, sensor, target);
//
// Warnings:
//  1. `channel` separates independent uses of the same indices (e.g. the two
//     odometry axes); different channels are independent.
//  2. Negative sensor indices are reserved for the world's own draws: -1
//     the true trajectories (trajectory.h); in the demo's scenarios -2
//     scattered cameras and -3 scattered targets (demo_scenario.h); in the
//     experiments' runs -2 and below their starts and odometry
//     (experiments/src/internal/experiment_rules.h). Measurement noise uses
//     sensor indices >= 0.
#pragma once

#include <cstdint>

namespace foa::simulation {

class CommonRandomNumbers {
 public:
  explicit CommonRandomNumbers(std::uint64_t seed) : seed_(seed) {}

  // A standard normal draw for (step, sensor, target, channel).
  double Normal(long long step, int sensor, int target, int channel = 0) const;
  // A uniform draw in (0, 1) for the same key.
  double Uniform(long long step, int sensor, int target, int channel = 0) const;

 private:
  std::uint64_t seed_;
};

// SplitMix64's finaliser (Steele, Lea and Flood, OOPSLA 2014): a bijection of
// 64-bit words whose output bits each depend on every input bit.
std::uint64_t MixBits(std::uint64_t value);

}  // namespace foa::simulation
