#include "foa/filters/triangulation.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "foa/check.h"
#include "foa/measurement_information.h"

namespace foa::filters {
namespace {

using Status = TriangulationStatus;

// Directions whose |sin| is below this are parallel to rounding: the cos and
// sin of a measured angle carry an error of about 1e-16, and a crossing
// computed through a smaller sine is noise.
constexpr double kParallelSine = 1e-12;

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

Vec2 Direction(double bearing) { return {std::cos(bearing), std::sin(bearing)}; }

bool IsValidMeasurement(const Sensor& sensor, double value) {
  return std::isfinite(value) && (sensor.kind == SensorKind::kBearing || value > 0);
}

// The closed-form first step: a point to refine, or why there is none.
struct Crossing {
  Status status = Status::kOk;
  std::optional<Vec2> point;
};

// One crossing is the answer; of two, the one nearer the prior position.
Crossing PickCrossing(const std::vector<Vec2>& points, const std::optional<Vec2>& prior) {
  if (points.empty()) return {Status::kNoIntersection, std::nullopt};
  if (points.size() == 1 || points[0] == points[1]) return {Status::kOk, points[0]};
  if (!prior) return {Status::kAmbiguous, std::nullopt};
  const bool first = (points[0] - *prior).squaredNorm() <= (points[1] - *prior).squaredNorm();
  return {Status::kOk, first ? points[0] : points[1]};
}

// The crossing of the rays s_a + t_a m_a and s_b + t_b m_b, t > 0. From
// t_a m_a - t_b m_b = s_b - s_a, taking the cross product with m_b and with
// m_a isolates t_a and t_b.
Crossing CrossBearings(const Sensor& a, double bearing_a, const Sensor& b, double bearing_b) {
  const Vec2 m_a = Direction(bearing_a);
  const Vec2 m_b = Direction(bearing_b);
  const double sine = Cross(m_a, m_b);
  if (std::abs(sine) <= kParallelSine) return {Status::kParallelBearings, std::nullopt};
  const Vec2 baseline = b.position - a.position;
  const double t_a = Cross(baseline, m_b) / sine;
  const double t_b = Cross(baseline, m_a) / sine;
  // The lines cross behind a sensor (or at one): the rays never meet.
  if (!(t_a > 0 && t_b > 0)) return {Status::kNoIntersection, std::nullopt};
  return {Status::kOk, a.position + t_a * m_a};
}

// The crossings of the circles |x - s_a| = r_a and |x - s_b| = r_b. They lie
// on the radical line, at `along` from s_a towards s_b and +-sqrt(h2) across.
// When the circles miss, the least-squares point: it lies on the line through
// the centres (elsewhere the two gradients are independent, so a stationary
// point would zero both residuals), between p_a and p_b, the points of each
// circle nearest the other, at the fraction sigma_a^2 / (sigma_a^2 +
// sigma_b^2) from p_a — the minimiser of the weighted squared gaps.
Crossing CrossRanges(const Sensor& a, double r_a, const Sensor& b, double r_b,
                     const std::optional<Vec2>& prior) {
  const Vec2 baseline = b.position - a.position;
  const double d = baseline.norm();
  const Vec2 e = baseline / d;
  const Vec2 e_perp(-e.y(), e.x());
  const double along = (r_a * r_a - r_b * r_b + d * d) / (2 * d);
  const double h2 = r_a * r_a - along * along;
  if (h2 >= 0 && std::isfinite(h2)) {
    const Vec2 foot = a.position + along * e;
    const Vec2 across = std::sqrt(h2) * e_perp;
    return PickCrossing({foot + across, foot - across}, prior);
  }
  // Which way the circles miss: the largest of the three gaps (only one is
  // positive in exact arithmetic; the largest is robust to rounding).
  const double gap_apart = d - r_a - r_b;
  const double gap_a_holds_b = r_a - r_b - d;
  const double gap_b_holds_a = r_b - r_a - d;
  Vec2 p_a;
  Vec2 p_b;
  if (gap_apart >= std::max(gap_a_holds_b, gap_b_holds_a)) {
    p_a = a.position + r_a * e;
    p_b = b.position - r_b * e;
  } else if (gap_a_holds_b >= gap_b_holds_a) {
    p_a = a.position + r_a * e;
    p_b = b.position + r_b * e;
  } else {
    p_a = a.position - r_a * e;
    p_b = b.position - r_b * e;
  }
  const double var_a = a.sigma * a.sigma;
  const double var_b = b.sigma * b.sigma;
  return {Status::kNoIntersection, p_a + var_a / (var_a + var_b) * (p_b - p_a)};
}

// The crossings of the ray s + t m (t > 0) with the circle |x - c| = r:
// |w + t m| = r with w = s - c gives t^2 + 2 (m.w) t + |w|^2 - r^2 = 0,
// solved in the cancellation-free form (t1 = -(m.w) -+ root, t2 = c0 / t1).
Crossing CrossBearingAndRange(const Sensor& camera, double bearing, const Sensor& ranger,
                              double range, const std::optional<Vec2>& prior) {
  const Vec2 m = Direction(bearing);
  const Vec2 w = camera.position - ranger.position;
  const double half_b = m.dot(w);
  const double c0 = w.squaredNorm() - range * range;
  const double discriminant = half_b * half_b - c0;
  if (!(discriminant >= 0)) return {Status::kNoIntersection, std::nullopt};
  const double t1 = -(half_b + std::copysign(std::sqrt(discriminant), half_b));
  std::vector<Vec2> points;
  if (t1 != 0) {
    for (double t : {t1, c0 / t1}) {
      if (t > 0) points.push_back(camera.position + t * m);
    }
  }
  return PickCrossing(points, prior);
}

Crossing CrossMeasurements(const Sensor& a, double z_a, const Sensor& b, double z_b,
                           const std::optional<Vec2>& prior) {
  const bool a_is_bearing = a.kind == SensorKind::kBearing;
  const bool b_is_bearing = b.kind == SensorKind::kBearing;
  // A camera with a rangefinder at the same place is a good polar fix; two
  // sensors of one kind at one place are not.
  if (a_is_bearing == b_is_bearing && a.position == b.position) {
    return {Status::kCoincidentSensors, std::nullopt};
  }
  if (a_is_bearing && b_is_bearing) return CrossBearings(a, z_a, b, z_b);
  if (!a_is_bearing && !b_is_bearing) return CrossRanges(a, z_a, b, z_b, prior);
  if (a_is_bearing) return CrossBearingAndRange(a, z_a, b, z_b, prior);
  return CrossBearingAndRange(b, z_b, a, z_a, prior);
}

// Whitened residuals for Ceres' automatic differentiation. A residual is
// undefined at its sensor; returning false there makes Ceres reject the
// point instead of meeting a NaN derivative.

// The signed angle from the measured direction (cos, sin) to the predicted
// one, over sigma: atan2 of their cross and dot products is the difference
// of the two bearings already wrapped to [-pi, pi] (the two ends are one
// direction and one squared residual), with no jump near +-pi of the
// bearings themselves.
struct BearingResidual {
  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    using std::atan2;
    const T dx = x[0] - sensor_x;
    const T dy = x[1] - sensor_y;
    if (dx == 0.0 && dy == 0.0) return false;
    const T cross = cos_bearing * dy - sin_bearing * dx;
    const T dot = cos_bearing * dx + sin_bearing * dy;
    residual[0] = atan2(cross, dot) * inverse_sigma;
    return true;
  }
  double sensor_x, sensor_y, cos_bearing, sin_bearing, inverse_sigma;
};

// (|x - s| - range) / sigma.
struct RangeResidual {
  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    using std::sqrt;
    const T dx = x[0] - sensor_x;
    const T dy = x[1] - sensor_y;
    const T squared = dx * dx + dy * dy;
    if (squared == 0.0) return false;
    residual[0] = (sqrt(squared) - range) * inverse_sigma;
    return true;
  }
  double sensor_x, sensor_y, range, inverse_sigma;
};

