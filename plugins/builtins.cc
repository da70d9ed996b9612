#include "foa/plugins/builtins.h"

#include <cmath>
#include <memory>

#include "foa/plugins/circle/circle_assigner.h"
#include "foa/plugins/exact/exact_assigner.h"
#include "foa/plugins/geometric/precondition.h"
#include "foa/plugins/greedy/greedy_assigner.h"
#include "foa/plugins/lagrangian/lagrangian_assigner.h"
#include "foa/plugins/line/line_two_approx_assigner.h"
#include "foa/plugins/line_greedy/line_greedy_assigner.h"
#include "foa/plugins/line_ptas/line_ptas_assigner.h"
#include "foa/plugins/match_assign/match_assign_assigner.h"
#include "foa/plugins/metrics/bearing_gdop_metric.h"
#include "foa/plugins/metrics/expected_posterior_metric.h"
#include "foa/plugins/metrics/particle_expected_metric.h"
#include "foa/plugins/metrics/posterior_metrics.h"
#include "foa/plugins/metrics/range_gdop_metric.h"
#include "foa/plugins/metrics/stereo_metric.h"
#include "foa/plugins/three_local/three_local_assigner.h"
#include "foa/plugins/two_local/two_local_assigner.h"

namespace foa::plugins {

void RegisterBuiltinMetrics(MetricRegistry& registry) {
  registry.Register("stereo-z-over-b", "Z / b: depth over baseline, bearing pairs (paper 3.2)",
                    [] { return std::make_unique<StereoMetric>(1); });
  registry.Register("stereo-z2-over-b",
                    "Z^2 / b: squared depth over baseline, bearing pairs (paper A.1)",
                    [] { return std::make_unique<StereoMetric>(2); });
  registry.Register("range-gdop", "1 / sin(angle a-k-b), range pairs (paper 3.3, A.2)",
                    [] { return std::make_unique<RangeGdopMetric>(); });
  registry.Register("bearing-gdop",
                    "sqrt det P from two bearings = s_a s_b r_a r_b / |sin angle|, m^2",
                    [] { return std::make_unique<BearingGdopMetric>(); });
  registry.Register("posterior-det",
                    "det of the posterior covariance, prior fused with both measurements, m^4 "
                    "(paper A)",
                    [] { return MakePosteriorDeterminantMetric(); });
  registry.Register("posterior-trace",
                    "trace of the posterior covariance, prior fused with both measurements, m^2",
                    [] { return MakePosteriorTraceMetric(); });
  registry.Register("expected-posterior",
                    "det of the posterior covariance from the belief's covariance and both "
                    "measurements' Fisher information, m^4 (paper A; the same metric as "
                    "posterior-det)",
                    [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kDeterminant); });
  registry.Register("expected-posterior-trace",
                    "trace of the expected posterior covariance, m^2 (the same metric as "
                    "posterior-trace)",
                    [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kTrace); });
  registry.Register(
      "expected-posterior-max-eig",
      "largest eigenvalue of the expected posterior covariance, m^2: the worst "
      "axis",
      [] { return MakeExpectedPosteriorMetric(CovarianceFunctional::kMaxEigenvalue); });
  registry.Register("particle-expected",
                    "det of the posterior covariance, Fisher information averaged over the "
                    "belief's particles, m^4 (paper 3.5.1, Spletzer and Taylor)",
                    [] { return MakeParticleExpectedMetric(CovarianceFunctional::kDeterminant); });
  registry.Register("particle-expected-trace",
                    "trace of the posterior covariance, information averaged over the "
                    "particles, m^2",
                    [] { return MakeParticleExpectedMetric(CovarianceFunctional::kTrace); });
  registry.Register(
      "particle-expected-max-eig",
      "largest eigenvalue of the posterior covariance, information averaged over "
      "the particles, m^2",
      [] { return MakeParticleExpectedMetric(CovarianceFunctional::kMaxEigenvalue); });
}

