#include "foa/filters/resampling.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "foa/check.h"
#include "internal/random.h"

namespace foa::filters {
namespace {

using internal::UnitUniform;

// The merge is the faster systematic draw while the effective sample size
// is at least this fraction of N: its inner loop then passes about one
// particle a point, a branch the processor predicts. Measured at 10^5
// particles (foa_bench --benchmark_filter=Resample, docs/PERFORMANCE.md):
// the merge takes 1.5 ns a particle at ESS = N, 3.8 at 0.96 N, 5.1 at
// 0.92 N and 11.6 at 0.6 N, the count 4.0-4.1 ns at any.
constexpr double kMergeSampleSizeFraction = 0.95;

// The sum of the weights, checking that they are finite, >= 0 and sum to
// more than 0.
double CheckedTotal(std::span<const double> weights) {
  FOA_CHECK(!weights.empty()) << "no weights to resample";
  // Eigen's vectorised reductions; a NaN or an infinity makes the sum
  // non-finite.
  const Eigen::Map<const Eigen::ArrayXd> w(weights.data(),
                                           static_cast<Eigen::Index>(weights.size()));
  const double total = w.sum();
  FOA_CHECK(std::isfinite(total) && total > 0 && w.minCoeff() >= 0)
      << "weights must be finite, >= 0, with a positive finite sum (sum " << total << ")";
  return total;
}

// The inverse-CDF merge every scheme ends with: for non-decreasing points
// point(0) <= point(1) <= ... in [0, total), ancestor j is the first i whose
// cumulative weight exceeds point(j). One pass over both, so O(N + M). The
// index stops at the last positive weight, so neither rounding (a point at
// or past the computed total) nor zero weights can pick a zero-weight
// particle.
template <typename Point>
void InverseCdfMerge(std::span<const double> weights, const Point& point,
                     std::span<int> ancestors) {
  int last_positive = static_cast<int>(weights.size()) - 1;
  while (last_positive > 0 && weights[last_positive] == 0) --last_positive;
  int i = 0;
  double cumulative = weights[0];
  for (std::size_t j = 0; j < ancestors.size(); ++j) {
    const double u = point(j);
    while (cumulative <= u && i < last_positive) cumulative += weights[++i];
    ancestors[j] = i;
  }
}

// The merge's answer for the systematic points p_j = (offset + j) stratum,
// by counting rather than merging: from the same cumulative sums C_i in the
// same order, so the same ancestors. Particle i below the last positive
// weight counts in ancestor j (the number of such i with C_i <= p_j) from
// the first point p_j >= C_i on, J_i = floor(C_i / stratum - offset) + 1 up
// to rounding, which the two loops correct by comparing with p_j itself
// (they almost never iterate). J_i grows with i, so ancestor j is one more
// than the last i with J_i <= j: each particle stores i + 1 at J_i (the last
// store at a point wins), and a running maximum fills the points between.
// No branch depends on the weights, where the merge's inner loop takes a
// branch a point on how many particles it passes.
void SystematicCount(std::span<const double> weights, double offset, double stratum,
                     std::span<int> ancestors) {
  const int m = static_cast<int>(ancestors.size());
  auto point = [&](int j) { return (offset + static_cast<double>(j)) * stratum; };
  const double per_stratum = 1.0 / stratum;
  int last_positive = static_cast<int>(weights.size()) - 1;
  while (last_positive > 0 && weights[last_positive] == 0) --last_positive;
  std::fill(ancestors.begin(), ancestors.end(), 0);
  int past_the_points = 0;  // where J_i = m stores: no point is at or past C_i
  double cumulative = 0.0;
  for (int i = 0; i < last_positive; ++i) {
    cumulative = i == 0 ? weights[0] : cumulative + weights[i];
    const double x = cumulative * per_stratum - offset;
    int j = x < 0 ? 0 : x >= m - 1 ? m : static_cast<int>(x) + 1;
    while (j > 0 && point(j - 1) >= cumulative) --j;
    while (j < m && point(j) < cumulative) ++j;
    *(j < m ? &ancestors[j] : &past_the_points) = i + 1;
  }
  int running = 0;
  for (int& ancestor : ancestors) ancestor = running = std::max(running, ancestor);
}

// M sorted uniforms in [0, 1) from M + 1 exponential spacings:
// (E_1 + ... + E_j) / (E_1 + ... + E_(M+1)), j = 1..M, are distributed as the
// order statistics of M independent uniforms. Then the merge.
void MultinomialDraw(std::span<const double> weights, double total, std::mt19937_64& rng,
                     std::span<int> ancestors) {
  std::vector<double> spacings(ancestors.size() + 1);
  double sum = 0.0;
  for (double& spacing : spacings) {
    spacing = -std::log(1.0 - UnitUniform(rng));  // 1 - U is in (0, 1]
    sum += spacing;
  }
  const double scale = total / sum;
  double partial = 0.0;
  InverseCdfMerge(
      weights,
      [&](std::size_t j) {
        partial += spacings[j];
        return partial * scale;
      },
      ancestors);
}

void ResidualDraw(std::span<const double> weights, double total, std::mt19937_64& rng,
                  std::span<int> ancestors) {
  const std::size_t n = weights.size();
  const double m = static_cast<double>(ancestors.size());
  // floor(M w_i) deterministic copies; the fractional parts are the weights
  // of the remaining draws.
  std::vector<int> copies(n);
  std::vector<double> fractions(n);
  long long remaining = static_cast<long long>(ancestors.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double expected = m * weights[i] / total;
    const double whole = std::floor(expected);
    copies[i] = static_cast<int>(whole);
    fractions[i] = expected - whole;
    remaining -= copies[i];
  }
  // Rounding can push the sum of the floors past M; drop the excess from
  // the last particles that have copies.
  for (std::size_t i = n; remaining < 0 && i-- > 0;) {
    if (copies[i] > 0) {
      --copies[i];
      ++remaining;
    }
  }
  if (remaining > 0) {
    std::vector<int> extra(static_cast<std::size_t>(remaining));
    double fraction_total = 0.0;
    for (double f : fractions) fraction_total += f;
    MultinomialDraw(fractions, fraction_total, rng, extra);
    for (int i : extra) ++copies[i];
  }
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < copies[i]; ++c) ancestors[next++] = static_cast<int>(i);
  }
}

}  // namespace

