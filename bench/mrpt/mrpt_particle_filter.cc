// MRPT's particle filter (mrpt::bayes::CParticleFilter, Debian
// libmrpt-bayes-dev) on the workload of `foa bench pf`
// (bench/runs/particle_filter_benchmark.h): a constant-velocity target
// (acceleration noise 0.01 m^2/s^3, dt = 0.1 s) seen by bearing sensors at
// (0, 0) and (100, 0) m with sigma 1 degree, starting at (30, 60) m moving
// at (1, 0.5) m/s, particles from N(truth, diag(4, 4, 0.25, 0.25)); each
// step MRPT's standard proposal (every particle moved by the model and
// weighed by both bearings) and a systematic resampling. The truth and the
// bearings come from the same generator and seed as foa's, and are drawn
// before the clock starts; only CParticleFilter::executeOn is timed, by the
// wall clock and by the processor time.
//
//   mrpt_particle_filter PARTICLES STEPS SEED
//
// prints one JSON line like `foa bench pf`'s.
#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/bayes/CParticleFilterCapable.h>
#include <mrpt/bayes/CParticleFilterData.h>
#include <mrpt/random/RandomGenerators.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

namespace {

using State = Eigen::Vector4d;  // x, y, vx, vy
using StateMatrix = Eigen::Matrix4d;
using Bearings = std::array<double, 2>;

constexpr double kDt = 0.1;                  // s
constexpr double kAccelerationNoise = 0.01;  // m^2/s^3
constexpr double kSigma = M_PI / 180.0;      // 1 degree
const std::array<Eigen::Vector2d, 2> kSensors = {Eigen::Vector2d(0.0, 0.0),
                                                 Eigen::Vector2d(100.0, 0.0)};

StateMatrix Transition() {
  StateMatrix F = StateMatrix::Identity();
  F(0, 2) = F(1, 3) = kDt;
  return F;
}

// Q(dt) of the continuous white-noise acceleration model, as foa's
// ConstantVelocity.
StateMatrix ProcessNoise() {
  const double q = kAccelerationNoise;
  const double dt2 = kDt * kDt;
  StateMatrix Q = StateMatrix::Zero();
  for (int axis = 0; axis < 2; ++axis) {
    Q(axis, axis) = q * dt2 * kDt / 3.0;
    Q(axis, axis + 2) = Q(axis + 2, axis) = q * dt2 / 2.0;
    Q(axis + 2, axis + 2) = q * kDt;
  }
  return Q;
}

double Wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }

