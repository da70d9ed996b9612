// Triangulation: the position of a target from one measurement by each of
// the two sensors of a pair, with the covariance of that estimate — the
// paper's "measurements from pairs of sensors are merged (via triangulation)
// to obtain an estimate of the position of the target" (section 3.2.3), the
// direct estimator of its experiments.
//
// Two bearings, two ranges, or a bearing and a range are handled. The
// estimate is found in two steps:
//  1. Closed form: the crossing of the two bearing rays, of the two range
//     circles, or of the bearing ray with the range circle. Circles and a
//     ray and a circle may cross twice; then `options.prior_position` picks
//     the crossing nearer to it.
//  2. Ceres refinement: the least-squares point of the residuals whitened by
//     each sensor's sigma (bearing residuals are the angle from the measured
//     direction to the predicted one, wrapped to [-pi, pi], so a bearing
//     near +-pi is handled), plus a Gaussian prior term when
//     `options.prior_covariance` is set (then the estimate is the MAP fusion
//     of the prior and the pair).
//     Without a prior an exact crossing already zeroes both residuals, and
//     Ceres confirms it in no step.
// The covariance is the linearised one of Appendix A (equation A.1), taken at
// the estimate: P = (J^T J)^-1, with J the Jacobian of the whitened residuals
// (Ceres' automatic derivatives). For two bearings
//
//   det P = (sigma_a sigma_b r_a r_b / sin theta)^2,
//
// the square of the "bearing-gdop" metric (r the distances, theta the angle
// a-target-b), and for two ranges det P = (sigma_a sigma_b / sin theta)^2
// (Appendix A.2). It is the Cramer-Rao bound of the pair: for small noise the
// spread of the estimates over many noisy measurements.
//
//   foa::Sensor a = foa::Sensor::Bearing({0, 0}), b = foa::Sensor::Bearing({4, 0});
//   foa::filters::TriangulationResult fix =
//       foa::filters::Triangulate(a, foa::kPi / 4, b, 3 * foa::kPi / 4);
//   if (fix.ok()) Use(fix.position, fix.covariance);   // (2, 2), 8 sigma^2 Id
//
//   foa::filters::TriangulationOptions options;
//   options.prior_position = belief.mean;             // picks one of two crossings
//   fix = foa::filters::Triangulate(ranger_a, 5.0, ranger_b, 3.0, options);
//
// Cost: a closed form and a 2-parameter Ceres problem, a few microseconds.
//
// Warnings:
//  1. Units: positions in metres; bearings in radians, measured like
//     headings (0 along +x, counter-clockwise), any real value (2 pi is 0);
//     ranges in metres. The covariance is in m^2.
//  2. Degenerate geometry is a status, never NaN and never an exception:
//     when status != kOk the covariance is +inf on the diagonal and 0 off it
//     (no bounded estimate), and `position` is what the status documents —
//     finite always.
//  3. A pair of ranges, or a bearing ray crossing a range circle twice, is
//     ambiguous without `options.prior_position`: status kAmbiguous.
//  4. Fields of view and maximum ranges are not consulted: the measurements
//     are taken as given. The sensors and the options must be valid
//     (IsValid()); otherwise foa::InvariantError is thrown.
//  5. With a prior term the cost is not convex: Ceres finds the minimum it
//     reaches from the closed-form crossing (or from the prior position when
//     there is none), the global one when the noise is small. Without a
//     prior the closed form is already the global least-squares point.
//  6. Thread-safe: Triangulate() has no shared state. Ceres prints nothing.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "foa/geometry.h"
#include "foa/sensor.h"

namespace foa::filters {

enum class TriangulationStatus {
  // A unique estimate with a finite covariance.
  kOk,
  // A measured value is NaN or infinite, or a range is <= 0. `position` is
  // the fallback: the prior position, else the midpoint of the sensors.
  kInvalidMeasurement,
  // Two sensors of the same kind at the same place: their lines of sight
  // coincide, so they fix no position. `position` is the fallback.
  kCoincidentSensors,
  // Two bearings along parallel lines (equal or opposite directions, as for
  // a target on the line through the cameras): no single crossing.
  // `position` is the fallback.
  kParallelBearings,
  // The measurements do not meet: bearing rays whose lines cross behind a
  // sensor, range circles that miss each other (separate or nested), or a
  // bearing ray that misses the range circle. For two ranges `position` is
  // the least-squares point, which lies on the line through the sensors
  // between the two circles, where the pair has no information across that
  // line; otherwise it is the fallback.
  kNoIntersection,
  // Two crossings and no prior position to choose. `position` is the fallback.
  kAmbiguous,
  // A crossing exists (it is `position`) but the pair does not fix it to
  // first order: J^T J is singular. Lines of sight parallel at the crossing
  // (the target on the line through two bearing or two range sensors, the
  // circles tangent), or perpendicular for a bearing and a range (the ray
  // tangent to the circle).
  kSingularInformation,
  // No usable solution: the starting point is the prior position and lies
  // on a sensor, where a residual is undefined (Ceres is then not run), or
  // Ceres failed. `position` is the starting point.
  kSolverFailed,
};

// "ok", "invalid measurement", "coincident sensors", ...
const char* TriangulationStatusName(TriangulationStatus status);

struct TriangulationOptions {
  // A position near the target, m, finite. Picks the crossing nearer to it
  // when there are two; the fallback position of a failed result; the mean
  // of the prior term. Optional.
  std::optional<Vec2> prior_position;
  // The covariance of prior_position, m^2, symmetric positive definite
  // (needs prior_position). When set, the prior is a third residual and the
  // result is the MAP estimate with its posterior covariance; the problem is
  // then well posed even when the pair alone is not, so the degenerate
  // statuses other than kInvalidMeasurement and kSolverFailed do not occur.
  std::optional<Mat2> prior_covariance;
  // Most Ceres iterations, > 0.
  int max_num_iterations = 50;
  // J^T J counts as singular when its smallest eigenvalue is below this
  // fraction of its largest, in (0, 1). 1e-12 is near-parallel lines of
  // sight about 1e-6 rad apart, far above rounding (about 1e-16).
  double min_reciprocal_condition = 1e-12;

  // True when every field is in its documented range; otherwise false, with
  // the offending field and why in *why (when why is not null).
  bool IsValid(std::string* why) const;
};

// What Ceres did. Costs are Ceres' 1/2 * sum of squared whitened residuals,
// dimensionless.
struct TriangulationSolverSummary {
  int num_iterations = 0;  // successful plus unsuccessful steps
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool converged = false;  // a convergence tolerance was met
};

struct TriangulationResult {
  TriangulationStatus status = TriangulationStatus::kInvalidMeasurement;
  Vec2 position = Vec2::Zero();  // m; see the status for what it is when not kOk
  // m^2; finite iff ok(), else diag(+inf, +inf).
  Mat2 covariance = Vec2::Constant(std::numeric_limits<double>::infinity()).asDiagonal();
  // Absent when the closed form found no point to refine.
  std::optional<TriangulationSolverSummary> solver;

  bool ok() const { return status == TriangulationStatus::kOk; }
  // One line: the status, the position, sqrt(det P) and the Ceres facts.
  std::string BriefReport() const;
};

// The position of a target from `measurement_a` by sensor `a` and
// `measurement_b` by sensor `b` (a bearing in rad or a range in m, after
// each sensor's kind). Symmetric: swapping the two sensors with their
// measurements gives the same result.
TriangulationResult Triangulate(const Sensor& a, double measurement_a, const Sensor& b,
                                double measurement_b, const TriangulationOptions& options = {});

}  // namespace foa::filters
