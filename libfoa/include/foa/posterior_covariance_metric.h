// PosteriorCovarianceMetric: an ErrorMetric made from a functional of the
// posterior covariance — the convenient adapter of the metric interface, as
// Ceres' AutoDiffCostFunction is of CostFunction.
//
// For a target and a pair of sensors (a, b) the posterior covariance is
//
//   P = (J0 + I_a + I_b)^-1,
//
// where J0 is the prior information (the inverse of the belief's covariance;
// zero when the belief has none) and I_s the information of one measurement
// by sensor s (measurement_information.h). The error is functional(P): the
// paper's Appendix A rates a pair by det P; the trace (mean squared error)
// or the largest eigenvalue (worst axis) are other common choices. Bearing,
// range and mixed pairs are all handled.
//
// Write the functional, wrap it, register it:
//
//   struct LargestEigenvalue {
//     double operator()(const foa::Mat2& P) const {
//       return Eigen::SelfAdjointEigenSolver<foa::Mat2>(P).eigenvalues().maxCoeff();
//     }
//   };
//   metrics.Register("posterior-max-eigenvalue", "largest eigenvalue of P, m^2", [] {
//     return std::make_unique<foa::PosteriorCovarianceMetric<LargestEigenvalue>>();
//   });
//
// A lambda works too: `foa::PosteriorCovarianceMetric metric([](const foa::Mat2& P) {
// return P.trace(); });`.
//
// Cost: EvaluatePairs over m sensors computes each I_s once, O(m), then
// every pair in O(1) with a closed-form 2x2 inverse: O(m^2) in all, no
// allocation per pair.
//
// Warnings:
//  1. The functional maps a symmetric positive semi-definite 2x2 matrix to a
//     value >= 0 (finite or +inf), never NaN, and is const and thread-safe:
//     it is called from several threads at once. A value that can be
//     negative (log det) must be shifted (log(1 + det)) or replaced.
//  2. +inf, without calling the functional, when the posterior is unbounded
//     or undefined: the target at one of the sensors, or no prior and
//     det(I_a + I_b) <= 0 (parallel lines of sight: a target on the line
//     through two cameras or two range sensors), or non-finite arithmetic.
//  3. A singular prior covariance is legal and handled exactly, with no
//     pseudo-inverse: P is computed as (Id + P0 (I_a + I_b))^-1 P0, so a
//     direction of zero prior variance carries infinite information and
//     keeps zero posterior variance (P may then be singular, and det P = 0).
//  4. Occluders and fields of view are not consulted: visibility is the
//     ValidTrackBuilder's job, before any pair is rated.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/measurement_information.h"

namespace foa {

template <typename Functional>
class PosteriorCovarianceMetric : public ErrorMetric {
 public:
  PosteriorCovarianceMetric() = default;
  explicit PosteriorCovarianceMetric(Functional functional) : functional_(std::move(functional)) {}

  void EvaluatePairs(const Scene& scene, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const override {
    FOA_DCHECK(static_cast<long long>(errors.size()) == NumPairs(sensors.size()));
    // Build once: the information of every sensor about this target.
    std::vector<SensorInformation> per_sensor(sensors.size());
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const std::optional<Mat2> information =
          MeasurementInformation(scene.sensors[sensors[i]], belief.mean);
      per_sensor[i] = {information.value_or(Mat2::Zero()), information.has_value()};
    }
    // Query many: each pair in O(1).
    std::size_t next = 0;
    for (std::size_t i = 0; i < per_sensor.size(); ++i) {
      for (std::size_t j = i + 1; j < per_sensor.size(); ++j) {
        errors[next++] = RatePair(belief, per_sensor[i], per_sensor[j]);
      }
    }
  }

  const Functional& functional() const { return functional_; }

 private:
  struct SensorInformation {
    Mat2 information;
    bool defined;  // false: the target is at the sensor
  };

  double RatePair(const TargetBelief& belief, const SensorInformation& a,
                  const SensorInformation& b) const {
    if (!a.defined || !b.defined) return kInfiniteError;
    const std::optional<Mat2> posterior =
        PosteriorCovariance(belief.covariance, a.information + b.information);
    if (!posterior) return kInfiniteError;
    const double error = functional_(*posterior);
    FOA_DCHECK(error >= 0) << "the functional rated a posterior covariance at " << error
                           << "; it must return a value >= 0 or +inf";
    return error;
  }

  Functional functional_{};
};

}  // namespace foa
