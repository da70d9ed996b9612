// The unsigned angle between two directions without a call to atan2, for the
// particle filter's bearing likelihood: branch-free, so a loop over particles
// vectorises.
#pragma once

#include <cmath>

#include "foa/geometry.h"

namespace foa::filters::internal {

// |atan2(u x d, u . d)|, the angle in [0, pi] between (ux, uy) and (dx, dy) —
// for a unit u along a measured bearing and d the offset from the sensor to a
// particle, the magnitude of the wrapped bearing residual. Within 5e-12 rad
// of std::atan2; 0 when d = 0.
//
// Octant reduction to t = min / max of |u x d| and |u . d| in [0, 1], then
// atan t = pi/4 + atan((t - 1) / (t + 1)) for t > tan(pi/8), so the
// polynomial only sees |s| <= tan(pi/8) = 0.414. There atan s = s P(s^2)
// with P the degree-6 minimax fit of atan(s) / s (Lawson's iteratively
// reweighted least squares on Chebyshev nodes, long double), maximum error
// 4.0e-12.
inline double AngleBetween(double ux, double uy, double dx, double dy) {
  constexpr double kTanPiOver8 = 0.41421356237309504880;
  constexpr double kP0 = 9.99999999852622098e-01;
  constexpr double kP1 = -3.33333300633353269e-01;
  constexpr double kP2 = 1.99997896338571128e-01;
  constexpr double kP3 = -1.42797155751893876e-01;
  constexpr double kP4 = 1.10223673504237204e-01;
  constexpr double kP5 = -8.37197718948914922e-02;
  constexpr double kP6 = 4.55673776627581810e-02;
  const double cross = std::abs(ux * dy - uy * dx);
  const double dot = ux * dx + uy * dy;
  const double along = std::abs(dot);
  // Every arm of every select is computed first: the selects then only pick
  // between values, which lets the compiler turn them into vector blends.
  const double low = cross < along ? cross : along;
  const double high = cross < along ? along : cross;
  const bool reduce = low > kTanPiOver8 * high;
  const double difference = low - high;
  const double sum = low + high;
  const double numerator = reduce ? difference : low;
  const double denominator = reduce ? sum : high;
  // high = 0 only for d = 0, where numerator = 0 too: the angle is 0.
  const double s = numerator / (denominator > 0 ? denominator : 1.0);
  const double s2 = s * s;
  const double p = kP0 + s2 * (kP1 + s2 * (kP2 + s2 * (kP3 + s2 * (kP4 + s2 * (kP5 + s2 * kP6)))));
  const double atan_s = s * p;
  const double reduced = 0.25 * kPi + atan_s;
  const double octant = reduce ? reduced : atan_s;  // atan(low / high), [0, pi/4]
  const double complement = 0.5 * kPi - octant;
  const double quadrant = cross > along ? complement : octant;  // atan(cross / along)
  const double supplement = kPi - quadrant;
  return dot < 0 ? supplement : quadrant;
}

}  // namespace foa::filters::internal
