// The expected-posterior metrics: how uncertain the target's position would
// be after the pair's next two measurements, from the belief's covariance and
// the Fisher information of those measurements, rated by a chosen functional
// of the posterior position covariance
//
//   P = (P0^-1 + I_a + I_b)^-1
//
// (Appendix A of the paper, equation A.1, in information form with the prior
// P0 included): its determinant (the paper's criterion, the area of the error
// ellipse squared), its trace (the expected squared position error) or its
// largest eigenvalue (the variance along the worst axis).
//
// Registered as "expected-posterior" (determinant), "expected-posterior-trace"
// and "expected-posterior-max-eig". "Expected" because P is predicted before
// the measurements are taken: the linearised (Cramer-Rao) covariance of the
// fused estimate, at the belief's mean.
//
// Relation to "posterior-det" and "posterior-trace": there is one
// implementation, foa::PosteriorCovarianceMetric (the functor adapter of
// foa/posterior_covariance_metric.h), which builds each sensor's information
// once per target and then rates each pair in O(1). This factory only picks
// its functional: the determinant case IS the "posterior-det" metric (the
// same type, MakePosteriorDeterminantMetric()), the trace case IS
// "posterior-trace"; the largest eigenvalue is new. "particle-expected"
// (particle_expected_metric.h) is the same computation with the information
// averaged over the belief's particles instead of taken at its mean.
//
//   using foa::plugins::CovarianceFunctional;
//   std::unique_ptr<foa::ErrorMetric> worst_axis =
//       foa::plugins::MakeExpectedPosteriorMetric(CovarianceFunctional::kMaxEigenvalue);
//   double error = foa::PairError(*worst_axis, scene, belief, 0, 1);   // m^2
//
// Cost: O(m) information matrices and O(m^2) pairs of O(1) each for a target
// seen by m sensors: 10^6 pairs (m = 20) take about 20 ms on one core
// (bench/runs/metric_benchmark.h measures it).
//
// Warnings:
//  1. Units: the determinant is in m^4, the trace and the largest eigenvalue
//     in m^2.
//  2. +inf when the target is at one of the sensors, and, for a belief with
//     no covariance (no prior), when the lines of sight are parallel; see
//     foa/posterior_covariance_metric.h. Never NaN.
//  3. The information is taken at the belief's mean: a belief spread wide
//     compared with its distance to the sensors (or curved, as a particle
//     cloud can be) is better rated by "particle-expected".
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/plugins/metrics/posterior_metrics.h"

namespace foa::plugins {

// Which scalar of the posterior covariance P a metric reports.
enum class CovarianceFunctional {
  kDeterminant,    // det P, m^4 (Determinant, posterior_metrics.h)
  kTrace,          // trace P, m^2 (Trace, posterior_metrics.h)
  kMaxEigenvalue,  // largest eigenvalue of P, m^2 (MaxEigenvalue below)
};

// The largest eigenvalue of a symmetric 2x2 matrix in closed form,
// (a + d) / 2 + sqrt(((a - d) / 2)^2 + b^2) for P = [a b; b d], clamped at 0
// against rounding. hypot keeps the square root from overflowing.
struct MaxEigenvalue {
  double operator()(const Mat2& P) const {
    const double half_sum = 0.5 * (P(0, 0) + P(1, 1));
    const double half_difference = 0.5 * (P(0, 0) - P(1, 1));
    const double off_diagonal = 0.5 * (P(0, 1) + P(1, 0));
    return std::max(0.0, half_sum + std::hypot(half_difference, off_diagonal));
  }
};

// "expected-posterior" (kDeterminant, the same metric as "posterior-det"),
// "expected-posterior-trace" (kTrace, the same as "posterior-trace") and
// "expected-posterior-max-eig" (kMaxEigenvalue).
std::unique_ptr<ErrorMetric> MakeExpectedPosteriorMetric(
    CovarianceFunctional functional = CovarianceFunctional::kDeterminant);

}  // namespace foa::plugins
