#include "foa/geometry.h"

#include <cmath>

namespace foa {

double WrapAngle(double angle) {
  // std::remainder is exact: angle - n * kTwoPi for the nearest integer n,
  // in [-kPi, kPi]. Only the tie +kPi lies outside the half-open range. An
  // angle already in [-pi, pi) comes back unchanged, bit for bit.
  const double wrapped = std::remainder(angle, kTwoPi);
  return wrapped == kPi ? -kPi : wrapped;
}

}  // namespace foa
