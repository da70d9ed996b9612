// Motion models: how a target's state evolves between two filter steps.
//
// Both models are linear with additive Gaussian noise and an optional known
// input u, a 2-vector (the control input: odometry, a commanded or measured
// acceleration),
//   x(t + dt) = F(dt) x(t) + G(dt) u + w,   w ~ N(0, Q(dt))
// (G is the "input gain" of Bar-Shalom, Li and Kirubarajan, "Estimation
// with applications to tracking and navigation"), and their state
// starts with the position (x, y), in metres, which is what a filter's
// belief reports:
//  * RandomWalk, state (x, y): the position diffuses, Q = diffusion dt I.
//    The paper's targets (3.2.3) perform a random walk. u is the
//    displacement over the step, m (a robot's odometry), G = I.
//  * ConstantVelocity, state (x, y, vx, vy): the velocity is driven by
//    continuous white-noise acceleration of spectral density q, per axis
//      F = [1 dt; 0 1],   Q = q [dt^3/3  dt^2/2; dt^2/2  dt]
//    (ibid., 6.2.2). The exact discretisation: steps compose,
//    Q(a + b) = F(b) Q(a) F(b)^T + Q(b). u is an acceleration held over the
//    step, m/s^2 (an inertial unit's, or a commanded one), per axis
//    G = [dt^2/2; dt].
//
//   foa::filters::ConstantVelocity motion;
//   motion.acceleration_noise = 0.01;          // m^2/s^3
//   Eigen::Matrix4d F = motion.Transition(0.5);
//   Eigen::Matrix4d Q = motion.ProcessNoise(0.5);
//   Eigen::Matrix<double, 4, 2> G = motion.InputGain(0.5);
//
// A user model for the filters satisfies the MotionModel concept below; the
// filters are compiled for these two models (see each filter's header).
//
// Warnings:
//  1. Units: positions in metres, velocities in m/s, dt in seconds; u in
//     the model's unit above.
//  2. dt must be finite and >= 0; dt = 0 is the identity with no noise
//     (and, for the random walk, still moves by u: a displacement takes no
//     time in that model).
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <string>

#include "foa/geometry.h"

namespace foa::filters {

// What a filter needs from a motion model: a fixed state size of at least 2
// whose first two components are the position, a transition matrix F(dt),
// a process-noise covariance Q(dt), symmetric PSD, and the input gain G(dt)
// of a 2-vector control input.
template <typename Motion>
concept MotionModel = requires(const Motion& motion, double dt) {
  requires Motion::kStateSize >= 2;
  typename Motion::State;
  typename Motion::StateMatrix;
  typename Motion::InputMatrix;
  { motion.Transition(dt) } -> std::convertible_to<typename Motion::StateMatrix>;
  { motion.ProcessNoise(dt) } -> std::convertible_to<typename Motion::StateMatrix>;
  { motion.InputGain(dt) } -> std::convertible_to<typename Motion::InputMatrix>;
};

struct RandomWalk {
  static constexpr int kStateSize = 2;
  using State = Eigen::Matrix<double, kStateSize, 1>;
  using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
  using InputMatrix = Eigen::Matrix<double, kStateSize, 2>;

  // Diffusion rate, m^2/s, finite and >= 0: each coordinate's variance grows
  // by diffusion * dt. With dt = 1 s it is the per-step variance.
  double diffusion = 1.0;

  StateMatrix Transition(double dt) const;    // I
  StateMatrix ProcessNoise(double dt) const;  // diffusion dt I
  InputMatrix InputGain(double dt) const;     // I: u is the displacement
  bool IsValid(std::string* why) const;
};

struct ConstantVelocity {
  static constexpr int kStateSize = 4;
  using State = Eigen::Matrix<double, kStateSize, 1>;  // (x, y, vx, vy)
  using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
  using InputMatrix = Eigen::Matrix<double, kStateSize, 2>;

  // Spectral density q of the white-noise acceleration, m^2/s^3, finite and
  // >= 0: each velocity component's variance grows by q dt.
  double acceleration_noise = 1.0;

  StateMatrix Transition(double dt) const;
  StateMatrix ProcessNoise(double dt) const;
  InputMatrix InputGain(double dt) const;  // [dt^2/2 I; dt I]: u is the acceleration
  bool IsValid(std::string* why) const;
};

static_assert(MotionModel<RandomWalk>);
static_assert(MotionModel<ConstantVelocity>);

}  // namespace foa::filters