// L^-1 (x - mean) with P0 = L L^T: its J^T J is P0^-1, the prior information.
struct PriorResidual {
  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    const T dx = x[0] - mean_x;
    const T dy = x[1] - mean_y;
    residual[0] = w00 * dx;
    residual[1] = w10 * dx + w11 * dy;
    return true;
  }
  double mean_x, mean_y, w00, w10, w11;
};

ceres::CostFunction* MeasurementCost(const Sensor& sensor, double value) {
  const double inverse_sigma = 1.0 / sensor.sigma;
  if (sensor.kind == SensorKind::kBearing) {
    return new ceres::AutoDiffCostFunction<BearingResidual, 1, 2>(new BearingResidual{
        sensor.position.x(), sensor.position.y(), std::cos(value), std::sin(value), inverse_sigma});
  }
  return new ceres::AutoDiffCostFunction<RangeResidual, 1, 2>(
      new RangeResidual{sensor.position.x(), sensor.position.y(), value, inverse_sigma});
}

ceres::CostFunction* PriorCost(const Vec2& mean, const Mat2& covariance) {
  const Mat2 symmetric = 0.5 * (covariance + covariance.transpose());
  const Mat2 whitening = Eigen::LLT<Mat2>(symmetric).matrixL().solve(Mat2::Identity());
  return new ceres::AutoDiffCostFunction<PriorResidual, 2, 2>(
      new PriorResidual{mean.x(), mean.y(), whitening(0, 0), whitening(1, 0), whitening(1, 1)});
}

