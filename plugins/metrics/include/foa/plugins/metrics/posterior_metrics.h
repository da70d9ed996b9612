// The posterior-covariance metrics: the target's prior belief fused with
// the pair's two measurements (bearing, range or one of each), rated by the
// determinant — the paper's Appendix A criterion, det Cov_y of equation A.1,
// here with the prior included — or by the trace, the expected squared
// position error.
//
//   std::unique_ptr<foa::ErrorMetric> det = foa::plugins::MakePosteriorDeterminantMetric();
//   std::unique_ptr<foa::ErrorMetric> trace = foa::plugins::MakePosteriorTraceMetric();
//   double error = foa::PairError(*trace, scene, belief, 0, 1);   // m^2
//
// Both are foa::PosteriorCovarianceMetric instances; see
// foa/posterior_covariance_metric.h for how P is formed, when the error is
// +inf, and how to wrap a functional of your own.
//
// Warnings:
//  1. Units: "posterior-det" is in m^4, "posterior-trace" in m^2.
//  2. A target without a covariance has no prior: a pair whose lines of
//     sight are parallel is then +inf. With a prior every pair is finite
//     unless the target is at one of the sensors.
#pragma once

#include <algorithm>
#include <memory>

#include "foa/error_metric.h"
#include "foa/geometry.h"

namespace foa::plugins {

// det P, clamped at 0 against rounding when P is singular.
struct Determinant {
  double operator()(const Mat2& P) const {
    return std::max(0.0, P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0));
  }
};

// trace P = E|x - x_hat|^2, clamped at 0 against rounding.
struct Trace {
  double operator()(const Mat2& P) const { return std::max(0.0, P.trace()); }
};

// "posterior-det".
std::unique_ptr<ErrorMetric> MakePosteriorDeterminantMetric();
// "posterior-trace".
std::unique_ptr<ErrorMetric> MakePosteriorTraceMetric();

}  // namespace foa::plugins