// The particle cloud as MRPT wants it: particles held by value, the
// prediction and the weighting in prediction_and_update_pfStandardProposal.
class ConstantVelocityCloud
    : public mrpt::bayes::CParticleFilterData<State, mrpt::bayes::particle_storage_mode::VALUE>,
      public mrpt::bayes::CParticleFilterDataImpl<
          ConstantVelocityCloud,
          mrpt::bayes::CParticleFilterData<
              State, mrpt::bayes::particle_storage_mode::VALUE>::CParticleList> {
 public:
  ConstantVelocityCloud(int particles, const State& mean, const StateMatrix& covariance)
      : transition_(Transition()), noise_root_(ProcessNoise().llt().matrixL()) {
    const StateMatrix root = covariance.llt().matrixL();
    m_particles.resize(particles);
    for (auto& particle : m_particles) {
      particle.d = mean + root * Normals();
      particle.log_w = 0.0;
    }
  }
  // The bearings of the next step.
  void set_bearings(const Bearings& bearings) { bearings_ = bearings; }

  State Mean() const {
    State mean = State::Zero();
    double total = 0.0;
    for (const auto& particle : m_particles) {
      const double w = std::exp(particle.log_w);
      mean += w * particle.d;
      total += w;
    }
    return mean / total;
  }

 protected:
  void prediction_and_update_pfStandardProposal(
      const mrpt::obs::CActionCollection*, const mrpt::obs::CSensoryFrame*,
      const mrpt::bayes::CParticleFilter::TParticleFilterOptions&) override {
    for (auto& particle : m_particles) {
      particle.d = transition_ * particle.d + noise_root_ * Normals();
      for (int s = 0; s < 2; ++s) {
        const Eigen::Vector2d offset = particle.d.head<2>() - kSensors[s];
        const double residual = Wrap(std::atan2(offset.y(), offset.x()) - bearings_[s]);
        particle.log_w += -0.5 * residual * residual / (kSigma * kSigma);
      }
    }
  }

 private:
  static State Normals() {
    auto& rng = mrpt::random::getRandomGenerator();
    return State(rng.drawGaussian1D_normalized(), rng.drawGaussian1D_normalized(),
                 rng.drawGaussian1D_normalized(), rng.drawGaussian1D_normalized());
  }

  StateMatrix transition_;
  StateMatrix noise_root_;
  Bearings bearings_{};
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: mrpt_particle_filter PARTICLES STEPS SEED\n");
    return 2;
  }
  const int particles = std::atoi(argv[1]);
  const int steps = std::atoi(argv[2]);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  if (particles < 1 || steps < 1) {
    std::fprintf(stderr, "mrpt_particle_filter: PARTICLES and STEPS must be >= 1\n");
    return 2;
  }

  // The truth and its bearings, as bench/runs/particle_filter_benchmark.cc
  // draws them.
  std::mt19937_64 rng(~seed);
  std::normal_distribution<double> normal;
  const StateMatrix F = Transition();
  const StateMatrix S = ProcessNoise().llt().matrixL();
  State truth(30.0, 60.0, 1.0, 0.5);
  const State start = truth;
  std::vector<Eigen::Vector2d> positions(steps);
  std::vector<Bearings> bearings(steps);
  for (int step = 0; step < steps; ++step) {
    State noise;
    for (int k = 0; k < 4; ++k) noise[k] = normal(rng);
    truth = F * truth + S * noise;
    positions[step] = truth.head<2>();
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector2d offset = positions[step] - kSensors[s];
      bearings[step][s] = std::atan2(offset.y(), offset.x()) + kSigma * normal(rng);
    }
  }

  mrpt::random::getRandomGenerator().randomize(static_cast<uint32_t>(seed));
  ConstantVelocityCloud cloud(particles, start,
                              State(4.0, 4.0, 0.25, 0.25).asDiagonal().toDenseMatrix());
  mrpt::bayes::CParticleFilter filter;
  filter.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  filter.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
  filter.m_options.BETA = 2.0;  // the normalised ESS is at most 1: resample every step
  filter.setVerbosityLevel(mrpt::system::LVL_ERROR);

  std::chrono::steady_clock::duration elapsed{};
  std::clock_t cpu_elapsed = 0;
  double squared_error = 0.0;
  for (int step = 0; step < steps; ++step) {
    cloud.set_bearings(bearings[step]);
    const auto begin = std::chrono::steady_clock::now();
    const std::clock_t cpu_begin = std::clock();
    filter.executeOn(cloud, nullptr, nullptr);
    cpu_elapsed += std::clock() - cpu_begin;
    elapsed += std::chrono::steady_clock::now() - begin;
    squared_error += (cloud.Mean().head<2>() - positions[step]).squaredNorm();
  }
  const double seconds = std::chrono::duration<double>(elapsed).count();
  std::printf(
      "{\"particles\":%d,\"steps\":%d,\"threads\":1,\"seconds\":%.9g,"
      "\"particle_updates_per_second\":%.9g,\"cpu_seconds\":%.9g,\"rms_position_error\":%.9g}\n",
      particles, steps, seconds, static_cast<double>(particles) * steps / seconds,
      static_cast<double>(cpu_elapsed) / CLOCKS_PER_SEC, std::sqrt(squared_error / steps));
  return 0;
}