// The second step: Ceres from `start`, then J^T J at the solution.
struct Refinement {
  bool usable = false;
  Vec2 position;
  Mat2 information;
  TriangulationSolverSummary summary;
};

Refinement Refine(const Sensor& a, double z_a, const Sensor& b, double z_b,
                  const TriangulationOptions& options, const Vec2& start) {
  double x[2] = {start.x(), start.y()};
  ceres::Problem problem;  // owns the cost functions
  problem.AddResidualBlock(MeasurementCost(a, z_a), nullptr, x);
  problem.AddResidualBlock(MeasurementCost(b, z_b), nullptr, x);
  if (options.prior_covariance) {
    problem.AddResidualBlock(PriorCost(*options.prior_position, *options.prior_covariance), nullptr,
                             x);
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_num_iterations;
  // Tighter than Ceres' defaults (1e-6 on the cost): with two unknowns the
  // extra iterations cost microseconds, and the estimate is then a minimum
  // to rounding, not to a millionth of the cost.
  solver_options.function_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  Refinement refinement;
  refinement.summary.num_iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  refinement.summary.initial_cost = summary.initial_cost;
  refinement.summary.final_cost = summary.final_cost;
  refinement.summary.converged = summary.termination_type == ceres::CONVERGENCE;
  refinement.position = Vec2(x[0], x[1]);
  if (!summary.IsSolutionUsable() || !refinement.position.allFinite()) return refinement;

  // J^T J, one rank-1 term per row of the whitened Jacobian.
  double cost = 0.0;
  ceres::CRSMatrix jacobian;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, &jacobian)) {
    return refinement;
  }
  refinement.information.setZero();
  for (int row = 0; row < jacobian.num_rows; ++row) {
    Vec2 h = Vec2::Zero();
    for (int k = jacobian.rows[row]; k < jacobian.rows[row + 1]; ++k) {
      h[jacobian.cols[k]] = jacobian.values[k];
    }
    refinement.information += h * h.transpose();
  }
  refinement.usable = refinement.information.allFinite();
  return refinement;
}

// information^-1, or nullopt when the smallest eigenvalue of the information
// is below min_reciprocal_condition times the largest. The eigenvalues of a
// symmetric 2x2 matrix are mean +- radius; the smallest is taken as
// det / largest, which does not cancel.
std::optional<Mat2> CovarianceOf(const Mat2& information, double min_reciprocal_condition) {
  const double mean = 0.5 * information.trace();
  const double radius =
      std::hypot(0.5 * (information(0, 0) - information(1, 1)), information(0, 1));
  const double largest = mean + radius;
  if (!(largest > 0)) return std::nullopt;
  const double smallest = information.determinant() / largest;
  if (!(smallest >= min_reciprocal_condition * largest)) return std::nullopt;
  return PosteriorCovariance(std::nullopt, information);
}

}  // namespace

