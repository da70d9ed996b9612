// The particle filter's per-particle loops on SIMD lanes: the bearing,
// range and fix log-likelihoods with the exponentiation of the weights, the
// linear map of Predict and the normal draws. Written once with Highway
// (google/highway) and compiled for every x86-64 level from portable scalar
// code (Highway's SCALAR, or EMU128 with GCC 12.3 and later) through SSSE3,
// SSE4, AVX2 and AVX-512; each call runs the best one the processor
// supports, chosen at run time, so the default build runs on any x86-64 and
// needs no -march flag.
//
// Every level gives the same bits: the kernels use no fused multiply-add
// (the file is compiled with -ffp-contract=off), take each operation in the
// order of the scalar formula, and sum in eight fixed partial sums whatever
// the vector width. A seed therefore gives the same particles on every
// machine and for every thread count (particle_kernels_test.cc checks each
// level against the scalar one, and FillNormals against NormalSampler).
//
//   std::vector<LikelihoodTerm> terms = LikelihoodTerms(measurements, 10.0);
//   BlockSums sums = WeighBlock(terms, x, y, prior, count, posterior, weights);
//
// Warnings:
//  1. The exponential is Cephes' exp (Moshier, "Methods and Programs for
//     Mathematical Functions", 1989), within 2 ulp of std::exp on
//     [-708, 0]; below -708 it is 0, as for -inf. Its argument must be <= 0.
//  2. The arrays may not overlap, except where a comment allows it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "foa/filters/measurement.h"
#include "internal/random.h"

namespace foa::filters::internal {

// One measurement's log-likelihood, its constants worked out once.
struct LikelihoodTerm {
  MeasurementKind kind = MeasurementKind::kBearing;
  double px = 0.0, py = 0.0;  // sensor position, or the fix, m
  double ux = 0.0, uy = 0.0;  // bearing: unit vector along the measured direction
  double range = 0.0;         // range: the measured distance, m
  double scale = 0.0;         // bearing, range: -1 / (2 sigma^2)
  double gate = 0.0;          // bearing, range: the residual's limit; fix: squared
  double info_xx = 0.0, info_xy = 0.0, info_yy = 0.0;  // fix: R^-1
};
std::vector<LikelihoodTerm> LikelihoodTerms(std::span<const Measurement> measurements,
                                            double gate_sigmas);

// The maximum of a block's log-weights and the sum and sum of squares of
// its weights.
struct BlockSums {
  double max = 0.0;
  double sum = 0.0;
  double sum_of_squares = 0.0;
};

// For the `count` particles at (x[i], y[i]): posterior[i] = prior[i] (0
// when prior is null) + sum of the terms' log-likelihoods (-inf beyond a
// gate; a NaN made -inf), and weights[i] = exp(posterior[i]) (warning 1).
// prior may be posterior.
BlockSums WeighBlock(std::span<const LikelihoodTerm> terms, const double* x, const double* y,
                     const double* prior, int count, double* posterior, double* weights);

// weights[i] = exp(log_weights[i] - offset), with log_weights[i] <= offset.
BlockSums ExponentiateBlock(const double* log_weights, double offset, int count, double* weights);

// out[i] = offset + sum_k coefficients[k] * sources[k][i], the terms added
// in order k = 0, 1, ...
void LinearCombination(double offset, std::span<const double> coefficients,
                       const double* const* sources, int count, double* out);

// out[0 .. count) = count draws of normal(rng), the same values in the same
// order as calling it count times.
void FillNormals(MersenneTwister64& rng, NormalSampler& normal, double* out, int count);

// The weighted sums of the particles' moments over i in [0, count), in the
// eight partial sums: sum_i w[i] a[i], and sum_i (w[i] (a[i] - a_mean))
// (b[i] - b_mean).
double WeightedSum(const double* w, const double* a, int count);
double WeightedCentralSum(const double* w, const double* a, double a_mean, const double* b,
                          double b_mean, int count);

// |atan2(u x d, u . d)| for each i, d = (dx[i], dy[i]): the magnitude of a
// bearing's wrapped residual for u along the measured direction, within
// 5e-12 rad of std::atan2, without calling it (the kernel of the bearing
// likelihood, for tests).
void AnglesBetween(double ux, double uy, const double* dx, const double* dy, int count,
                   double* out);

// The instruction-set levels compiled in that this processor runs, best
// last; and, for tests, a scope in which the kernels run `target` (a
// Highway target bit) rather than the best.
std::vector<std::int64_t> SimdTargets();
const char* SimdTargetName(std::int64_t target);
class ScopedSimdTarget {
 public:
  explicit ScopedSimdTarget(std::int64_t target);
  ~ScopedSimdTarget();
  ScopedSimdTarget(const ScopedSimdTarget&) = delete;
  ScopedSimdTarget& operator=(const ScopedSimdTarget&) = delete;
};

}  // namespace foa::filters::internal