const char* ResamplingSchemeName(ResamplingScheme scheme) {
  switch (scheme) {
    case ResamplingScheme::kSystematic:
      return "systematic";
    case ResamplingScheme::kStratified:
      return "stratified";
    case ResamplingScheme::kResidual:
      return "residual";
    case ResamplingScheme::kMultinomial:
      return "multinomial";
  }
  return "unknown";
}

void Resample(ResamplingScheme scheme, std::span<const double> weights, std::mt19937_64& rng,
              std::span<int> ancestors) {
  FOA_CHECK(!ancestors.empty()) << "no ancestors to draw";
  const double total = CheckedTotal(weights);
  const double stratum = total / static_cast<double>(ancestors.size());
  switch (scheme) {
    case ResamplingScheme::kSystematic: {
      const double offset = UnitUniform(rng);
      const Eigen::Map<const Eigen::ArrayXd> w(weights.data(),
                                               static_cast<Eigen::Index>(weights.size()));
      // ESS >= f N, with ESS = total^2 / sum w^2.
      if (total * total >= kMergeSampleSizeFraction * weights.size() * w.square().sum()) {
        InverseCdfMerge(
            weights, [&](std::size_t j) { return (offset + static_cast<double>(j)) * stratum; },
            ancestors);
      } else {
        SystematicCount(weights, offset, stratum, ancestors);
      }
      return;
    }
    case ResamplingScheme::kStratified:
      InverseCdfMerge(
          weights,
          [&](std::size_t j) { return (UnitUniform(rng) + static_cast<double>(j)) * stratum; },
          ancestors);
      return;
    case ResamplingScheme::kResidual:
      ResidualDraw(weights, total, rng, ancestors);
      return;
    case ResamplingScheme::kMultinomial:
      MultinomialDraw(weights, total, rng, ancestors);
      return;
  }
}

double EffectiveSampleSize(std::span<const double> weights) {
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (double w : weights) {
    sum += w;
    sum_of_squares += w * w;
  }
  return sum_of_squares > 0 ? sum * sum / sum_of_squares : 0.0;
}

}  // namespace foa::filters
