// Measurement information: what one sensor's measurement tells about a
// target's position, as a 2x2 Fisher information matrix, and the few
// geometric primitives the built-in error metrics share.
//
// A sensor measures h(x) of the target position x with Gaussian noise of
// standard deviation sigma. Linearised at the target, H = dh/dx, the
// measurement contributes the information I = H^T R^-1 H (paper Appendix A,
// equation A.1, read backwards: Cov_y = J Cov_x J^T inverts to information):
//  * bearing, h = atan2(dy, dx): H = u_perp^T / r, so I = u_perp u_perp^T / (sigma^2 r^2),
//    information across the line of sight only, falling with distance squared;
//  * range, h = |x - s|: H = u^T, so I = u u^T / sigma^2, information along the
//    line of sight only, independent of distance;
// where u is the unit vector from the sensor to the target, u_perp = u rotated
// by +90 degrees and r the distance. Information adds over independent
// measurements; its inverse is the covariance of the fused estimate.
//
//   std::optional<foa::Mat2> camera_info = foa::MeasurementInformation(camera, belief.mean);
//   std::optional<foa::Mat2> ranger_info = foa::MeasurementInformation(ranger, belief.mean);
//   if (camera_info && ranger_info) {
//     std::optional<foa::Mat2> P =
//         foa::PosteriorCovariance(belief.covariance, *camera_info + *ranger_info);
//   }
//
// Warnings:
//  1. Units: information is in m^-2 (covariances in m^2) for positions in
//     metres and sigma in the measurement's unit (rad for bearing, m for range).
//  2. One measurement's information has rank 1: a single sensor never fixes a
//     position, and two sensors whose lines of sight are parallel (the target
//     on the line through them) do not either. PosteriorCovariance() reports
//     that as nullopt, which the metrics turn into +inf.
//  3. Rounding can leave a truly degenerate geometry (collinear points not on
//     an axis) with a tiny positive determinant instead of zero: the result
//     is then a huge finite error rather than +inf. It is never NaN.
#pragma once

#include <cmath>
#include <optional>

#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/sensor.h"

namespace foa {

// The Fisher information H^T R^-1 H of one measurement by `sensor` of a
// target at `at`, linearised there (see the header comment). nullopt when the
// target is at the sensor (r == 0: the measurement is undefined) or the result
// is not finite.
std::optional<Mat2> MeasurementInformation(const Sensor& sensor, const Vec2& at);

// The covariance after fusing the measurement `information` (a sum of
// MeasurementInformation() values) with the prior covariance: with no prior,
// P = information^-1; with a prior P0, P = (P0^-1 + information)^-1, computed
// as (Id + P0 information)^-1 P0, which never inverts P0. So a singular prior
// is handled exactly: a direction of zero prior variance carries infinite
// information and keeps zero posterior variance. nullopt when the posterior
// is unbounded (no prior and det information <= 0) or not finite. The result
// is symmetric positive semi-definite.
std::optional<Mat2> PosteriorCovariance(const std::optional<Mat2>& prior_covariance,
                                        const Mat2& information);

// |sin| of the angle a-k-b, the angle at k between the rays to a and to b:
// a value in [0, 1]. 0 when k coincides with a or b (the angle is undefined)
// or the computation overflows, so callers need one test for degeneracy.
// Bitwise symmetric in a and b.
double SineOfAngle(const Vec2& a, const Vec2& k, const Vec2& b);

// `value` when it is finite, +inf otherwise (NaN included): the last step of
// a closed-form metric, so overflow never escapes as NaN.
inline double FiniteOrInfinite(double value) {
  return std::isfinite(value) ? value : kInfiniteError;
}

}  // namespace foa
