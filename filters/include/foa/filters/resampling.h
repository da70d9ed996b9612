// Resampling: drawing a particle filter's next generation from its weighted
// particles — M ancestor indices such that particle i is copied N_i times
// with E[N_i] = M w_i / sum(w) (every scheme here is unbiased).
//
// The four classic schemes (Douc, Cappe and Moulines, "Comparison of
// resampling schemes for particle filtering", ISPA 2005), all O(N + M):
//  * kMultinomial: M independent draws from the weights (M sorted uniforms
//    from normalised exponential spacings, so no sort). Var N_i = M w_i (1 - w_i).
//  * kStratified: one uniform in each of the M strata [j, j + 1) / M.
//  * kSystematic: one uniform U, the points (U + j) / M. N_i is
//    floor(M w_i) or that plus one: the lowest variance, the fastest.
//  * kResidual: floor(M w_i) copies of each, the rest drawn multinomially
//    from the fractional parts.
// Stratified, systematic and residual each have Var N_i <= the multinomial
// M w_i (1 - w_i).
//
//   std::mt19937_64 rng(7);
//   std::vector<int> ancestors(weights.size());
//   foa::filters::Resample(foa::filters::ResamplingScheme::kSystematic, weights, rng, ancestors);
//   double ess = foa::filters::EffectiveSampleSize(weights);
//
// Warnings:
//  1. Weights must be finite and >= 0 with a positive sum; they need not be
//     normalised (FOA_CHECK).
//  2. The ancestors come out in ascending order, and a zero-weight particle
//     is never an ancestor.
//  3. Deterministic for a given generator state. Systematic draws one
//     uniform, stratified M, multinomial M + 1, residual at most M + 1.
#pragma once

#include <random>
#include <span>

namespace foa::filters {

enum class ResamplingScheme { kSystematic, kStratified, kResidual, kMultinomial };

// "systematic", "stratified", "residual" or "multinomial".
const char* ResamplingSchemeName(ResamplingScheme scheme);

// Fills `ancestors` (M = ancestors.size() >= 1 draws) from `weights` (N >= 1).
void Resample(ResamplingScheme scheme, std::span<const double> weights, std::mt19937_64& rng,
              std::span<int> ancestors);

// (sum w)^2 / sum w^2, in [1, N] for weights with a positive sum: the number
// of equally weighted particles carrying as much information. 0 when every
// weight is 0.
double EffectiveSampleSize(std::span<const double> weights);

}  // namespace foa::filters
