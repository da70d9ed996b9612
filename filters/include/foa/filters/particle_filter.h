// ParticleFilter: the sequential importance resampling (SIR) filter — a
// weighted particle cloud over a motion model's state, for beliefs that are
// not Gaussian (a banana behind one bearing, two range intersections).
//
// Each step (Gordon, Salmond and Smith, IEE Proc. F 140(2), 1993):
//  * Predict(dt): every particle moves as x <- F x + w, w ~ N(0, Q(dt));
//    with a control input u ~ N(value, U) (filter.h), x <- F x + G u + w,
//    w ~ N(0, Q(dt) + G U G^T): each particle draws its own input noise;
//  * Update(z): every particle's log-weight gains the log-likelihood of each
//    measurement, -r^2 / (2 sigma^2) for a residual r (bearings wrapped; a
//    position fix -r^T R^-1 r / 2); a residual beyond `gate_sigmas` standard
//    deviations (Mahalanobis, for a fix) makes the particle impossible;
//  * when the effective sample size (sum w)^2 / sum w^2 drops below
//    resample_threshold * N, resample (resampling.h) and reset the weights.
// Weights are kept as logarithms and normalised by their maximum, so a run of
// tiny likelihoods never underflows. If every particle is impossible anyway
// (all outside the gate, or NaN), the weights have collapsed: the filter
// re-spreads the particles around the last estimate, N(mean, inflation^2
// covariance) of the cloud before the update, weighs them again and reports
// it (UpdateReport::weight_collapse, num_collapses()). Repeated collapses
// widen the cloud geometrically until it reaches the measurements.
//
// Cost: O(N n^2) per Predict and O(N m) per Update for N particles, an
// n-dimensional state and m measurements, plus O(N) for resampling; one
// bearing costs a few dozen flops per particle (no atan2 call: a branch-free
// polynomial arctangent). The constant-velocity workload of `foa bench pf`
// (bench/runs/particle_filter_benchmark.h) runs at about 4.4e7
// particle-updates per processor second on one core of an AMD EPYC virtual
// machine (GCC 12, Release, the AVX-512 kernels; docs/PERFORMANCE.md).
//
// Layout, SIMD and threads: the state is a structure of arrays (one
// contiguous array per state component) cut into fixed blocks of kBlockSize
// particles. The per-particle loops — the normal draws, x <- F x + noise,
// the log-likelihoods with the exponentiation of the weights — are SIMD
// kernels compiled for every x86-64 level and chosen at run time for the
// processor (Highway), all of which give the same bits: no virtual call and
// no branch per particle, and no -march flag needed. The blocks are spread
// over at most `num_threads` threads of foa's shared pool (foa/parallel.h),
// yet the results are bit-for-bit the same for
// any thread count and any processor: each block draws its process noise
// from its own random stream (the std::mt19937_64 sequence, seeded from
// (seed, block)), so a particle's noise depends on its block and not on the
// thread that ran it, and the sums across blocks are taken in block order.
// (Drawing all the noise on one thread would also be deterministic, but the
// draws are a large part of a step and would not parallelise.) The
// resampling, an O(N) merge, runs on the calling thread.
//
// Memory: a filter holds its particles and their log-weights, (n + 1) N
// doubles for an n-dimensional state. The arrays only a step needs (the
// moved particles, the posterior log-weights and weights, the resampling's
// ancestors) belong to the calling thread and are shared by every filter
// it steps (warning 4): a bank of thousands of small filters fills and
// reads less than half the memory, and the scratch stays in the thread's
// cache.
//
//   foa::filters::ParticleFilterOptions options;
//   options.num_particles = 5000;
//   options.seed = 7;
//   foa::filters::ParticleFilter<foa::filters::ConstantVelocity> pf(
//       foa::filters::ConstantVelocity{0.1}, x0, P0, options);
//   pf.Predict(1.0);
//   foa::filters::UpdateReport report = pf.Update(bearings);
//   foa::TargetBelief belief = pf.belief();   // mean, covariance, particles
//
// Warnings:
//  1. belief(), mean() and covariance() are O(N) each: weighted sums over
//     the particles, not cached values.
//  2. The collapse recovery widens the cloud's own spread: a cloud of one
//     repeated particle (no process noise) cannot recover.
//  3. Compiled for RandomWalk and ConstantVelocity.
//  4. Each thread that steps a filter keeps scratch arrays for the largest
//     N it has stepped, about (n + 3) N doubles, until it ends.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "foa/filters/filter.h"
#include "foa/filters/motion_model.h"
#include "foa/filters/resampling.h"

