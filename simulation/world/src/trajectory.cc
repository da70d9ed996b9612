#include "foa/simulation/trajectory.h"

#include <cmath>

#include "foa/check.h"
#include "foa/simulation/common_random_numbers.h"

namespace foa::simulation {
namespace {

// The truth's draws are keyed by (step, target) on this pseudo-sensor index,
// so they never coincide with a sensor's measurement noise of the same seed.
constexpr int kTruthStream = -1;

struct State {
  Vec2 position;
  Vec2 velocity;
};

// One step of the random walk: the displacement, mirrored if it leaves.
State RandomWalkStep(const TrajectoryOptions& options, const State& state, const Vec2& noise) {
  const Vec2 step = options.step_sigma * noise;
  for (const Vec2& candidate : {Vec2(state.position + step), Vec2(state.position - step)}) {
    if (options.region.Contains(candidate)) return {candidate, Vec2::Zero()};
  }
  return state;
}

// One step of constant velocity under white-noise acceleration, sampled
// exactly: per axis the (position, velocity) noise has covariance
// q [dt^3/3 dt^2/2; dt^2/2 dt], whose Cholesky factor is
// [a 0; b c] with a = sqrt(q dt^3 / 3), b = q dt^2 / (2 a) and c = sqrt(q dt) / 2.
State ConstantVelocityStep(const TrajectoryOptions& options, const State& state,
                           const Vec2& noise_position, const Vec2& noise_velocity) {
  const double dt = options.dt;
  const double q = options.acceleration_noise;
  const double a = std::sqrt(q * dt * dt * dt / 3.0);
  const double b = a > 0 ? q * dt * dt / (2.0 * a) : 0.0;
  const double c = std::sqrt(q * dt) / 2.0;
  Vec2 velocity = state.velocity + b * noise_position + c * noise_velocity;
  const double speed = velocity.norm();
  if (speed > options.max_speed) velocity *= options.max_speed / speed;
  const Vec2 step = state.velocity * dt + a * noise_position;
  if (options.region.Contains(state.position + step)) return {state.position + step, velocity};
  // Bounce: the step and the velocity change sign.
  if (options.region.Contains(state.position - step)) return {state.position - step, -velocity};
  return {state.position, -velocity};
}

}  // namespace

bool TrajectoryOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  std::string region_why;
  if (!region.IsValid(&region_why)) return fail("region: " + region_why);
  if (!(dt > 0) || !std::isfinite(dt)) return fail("dt must be finite and > 0");
  if (!(step_sigma >= 0) || !std::isfinite(step_sigma)) {
    return fail("step_sigma must be finite and >= 0");
  }
  if (!(acceleration_noise >= 0) || !std::isfinite(acceleration_noise)) {
    return fail("acceleration_noise must be finite and >= 0");
  }
  if (!(max_speed > 0)) return fail("max_speed must be > 0");
  return true;
}

Trajectories::Trajectories(int num_steps, int num_targets)
    : num_steps_(num_steps),
      num_targets_(num_targets),
      positions_(static_cast<std::size_t>(num_steps + 1) * num_targets, Vec2::Zero()) {
  FOA_CHECK(num_steps >= 0 && num_targets >= 0) << num_steps << " steps, " << num_targets;
}

Trajectories GenerateTrajectories(const TrajectoryOptions& options,
                                  std::span<const TargetStart> initial, int steps,
                                  std::uint64_t seed) {
  std::string why;
  FOA_CHECK(options.IsValid(&why)) << why;
  const int num_targets = static_cast<int>(initial.size());
  Trajectories truth(steps, num_targets);
  const CommonRandomNumbers noise(seed);
  for (int target = 0; target < num_targets; ++target) {
    State state{initial[target].position, initial[target].velocity};
    FOA_CHECK(options.region.Contains(state.position))
        << "target " << target << " starts outside the region";
    truth.position(0, target) = state.position;
    for (int step = 1; step <= steps; ++step) {
      const auto draw = [&](int channel) { return noise.Normal(step, kTruthStream, target, channel); };
      if (options.motion == TruthMotion::kRandomWalk) {
        state = RandomWalkStep(options, state, Vec2(draw(0), draw(1)));
      } else {
        state = ConstantVelocityStep(options, state, Vec2(draw(0), draw(1)),
                                     Vec2(draw(2), draw(3)));
      }
      truth.position(step, target) = state.position;
    }
  }
  return truth;
}

}  // namespace foa::simulation
