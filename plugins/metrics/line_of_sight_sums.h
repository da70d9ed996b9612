// The particle-expected metric's per-(sensor, target) pass over the
// particles on SIMD lanes (particle_expected_metric.h): the weighted sums of
// d d^T / r^2 (range) or d d^T / r^4 (bearing), d = x_p - sensor, r = |d|.
// Written once with Highway and compiled for every x86-64 level, the best
// one chosen at run time, like the particle filter's kernels
// (filters/src/internal/particle_kernels.h), and with the same rule: no
// fused multiply-add (the file is compiled with -ffp-contract=off), each
// operation in the scalar formula's order, sums in eight fixed partial sums
// whatever the vector width, so every level gives the same bits.
//
//   LineOfSightSums sums = SumLinesOfSight(SensorKind::kBearing, sensor.x(), sensor.y(),
//                                          particles.data(), weights.data(), particles.cols());
//
// Warning: a particle with r = 0, r^2 = inf, or whose terms overflow has no
// defined measurement and is left out of every sum, its weight included.
#pragma once

#include "foa/sensor.h"

namespace foa::plugins::internal {

struct LineOfSightSums {
  double xx = 0.0;
  double xy = 0.0;
  double yy = 0.0;
  double weight = 0.0;  // of the particles that entered the sums
};

// `positions` holds the `count` particles interleaved, x0 y0 x1 y1 ... (an
// Eigen::Matrix2Xd's storage), `weights` their weights.
LineOfSightSums SumLinesOfSight(SensorKind kind, double sensor_x, double sensor_y,
                                const double* positions, const double* weights, int count);

}  // namespace foa::plugins::internal
