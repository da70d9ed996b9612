#include "runs/particle_filter_benchmark.h"

#include <Eigen/Cholesky>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <vector>

#include "foa/check.h"
#include "foa/filters/particle_filter.h"
#include "foa/sensor.h"

namespace foa::bench {

using filters::ConstantVelocity;
using filters::Measurement;
using filters::ParticleFilter;
using filters::ParticleFilterOptions;
using filters::ResamplingScheme;
using filters::UpdateReport;

ParticleFilterBenchmarkResult RunParticleFilterBenchmark(int particles, int steps, int threads,
                                                         std::uint64_t seed) {
  FOA_CHECK(particles >= 1 && steps >= 1 && threads >= 1)
      << "particles " << particles << ", steps " << steps << ", threads " << threads
      << "; each must be >= 1";
  constexpr double kDt = 0.1;  // s
  const ConstantVelocity motion{0.01};
  const std::array<Sensor, 2> sensors = {Sensor::Bearing({0.0, 0.0}),
                                         Sensor::Bearing({100.0, 0.0})};  // sigma = 1 degree

  // The truth and its bearings, drawn before the clock starts, from a stream
  // the filter does not use.
  std::mt19937_64 rng(~seed);
  std::normal_distribution<double> normal;
  const ConstantVelocity::StateMatrix F = motion.Transition(kDt);
  const ConstantVelocity::StateMatrix S = motion.ProcessNoise(kDt).llt().matrixL();
  ConstantVelocity::State truth(30.0, 60.0, 1.0, 0.5);
  const ConstantVelocity::State start = truth;
  std::vector<Vec2> positions(steps);
  std::vector<std::array<Measurement, 2>> bearings(steps);
  for (int step = 0; step < steps; ++step) {
    ConstantVelocity::State noise;
    for (int k = 0; k < 4; ++k) noise[k] = normal(rng);
    truth = F * truth + S * noise;
    positions[step] = truth.head<2>();
    for (int s = 0; s < 2; ++s) {
      const Vec2 offset = positions[step] - sensors[s].position;
      const double bearing = std::atan2(offset.y(), offset.x()) + sensors[s].sigma * normal(rng);
      bearings[step][s] = Measurement::FromSensor(sensors[s], bearing);
    }
  }

  ParticleFilterOptions options;
  options.num_particles = particles;
  options.resampling = ResamplingScheme::kSystematic;
  options.resample_threshold = 1.0;  // every step
  options.num_threads = threads;
  options.seed = seed;
  const ConstantVelocity::StateMatrix prior =
      ConstantVelocity::State(4.0, 4.0, 0.25, 0.25).asDiagonal();
  ParticleFilter<ConstantVelocity> filter(motion, start, prior, options);

  ParticleFilterBenchmarkResult result;
  result.particles = particles;
  result.steps = steps;
  result.threads = threads;
  std::chrono::steady_clock::duration elapsed{};
  std::clock_t cpu_elapsed = 0;
  double squared_error = 0.0;
  for (int step = 0; step < steps; ++step) {
    const auto begin = std::chrono::steady_clock::now();
    const std::clock_t cpu_begin = std::clock();
    filter.Predict(kDt);
    const UpdateReport report = filter.Update(bearings[step]);
    cpu_elapsed += std::clock() - cpu_begin;
    elapsed += std::chrono::steady_clock::now() - begin;
    result.resamplings += report.resampled ? 1 : 0;
    squared_error += (filter.mean().head<2>() - positions[step]).squaredNorm();
  }
  result.seconds = std::chrono::duration<double>(elapsed).count();
  result.cpu_seconds = static_cast<double>(cpu_elapsed) / CLOCKS_PER_SEC;
  result.particle_updates_per_second = static_cast<double>(particles) * steps / result.seconds;
  result.rms_position_error = std::sqrt(squared_error / steps);
  result.collapses = filter.num_collapses();
  return result;
}

}  // namespace foa::bench
