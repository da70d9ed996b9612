#include "foa/filters/motion_model.h"

#include <cmath>

namespace foa::filters {
namespace {

bool IsValidNoise(double noise, const char* name, std::string* why) {
  if (std::isfinite(noise) && noise >= 0) return true;
  if (why != nullptr) *why = std::string(name) + ": must be finite and >= 0";
  return false;
}

}  // namespace

RandomWalk::StateMatrix RandomWalk::Transition(double /*dt*/) const {
  return StateMatrix::Identity();
}

RandomWalk::StateMatrix RandomWalk::ProcessNoise(double dt) const {
  return diffusion * dt * StateMatrix::Identity();
}

RandomWalk::InputMatrix RandomWalk::InputGain(double /*dt*/) const {
  return InputMatrix::Identity();
}

bool RandomWalk::IsValid(std::string* why) const {
  return IsValidNoise(diffusion, "diffusion", why);
}

ConstantVelocity::StateMatrix ConstantVelocity::Transition(double dt) const {
  StateMatrix F = StateMatrix::Identity();
  F(0, 2) = F(1, 3) = dt;  // position += velocity dt
  return F;
}

ConstantVelocity::StateMatrix ConstantVelocity::ProcessNoise(double dt) const {
  // Q = integral over [0, dt] of F(s) G q G^T F(s)^T ds with G = (0, 1) per
  // axis: the velocity's dt, the position's dt^3/3 and their dt^2/2.
  const double q = acceleration_noise;
  const double position = q * dt * dt * dt / 3.0;
  const double cross = q * dt * dt / 2.0;
  const double velocity = q * dt;
  StateMatrix Q = StateMatrix::Zero();
  Q(0, 0) = Q(1, 1) = position;
  Q(2, 2) = Q(3, 3) = velocity;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = cross;
  return Q;
}

ConstantVelocity::InputMatrix ConstantVelocity::InputGain(double dt) const {
  // An acceleration a held for dt: position += a dt^2 / 2, velocity += a dt.
  InputMatrix G = InputMatrix::Zero();
  G(0, 0) = G(1, 1) = dt * dt / 2.0;
  G(2, 0) = G(3, 1) = dt;
  return G;
}

bool ConstantVelocity::IsValid(std::string* why) const {
  return IsValidNoise(acceleration_noise, "acceleration_noise", why);
}

}  // namespace foa::filters