void RegisterBuiltinAssigners(AssignerRegistry& registry) {
  registry.Register("greedy", "Table 3: maximal packing in ascending error order",
                    [] { return std::make_unique<GreedyAssigner>(); });
  registry.Register("2-local", "Table 4: 1-out-2-in local search from greedy",
                    [] { return std::make_unique<TwoLocalAssigner>(); });
  registry.Register(
      "3-local", "local search with 2-out-3-in swaps (or 3-out-4-in), then 1-out-1-in for error",
      {{"swap-size", "3 or 4: the most tracks a swap brings in; ratio 9/5 or 5/3 (default 3)"}},
      [](const Parameters& parameters, std::string* why) -> std::unique_ptr<Assigner> {
        ThreeLocalAssigner::Options options;
        if (auto swap_size = parameters.find("swap-size"); swap_size != parameters.end()) {
          // A fraction must not round to a valid size.
          const double value = swap_size->second;
          if (!(value == std::trunc(value) && std::abs(value) < 1e6)) {
            if (why != nullptr) *why = "swap-size must be 3 or 4, got " + ShortNumber(value);
            return nullptr;
          }
          options.swap_size = static_cast<int>(value);
        }
        if (!options.IsValid(why)) return nullptr;
        return std::make_unique<ThreeLocalAssigner>(options);
      });
  registry.Register("exact", "integer program through CBC: the proven optimum",
                    [] { return std::make_unique<ExactAssigner>(); });
  registry.Register(
      "lagrangian",
      "LP-dual sensor prices, LP diving and guided packings: near-optimal, with a proven gap",
      {{"gap", "in [0, 1): stop once the proven relative gap is at most this (default 1e-3)"},
       {"iterations", "integer >= 0: at most this many price steps of each kind (default 2000)"}},
      [](const Parameters& parameters, std::string* why) -> std::unique_ptr<Assigner> {
        LagrangianAssigner::Options options;
        if (auto gap = parameters.find("gap"); gap != parameters.end()) options.gap = gap->second;
        if (auto iterations = parameters.find("iterations"); iterations != parameters.end()) {
          if (!(iterations->second >= 0 && iterations->second <= 1e9 &&
                iterations->second == std::floor(iterations->second))) {
            *why = "iterations must be an integer in [0, 10^9]";
            return nullptr;
          }
          options.max_iterations = static_cast<int>(iterations->second);
        }
        if (!options.IsValid(why)) return nullptr;
        return std::make_unique<LagrangianAssigner>(options);
      });
  registry.Register("line-2approx",
                    "Table 1: cameras on a line, c_i with c_(n+i), then Lemma 4 (Z / b)",
                    [] { return std::make_unique<LineTwoApproxAssigner>(); });
  registry.Register("line-greedy",
                    "3.2.1 baseline: cameras on a line, farthest target takes the longest baseline",
                    [] { return std::make_unique<LineGreedyAssigner>(); });
  registry.Register("match-assign",
                    "3.2.1 baseline: cameras on a line, max-total-baseline matching, then Lemma 4",
                    [] { return std::make_unique<MatchAssignAssigner>(); });
  registry.Register(
      "line-ptas", "Table 2: PTAS for equidistant cameras on a line (Z / b)",
      {{"epsilon", "in (0, 1]: ceil(1 / epsilon^2) blocks per side, 1 + O(epsilon) (default 0.5)"}},
      [](const Parameters& parameters, std::string* why) -> std::unique_ptr<Assigner> {
        LinePtasAssigner::Options options;
        if (auto epsilon = parameters.find("epsilon"); epsilon != parameters.end()) {
          options.epsilon = epsilon->second;
        }
        if (!options.IsValid(why)) return nullptr;
        return std::make_unique<LinePtasAssigner>(options);
      });
  registry.Register("circle-1.42",
                    "3.3: 4n range sensors equally spaced on a circle, quarter-turn pairs, swaps",
                    [] { return std::make_unique<CircleAssigner>(); });
}

const BuiltinRegistries& Builtins() {
  static const BuiltinRegistries registries = [] {
    BuiltinRegistries filled;
    RegisterBuiltins(filled.metrics, filled.assigners);
    return filled;
  }();
  return registries;
}

}  // namespace foa::plugins