const char* TriangulationStatusName(TriangulationStatus status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kInvalidMeasurement:
      return "invalid measurement";
    case Status::kCoincidentSensors:
      return "coincident sensors";
    case Status::kParallelBearings:
      return "parallel bearings";
    case Status::kNoIntersection:
      return "no intersection";
    case Status::kAmbiguous:
      return "ambiguous";
    case Status::kSingularInformation:
      return "singular information";
    case Status::kSolverFailed:
      return "solver failed";
  }
  return "unknown";
}

bool TriangulationOptions::IsValid(std::string* why) const {
  if (prior_position && !prior_position->allFinite()) {
    return Fail(why, "prior_position: must be finite");
  }
  if (prior_covariance) {
    const Mat2& p = *prior_covariance;
    if (!prior_position) return Fail(why, "prior_covariance: needs prior_position");
    if (!p.allFinite()) return Fail(why, "prior_covariance: must be finite");
    if (std::abs(p(0, 1) - p(1, 0)) > 1e-9 * p.cwiseAbs().maxCoeff()) {
      return Fail(why, "prior_covariance: must be symmetric");
    }
    // Sylvester's criterion for a 2x2 matrix.
    if (!(p(0, 0) > 0 && p.determinant() > 0)) {
      return Fail(why, "prior_covariance: must be positive definite");
    }
  }
  if (max_num_iterations <= 0) return Fail(why, "max_num_iterations: must be > 0");
  if (!(min_reciprocal_condition > 0 && min_reciprocal_condition < 1)) {
    return Fail(why, "min_reciprocal_condition: must be in (0, 1)");
  }
  return true;
}

std::string TriangulationResult::BriefReport() const {
  std::ostringstream out;
  out << TriangulationStatusName(status) << ": position (" << position.x() << ", " << position.y()
      << ") m, sqrt(det P) = " << std::sqrt(covariance.determinant()) << " m^2";
  if (solver) {
    out << "; Ceres: " << solver->num_iterations << " iterations, cost " << solver->initial_cost
        << " -> " << solver->final_cost << (solver->converged ? ", converged" : ", not converged");
  }
  return out.str();
}

TriangulationResult Triangulate(const Sensor& a, double measurement_a, const Sensor& b,
                                double measurement_b, const TriangulationOptions& options) {
  std::string why;
  FOA_CHECK(a.IsValid(&why)) << "sensor a: " << why;
  FOA_CHECK(b.IsValid(&why)) << "sensor b: " << why;
  FOA_CHECK(options.IsValid(&why)) << "triangulation options: " << why;

  TriangulationResult result;  // covariance +inf until a fix is ok
  result.position = options.prior_position.value_or(0.5 * (a.position + b.position));
  if (!IsValidMeasurement(a, measurement_a) || !IsValidMeasurement(b, measurement_b)) {
    result.status = Status::kInvalidMeasurement;
    return result;
  }
  const Crossing crossing =
      CrossMeasurements(a, measurement_a, b, measurement_b, options.prior_position);
  // A prior term makes the problem well posed from the prior position even
  // when the pair has no crossing.
  const bool has_prior_term = options.prior_covariance.has_value();
  if (!crossing.point && !has_prior_term) {
    result.status = crossing.status;
    return result;
  }
  const Vec2 start = crossing.point.value_or(result.position);
  if (start == a.position || start == b.position) {
    // A residual is undefined at its sensor (a crossing never lies on one;
    // a prior position may). Ceres would fail there, and log it.
    result.status = Status::kSolverFailed;
    return result;
  }
  const Refinement refinement = Refine(a, measurement_a, b, measurement_b, options, start);
  result.solver = refinement.summary;
  if (!refinement.usable) {
    result.status = Status::kSolverFailed;
    result.position = start;
    return result;
  }
  result.position = refinement.position;
  result.status = has_prior_term ? Status::kOk : crossing.status;
  if (result.status == Status::kOk) {
    const std::optional<Mat2> covariance =
        CovarianceOf(refinement.information, options.min_reciprocal_condition);
    if (covariance) {
      result.covariance = *covariance;
    } else {
      result.status = Status::kSingularInformation;
    }
  }
  return result;
}

}  // namespace foa::filters
