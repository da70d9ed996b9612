// ParticleExpectedMetric — "particle-expected": the expected-posterior
// metric with each sensor's Fisher information averaged over the belief's
// weighted particles instead of taken at its mean. This is the particle-set
// numerical error metric of the paper's section 3.5.1 (its reference [17],
// Spletzer and Taylor), the metric of the arbitrary-placement experiments,
// whose targets are tracked by particle filters.
//
// For a target with particles x_p and weights w_p, and each sensor s seeing
// it, the expected information of one measurement is
//
//   I_s = sum_p w_p I_s(x_p) / sum_p w_p,
//
// with I_s(x) the information of measurement_information.h; a pair (a, b)
// then rates functional(P) for P = (P0^-1 + I_a + I_b)^-1, the prior P0 being
// the belief's covariance or, when it has none, the weighted sample
// covariance of the particles (the Gaussian summary of the same belief; a
// particle filter usually reports exactly that as its covariance). When the
// cloud is a sample of a Gaussian prior with covariance P0, P^-1 is the
// pair's Bayesian (van Trees) information and P a lower bound on the mean
// squared error of any estimator; for other clouds it is a summary, not a
// bound.
//
// Where this differs from the metric at the mean: a belief that is wide
// compared with its distance to a sensor, or curved (a banana-shaped cloud
// along an arc around a range sensor), sees that sensor from many directions.
// A range measurement's information u u^T / sigma^2 has the same trace in
// every direction, so averaging spreads it from the mean's line of sight over
// the directions the cloud subtends: a pair whose lines of sight are parallel
// at the mean (+inf or huge at the mean) gets a finite, smaller error, and a
// pair at right angles at the mean, which needs all of its information on
// two axes, gets a larger one. A bearing's information also weighs each
// particle by 1 / r^2, so near particles count more.
//
// Deliberately not Spletzer and Taylor's literal average of the metric over
// the particles, sum_p w_p functional(P(x_p)): that costs O(particles) per
// pair. Averaging the information costs O(particles) per (sensor, target),
// once, then O(1) per pair, which is what the assigners need.
//
//   std::unique_ptr<foa::ErrorMetric> metric =
//       foa::plugins::MakeParticleExpectedMetric();          // the determinant
//   foa::TargetBelief belief = filter.belief();              // mean, covariance, particles
//   double error = foa::PairError(*metric, scene, belief, 0, 1);   // m^4
//
// The class is a template over the functional, like
// foa::PosteriorCovarianceMetric, so any functional of P can be wrapped:
// `foa::plugins::ParticleExpectedMetric<MyFunctional> metric;`.
//
// Cost: O(m P) for m sensors and P particles, then O(m^2) pairs of O(1). The
// pass over the particles runs on SIMD lanes (plugins/metrics/
// line_of_sight_sums.h), with the same bits on every processor.
//
// Warnings:
//  1. A belief without particles, or whose weights sum to zero, is rated at
//     its mean: the result is then exactly "expected-posterior" with the same
//     functional (the same code).
//  2. A particle at a sensor's position (or so close or so far that its
//     information overflows) has no defined measurement: it is left out of
//     that sensor's average and the remaining weights are renormalised. A
//     sensor with no usable particle gives +inf for all of its pairs; a
//     non-finite prior or posterior gives +inf. Never NaN.
//  3. Without a covariance, a particle cloud on a line is a prior with zero
//     variance across that line, which the posterior keeps: the determinant
//     is then 0. Give the belief a covariance if the cloud may collapse.
//  4. The weights must match the particles in number (checked); they need
//     not sum to 1. Thread-safe: const and stateless.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "foa/check.h"
#include "foa/error_metric.h"
#include "foa/geometry.h"
#include "foa/measurement_information.h"
#include "foa/plugins/metrics/expected_posterior_metric.h"
#include "foa/posterior_covariance_metric.h"

namespace foa::plugins {

// The Fisher information of one measurement by `sensor`, averaged over the
// particles (columns of `particles`) with `weights`: sum_p w_p I(x_p) over
// the particles where the measurement is defined, divided by their total
// weight. nullopt when no particle of positive weight has a defined
// measurement, or the result is not finite. O(particles), one pass over the
// flat array.
std::optional<Mat2> ParticleAveragedInformation(const Sensor& sensor,
                                                const Eigen::Matrix2Xd& particles,
                                                const Eigen::VectorXd& weights);

// The weighted sample covariance sum_p w_p (x_p - m)(x_p - m)^T / sum_p w_p
// around the weighted mean m, symmetric PSD. nullopt when the weights do not
// sum to a positive finite value or the result is not finite.
std::optional<Mat2> ParticleCovariance(const Eigen::Matrix2Xd& particles,
                                       const Eigen::VectorXd& weights);

template <typename Functional>
class ParticleExpectedMetric : public ErrorMetric {
 public:
  ParticleExpectedMetric() = default;
  explicit ParticleExpectedMetric(Functional functional) : at_mean_(std::move(functional)) {}

  void EvaluatePairs(const Scene& scene, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const override {
    FOA_CHECK(belief.particles.cols() == belief.weights.size())
        << belief.particles.cols() << " particles but " << belief.weights.size() << " weights";
    const double total_weight = belief.weights.sum();
    if (!belief.has_particles() || !(total_weight > 0) || !std::isfinite(total_weight)) {
      at_mean_.EvaluatePairs(scene, belief, sensors, errors);
      return;
    }
    FOA_DCHECK(static_cast<long long>(errors.size()) == NumPairs(sensors.size()));
    const std::optional<Mat2> prior = belief.covariance
                                          ? belief.covariance
                                          : ParticleCovariance(belief.particles, belief.weights);
    // Build once: each sensor's information averaged over the particles.
    std::vector<std::optional<Mat2>> per_sensor(sensors.size());
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      per_sensor[i] =
          ParticleAveragedInformation(scene.sensors[sensors[i]], belief.particles, belief.weights);
    }
    // Query many: each pair in O(1).
    std::size_t next = 0;
    for (std::size_t i = 0; i < per_sensor.size(); ++i) {
      for (std::size_t j = i + 1; j < per_sensor.size(); ++j) {
        errors[next++] = RatePair(prior, per_sensor[i], per_sensor[j]);
      }
    }
  }

  const Functional& functional() const { return at_mean_.functional(); }

 private:
  double RatePair(const std::optional<Mat2>& prior, const std::optional<Mat2>& a,
                  const std::optional<Mat2>& b) const {
    if (!prior || !a || !b) return kInfiniteError;
    const std::optional<Mat2> posterior = PosteriorCovariance(prior, *a + *b);
    if (!posterior) return kInfiniteError;
    const double error = functional()(*posterior);
    FOA_DCHECK(error >= 0) << "the functional rated a posterior covariance at " << error
                           << "; it must return a value >= 0 or +inf";
    return error;
  }

  // The fallback for beliefs without particles; it also holds the functional.
  PosteriorCovarianceMetric<Functional> at_mean_;
};

// "particle-expected" (kDeterminant), "particle-expected-trace" (kTrace) and
// "particle-expected-max-eig" (kMaxEigenvalue).
std::unique_ptr<ErrorMetric> MakeParticleExpectedMetric(
    CovarianceFunctional functional = CovarianceFunctional::kDeterminant);

}  // namespace foa::plugins