namespace foa::filters {

namespace internal {
class MersenneTwister64;
}  // namespace internal

struct ParticleFilterOptions {
  // N, >= 1.
  int num_particles = 1000;
  ResamplingScheme resampling = ResamplingScheme::kSystematic;
  // Resample after an update whose effective sample size is below
  // resample_threshold * N; in [0, 1]. 1 resamples after every update, 0
  // never.
  double resample_threshold = 0.5;
  // A residual beyond this many standard deviations gives a particle zero
  // likelihood; > 0, +inf for no gate.
  double gate_sigmas = 10.0;
  // After a weight collapse the cloud's standard deviations are multiplied
  // by this factor, >= 1.
  double recovery_inflation = 3.0;
  // Threads for the per-particle loops, >= 1. The results do not depend on it.
  int num_threads = 1;
  // Seed of every random stream of the filter.
  std::uint64_t seed = 0;

  bool IsValid(std::string* why) const;
};

template <MotionModel Motion>
class ParticleFilter final : public Filter {
 public:
  using State = typename Motion::State;
  using StateMatrix = typename Motion::StateMatrix;
  static constexpr int kStateSize = Motion::kStateSize;
  // Particles per block of work and per random stream.
  static constexpr int kBlockSize = 2048;

  // N particles drawn from N(mean, covariance), equally weighted. Checks the
  // options, and a finite symmetric PSD covariance (FOA_CHECK).
  ParticleFilter(Motion motion, const State& mean, const StateMatrix& covariance,
                 ParticleFilterOptions options = {});
  ~ParticleFilter() override;
  ParticleFilter(const ParticleFilter&) = delete;
  ParticleFilter& operator=(const ParticleFilter&) = delete;

  using Filter::Predict;
  void Predict(double dt, const ControlInput& control) override;
  UpdateReport Update(std::span<const Measurement> measurements) override;
  TargetBelief belief() const override;
  void WriteBelief(TargetBelief& out) const override;
  Vec2 PositionMean() const override { return mean().template head<2>(); }

  // Weighted mean and covariance of the full state, O(N) (warning 1).
  State mean() const;
  StateMatrix covariance() const;

  int num_particles() const { return options_.num_particles; }
  // State component `component` (0 = x, 1 = y, ...) of every particle.
  std::span<const double> particles(int component) const { return state_[component]; }
  // The normalised weights, O(N).
  std::vector<double> weights() const;
  // Weight collapses recovered from so far.
  int num_collapses() const { return num_collapses_; }
  const ParticleFilterOptions& options() const { return options_; }
  const Motion& motion() const { return motion_; }

 private:
  int num_blocks() const { return (options_.num_particles + kBlockSize - 1) / kBlockSize; }
  // Runs task(block) for every block, on options_.num_threads threads.
  template <typename Task>
  void ForEachBlock(const Task& task) const;
  // Every particle x <- F x + offset + S n, n ~ N(0, I) from its block's stream.
  void Transform(const StateMatrix& F, const State& offset, const StateMatrix& S);
  // The calling thread's scratch arrays (warning 4), sized for this filter.
  struct Workspace;
  Workspace& ThreadWorkspace() const;
  // The log-weights plus the measurements' log-likelihoods into
  // workspace.posterior (NaN made -inf) and the matching weights, up to a
  // common factor, into workspace.weights; returns the maximum posterior
  // log-weight, -inf when the weights collapsed, and otherwise the
  // effective sample size in *ess.
  double Weigh(std::span<const Measurement> measurements, Workspace& workspace, double* ess);
  // weights[i] = exp(log_weights[i] - max_log_weight), their sum into *sum;
  // returns the effective sample size.
  double Exponentiate(const std::vector<double>& log_weights, double max_log_weight,
                      std::span<double> weights, double* sum) const;
  // The normalised weights into `weights` (num_particles of them):
  // exp(log_weights_) / their sum, or 1 / n each, the same bits, without
  // the exponentiation when every log-weight is 0.
  void NormalisedWeights(std::span<double> weights) const;
  // Mean and covariance of the state under the normalised `weights` (either
  // output may be null).
  void Moments(std::span<const double> weights, State* mean, StateMatrix* covariance) const;
  // Draws the particles afresh from N(mean, inflation^2 covariance) of the
  // current cloud, equally weighted.
  void Respread();

  Motion motion_;
  ParticleFilterOptions options_;
  std::array<std::vector<double>, kStateSize> state_;
  // Unnormalised, maximum exactly 0; unread (and not kept at 0) while
  // equal_weights_: then every log-weight is 0.
  std::vector<double> log_weights_;
  bool equal_weights_ = true;
  std::vector<internal::MersenneTwister64> block_rngs_;  // one stream per block
  std::mt19937_64 resampling_rng_;
  int num_collapses_ = 0;
};

extern template class ParticleFilter<RandomWalk>;
extern template class ParticleFilter<ConstantVelocity>;

}  // namespace foa::filters
