#include "foa/filters/particle_filter.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "foa/check.h"
#include "foa/logger.h"
#include "foa/parallel.h"
#include "internal/linear_algebra.h"
#include "internal/measurement_selection.h"
#include "internal/particle_kernels.h"
#include "internal/random.h"

namespace foa::filters {
namespace {

constexpr double kImpossible = -std::numeric_limits<double>::infinity();

// The blocks' sums added in block order, so the same for any thread count;
// returns the effective sample size (sum w)^2 / sum w^2.
double CombineBlockSums(const std::vector<double>& block_sum,
                        const std::vector<double>& block_sum_of_squares, double* sum) {
  double s = 0.0;
  double s2 = 0.0;
  for (std::size_t block = 0; block < block_sum.size(); ++block) {
    s += block_sum[block];
    s2 += block_sum_of_squares[block];
  }
  *sum = s;
  return s * s / s2;
}

}  // namespace

template <MotionModel Motion>
struct ParticleFilter<Motion>::Workspace {
  std::array<std::vector<double>, kStateSize> moved;  // Transform's and resampling's output
  std::vector<double> posterior;                      // log-weights after weighting
  std::vector<double> weights;                        // exp(posterior - max), or normalised
  std::vector<int> ancestors;                         // resampling's output
};

template <MotionModel Motion>
typename ParticleFilter<Motion>::Workspace& ParticleFilter<Motion>::ThreadWorkspace() const {
  thread_local Workspace workspace;
  const std::size_t n = static_cast<std::size_t>(options_.num_particles);
  // Sizes only: every array is written before it is read.
  for (std::vector<double>& component : workspace.moved) component.resize(n);
  workspace.posterior.resize(n);
  workspace.weights.resize(n);
  workspace.ancestors.resize(n);
  return workspace;
}

bool ParticleFilterOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (num_particles < 1) return fail("num_particles: must be >= 1");
  if (!(resample_threshold >= 0 && resample_threshold <= 1)) {
    return fail("resample_threshold: must be in [0, 1]");
  }
  if (!(gate_sigmas > 0)) return fail("gate_sigmas: must be > 0 (+inf for no gate)");
  if (!(recovery_inflation >= 1) || !std::isfinite(recovery_inflation)) {
    return fail("recovery_inflation: must be finite and >= 1");
  }
  if (num_threads < 1) return fail("num_threads: must be >= 1");
  return true;
}

template <MotionModel Motion>
ParticleFilter<Motion>::ParticleFilter(Motion motion, const State& mean,
                                       const StateMatrix& covariance, ParticleFilterOptions options)
    : motion_(motion), options_(options), resampling_rng_(internal::StreamSeed(options.seed, 0)) {
  std::string why;
  FOA_CHECK(options_.IsValid(&why)) << why;
  FOA_CHECK(motion_.IsValid(&why)) << why;
  FOA_CHECK(mean.allFinite()) << "the initial mean is not finite";
  FOA_CHECK(internal::IsSymmetricPsd(covariance))
      << "the initial covariance is not finite symmetric PSD:\n"
      << covariance;
  const int n = options_.num_particles;
  for (std::vector<double>& component : state_) component.assign(n, 0.0);
  log_weights_.assign(n, 0.0);
  const int blocks = (n + kBlockSize - 1) / kBlockSize;
  block_rngs_.reserve(blocks);
  for (int block = 0; block < blocks; ++block) {
    block_rngs_.emplace_back(internal::StreamSeed(options_.seed, block + 1));
  }
  Transform(StateMatrix::Zero(), mean, internal::SquareRoot(covariance));
}

template <MotionModel Motion>
ParticleFilter<Motion>::~ParticleFilter() = default;

template <MotionModel Motion>
template <typename Task>
void ParticleFilter<Motion>::ForEachBlock(const Task& task) const {
  ParallelFor(num_blocks(), options_.num_threads, task);
}

template <MotionModel Motion>
void ParticleFilter<Motion>::Transform(const StateMatrix& F, const State& offset,
                                       const StateMatrix& S) {
  std::array<std::vector<double>, kStateSize>& moved = ThreadWorkspace().moved;
  ForEachBlock([&](int block) {
    const int begin = block * kBlockSize;
    const int count = std::min(options_.num_particles, begin + kBlockSize) - begin;
    // The block's normals, component by component, from its own stream.
    std::array<std::array<double, kBlockSize>, kStateSize> noise;
    internal::NormalSampler normal;
    for (auto& component : noise) {
      internal::FillNormals(block_rngs_[block], normal, component.data(), count);
    }
    // x_r <- offset_r + sum_c F_rc x_c + sum_c S_rc n_c, one vectorised pass
    // per row over its nonzero terms (F and S of the constant-velocity model
    // are mostly zeros).
    for (int r = 0; r < kStateSize; ++r) {
      std::array<double, 2 * kStateSize> coefficients;
      std::array<const double*, 2 * kStateSize> sources;
      int terms = 0;
      for (int c = 0; c < kStateSize; ++c) {
        if (F(r, c) != 0) {
          coefficients[terms] = F(r, c);
          sources[terms++] = state_[c].data() + begin;
        }
        if (S(r, c) != 0) {
          coefficients[terms] = S(r, c);
          sources[terms++] = noise[c].data();
        }
      }
      internal::LinearCombination(offset[r], std::span(coefficients.data(), terms), sources.data(),
                                  count, moved[r].data() + begin);
    }
  });
  std::swap(state_, moved);
}

