// RunParticleFilterBenchmark: the particle filter's throughput on the
// workload of `foa bench pf` — a 2-D constant-velocity target observed by two
// bearing sensors (sigma = 1 degree) every step, each step a Predict(), the
// weighting and a systematic resampling (resample_threshold = 1).
//
// The scene: sensors at (0, 0) and (100, 0) m; the target starts at
// (30, 60) m moving at (1, 0.5) m/s and follows the constant-velocity model
// with acceleration noise 0.01 m^2/s^3, dt = 0.1 s, so it stays in front of
// both sensors; the particles start from N(truth, diag(4, 4, 0.25, 0.25)).
// Truth and measurements are drawn before the clock starts; only Predict()
// and Update() are timed, by the wall clock and by the processor time.
//
//   foa::bench::ParticleFilterBenchmarkResult result =
//       foa::bench::RunParticleFilterBenchmark(100000, 100, 1, /*seed=*/1);
//   std::printf("%.3g particle-updates/s\n", result.particle_updates_per_second);
//
// Warnings:
//  1. Checks particles, steps and threads >= 1 (FOA_CHECK).
#pragma once

#include <cstdint>

namespace foa::bench {

struct ParticleFilterBenchmarkResult {
  int particles = 0;
  int steps = 0;
  int threads = 0;
  double seconds = 0.0;                      // wall time of the timed steps
  double particle_updates_per_second = 0.0;  // particles * steps / seconds
  // Processor time of the process (every thread) over the timed steps: on a
  // busy machine, below `seconds` by the time the filter waited for a core.
  double cpu_seconds = 0.0;
  // Root-mean-square distance between the filter's mean and the true
  // position over the steps, m: evidence that the timed filter tracks.
  double rms_position_error = 0.0;
  int resamplings = 0;
  int collapses = 0;
};

ParticleFilterBenchmarkResult RunParticleFilterBenchmark(int particles, int steps, int threads,
                                                         std::uint64_t seed);

}  // namespace foa::bench