template <MotionModel Motion>
void ParticleFilter<Motion>::Predict(double dt, const ControlInput& control) {
  FOA_CHECK(std::isfinite(dt) && dt >= 0) << "dt = " << dt << "; must be finite and >= 0";
  std::string why;
  FOA_CHECK(control.IsValid(&why)) << why;
  const typename Motion::InputMatrix G = motion_.InputGain(dt);
  const State offset = G * control.value;
  const StateMatrix noise = motion_.ProcessNoise(dt) + G * control.covariance * G.transpose();
  if (dt == 0 && offset.isZero(0) && noise.isZero(0)) return;  // F = I, nothing added
  Transform(motion_.Transition(dt), offset, internal::SquareRoot(noise));
}

template <MotionModel Motion>
double ParticleFilter<Motion>::Weigh(std::span<const Measurement> measurements,
                                     Workspace& workspace, double* effective_sample_size) {
  // Log-weights have maximum 0 and log-likelihoods are <= 0, so the
  // posterior log-weights are <= 0 and, unless the measurements surprise
  // every particle, their maximum is modest: then exp(posterior) can be taken
  // in the same pass, without the maximum, and neither the weights nor their
  // squares underflow (e^-300 squared is 1e-261). Otherwise a second pass
  // exponentiates relative to the maximum.
  constexpr double kDirectExponentFloor = -300.0;
  const std::vector<internal::LikelihoodTerm> terms =
      internal::LikelihoodTerms(measurements, options_.gate_sigmas);
  std::vector<double> block_max(num_blocks());
  std::vector<double> block_sum(num_blocks());
  std::vector<double> block_sum_of_squares(num_blocks());
  ForEachBlock([&](int block) {
    const int begin = block * kBlockSize;
    const int count = std::min(options_.num_particles, begin + kBlockSize) - begin;
    const internal::BlockSums sums = internal::WeighBlock(
        terms, state_[0].data() + begin, state_[1].data() + begin,
        equal_weights_ ? nullptr : log_weights_.data() + begin, count,
        workspace.posterior.data() + begin, workspace.weights.data() + begin);
    block_max[block] = sums.max;
    block_sum[block] = sums.sum;
    block_sum_of_squares[block] = sums.sum_of_squares;
  });
  const double max = *std::max_element(block_max.begin(), block_max.end());
  if (!(max > kImpossible)) return max;
  double sum = 0.0;
  if (max >= kDirectExponentFloor) {
    *effective_sample_size = CombineBlockSums(block_sum, block_sum_of_squares, &sum);
  } else {
    *effective_sample_size = Exponentiate(workspace.posterior, max, workspace.weights, &sum);
  }
  return max;
}

template <MotionModel Motion>
double ParticleFilter<Motion>::Exponentiate(const std::vector<double>& log_weights,
                                            double max_log_weight, std::span<double> weights,
                                            double* sum) const {
  std::vector<double> block_sum(num_blocks());
  std::vector<double> block_sum_of_squares(num_blocks());
  ForEachBlock([&](int block) {
    const int begin = block * kBlockSize;
    const int count = std::min(options_.num_particles, begin + kBlockSize) - begin;
    const internal::BlockSums sums = internal::ExponentiateBlock(
        log_weights.data() + begin, max_log_weight, count, weights.data() + begin);
    block_sum[block] = sums.sum;
    block_sum_of_squares[block] = sums.sum_of_squares;
  });
  return CombineBlockSums(block_sum, block_sum_of_squares, sum);
}

template <MotionModel Motion>
void ParticleFilter<Motion>::NormalisedWeights(std::span<double> weights) const {
  if (equal_weights_) {
    // exp(0) = 1 exactly and n ones sum to n exactly: the quotient below.
    std::fill(weights.begin(), weights.end(), 1.0 / options_.num_particles);
    return;
  }
  double sum = 0.0;
  Exponentiate(log_weights_, 0.0, weights, &sum);  // the log-weights' maximum is 0
  for (double& value : weights) value /= sum;
}

template <MotionModel Motion>
std::vector<double> ParticleFilter<Motion>::weights() const {
  std::vector<double> w(options_.num_particles);
  NormalisedWeights(w);
  return w;
}

template <MotionModel Motion>
void ParticleFilter<Motion>::Moments(std::span<const double> w, State* mean,
                                     StateMatrix* covariance) const {
  const int n = options_.num_particles;
  State m = State::Zero();
  for (int k = 0; k < kStateSize; ++k) m[k] = internal::WeightedSum(w.data(), state_[k].data(), n);
  if (mean != nullptr) *mean = m;
  if (covariance == nullptr) return;
  StateMatrix c = StateMatrix::Zero();
  for (int r = 0; r < kStateSize; ++r) {
    for (int k = r; k < kStateSize; ++k) {
      c(r, k) = c(k, r) =
          internal::WeightedCentralSum(w.data(), state_[r].data(), m[r], state_[k].data(), m[k], n);
    }
  }
  *covariance = c;
}

template <MotionModel Motion>
typename ParticleFilter<Motion>::State ParticleFilter<Motion>::mean() const {
  std::vector<double>& w = ThreadWorkspace().weights;
  NormalisedWeights(w);
  State m;
  Moments(w, &m, nullptr);
  return m;
}

template <MotionModel Motion>
typename ParticleFilter<Motion>::StateMatrix ParticleFilter<Motion>::covariance() const {
  std::vector<double>& w = ThreadWorkspace().weights;
  NormalisedWeights(w);
  StateMatrix c;
  Moments(w, nullptr, &c);
  return c;
}

template <MotionModel Motion>
TargetBelief ParticleFilter<Motion>::belief() const {
  TargetBelief belief;
  WriteBelief(belief);
  return belief;
}

template <MotionModel Motion>
void ParticleFilter<Motion>::WriteBelief(TargetBelief& out) const {
  // One pass of exp() for the moments and the belief's weights alike, into
  // the belief's own storage (resize() keeps it when n is unchanged).
  const int n = options_.num_particles;
  out.weights.resize(n);
  const std::span<double> w(out.weights.data(), static_cast<std::size_t>(n));
  NormalisedWeights(w);
  State m;
  StateMatrix c;
  Moments(w, &m, &c);
  out.mean = m.template head<2>();
  out.covariance = c.template topLeftCorner<2, 2>();
  out.particles.resize(2, n);
  for (int i = 0; i < n; ++i) out.particles.col(i) = Vec2(state_[0][i], state_[1][i]);
}

template <MotionModel Motion>
void ParticleFilter<Motion>::Respread() {
  std::vector<double>& w = ThreadWorkspace().weights;
  NormalisedWeights(w);
  State m;
  StateMatrix c;
  Moments(w, &m, &c);
  Transform(StateMatrix::Zero(), m,
            options_.recovery_inflation * internal::SquareRoot(internal::Symmetrized(c)));
  equal_weights_ = true;
}

template <MotionModel Motion>
UpdateReport ParticleFilter<Motion>::Update(std::span<const Measurement> measurements) {
  UpdateReport report;
  const std::vector<Measurement> kept =
      internal::SelectMeasurements(measurements, "ParticleFilter", internal::AcceptAll, &report);
  if (kept.empty()) return report;

  Workspace& workspace = ThreadWorkspace();
  double ess = 0.0;
  double max_log_weight = Weigh(kept, workspace, &ess);
  if (!(max_log_weight > kImpossible)) {
    report.weight_collapse = true;
    ++num_collapses_;
    logger()->warn(
        "ParticleFilter: every particle has zero likelihood; re-spreading {} particles around "
        "the last estimate ({} collapses so far)",
        options_.num_particles, num_collapses_);
    Respread();
    max_log_weight = Weigh(kept, workspace, &ess);
    if (!(max_log_weight > kImpossible)) {
      // Still nothing possible: keep the wider cloud, equally weighted, for
      // the next step to search from.
      report.effective_sample_size = options_.num_particles;
      return report;
    }
  }
  report.effective_sample_size = ess;
  const double threshold = options_.resample_threshold;
  if (threshold >= 1.0 || ess < threshold * options_.num_particles) {
    Resample(options_.resampling, workspace.weights, resampling_rng_, workspace.ancestors);
    ForEachBlock([&](int block) {
      const int begin = block * kBlockSize;
      const int end = std::min(options_.num_particles, begin + kBlockSize);
      for (int k = 0; k < kStateSize; ++k) {
        const double* from = state_[k].data();
        double* to = workspace.moved[k].data();
        for (int i = begin; i < end; ++i) to[i] = from[workspace.ancestors[i]];
      }
    });
    std::swap(state_, workspace.moved);
    equal_weights_ = true;
    report.resampled = true;
  } else {
    // Keep the posterior log-weights, shifted so that their maximum is 0.
    std::transform(workspace.posterior.begin(), workspace.posterior.end(), log_weights_.begin(),
                   [max_log_weight](double value) { return value - max_log_weight; });
    equal_weights_ = false;
  }
  return report;
}

template class ParticleFilter<RandomWalk>;
template class ParticleFilter<ConstantVelocity>;

}  // namespace foa::filters
