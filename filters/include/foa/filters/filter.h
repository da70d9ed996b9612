// Filter: a per-target recursive estimator — the one interface of the Kalman
// filter, the EKF, the UKF and the particle filter.
//
// Each time step a tracker calls Predict(dt) to move the belief forward —
// with a control input when it knows one, such as a robot's odometry — then
// Update() with the measurements of the sensors assigned to the target (an
// empty set when none was), and hands belief() to the error metrics, which
// pick the next assignment (paper, Conclusions: the pair estimates "serve as
// inputs to traditional Bayesian filters").
//
//   foa::filters::FilterOptions options;                 // filter_factory.h
//   options.type = foa::filters::FilterType::kParticle;
//   std::unique_ptr<foa::filters::Filter> filter = foa::filters::MakeFilter(options, prior);
//   filter->Predict(1.0);
//   filter->Predict(1.0, {.value = odometry, .covariance = 0.04 * foa::Mat2::Identity()});
//   foa::filters::UpdateReport report = filter->Update(measurements);
//   foa::TargetBelief belief = filter->belief();
//
// Warnings:
//  1. A measurement that is unusable (measurement.h), or that this filter
//     cannot fuse (a Kalman filter takes position fixes only; an EKF cannot
//     linearise a bearing at the sensor itself), is rejected with a warning
//     through foa::logger() and counted in the report; the others are fused.
//     When every measurement is rejected the filter is left unchanged.
//  2. A filter with no measurements keeps predicting: its covariance grows
//     and stays finite.
//  3. Thread safety: a filter is not thread-safe; use one per target.
//  4. A control input's value and covariance are in the motion model's
//     units: a displacement (m) for the random walk, an acceleration (m/s^2)
//     for constant velocity (motion_model.h). An invalid one is a broken
//     invariant (FOA_CHECK), as a negative dt is.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "foa/filters/measurement.h"
#include "foa/target_belief.h"

namespace foa::filters {

// What one Update() did.
struct UpdateReport {
  int num_fused = 0;     // measurements fused
  int num_rejected = 0;  // measurements rejected with a warning (see warning 1)

  // Particle filter only. The effective sample size (sum w)^2 / sum w^2 after
  // weighting, before any resampling (N when a collapse left the re-spread
  // cloud equally weighted); nullopt when nothing was fused.
  std::optional<double> effective_sample_size;
  bool resampled = false;
  // Every particle had zero likelihood (or a NaN): the particles were
  // re-spread around the last estimate, then weighted again.
  bool weight_collapse = false;

  // One line, e.g. "fused 2, rejected 0, ESS 512.3, resampled".
  std::string BriefReport() const;
};

// A known input to one prediction, u ~ N(value, covariance): the filter
// moves the state by G u and widens it by G U G^T, G the motion model's
// input gain (motion_model.h) — u's noise enters as the motion's own does.
// The default, u = 0 and U = 0, is no input.
struct ControlInput {
  Vec2 value = Vec2::Zero();       // u: m (random walk) or m/s^2 (constant velocity)
  Mat2 covariance = Mat2::Zero();  // U: finite, exactly symmetric, PSD

  // False, with the field in *why (when not null), for a non-finite value
  // or a covariance that is not finite symmetric PSD.
  bool IsValid(std::string* why) const;
};

class Filter {
 public:
  virtual ~Filter() = default;

  // Moves the belief dt >= 0 seconds forward under the motion model, with
  // no control input.
  void Predict(double dt) { Predict(dt, ControlInput{}); }
  // The same with a control input:
  //   x <- F x + G u,   P <- F P F^T + Q + G U G^T.
  // (A filter overrides this one, with `using Filter::Predict;` so that
  // Predict(dt) stays callable on it.)
  virtual void Predict(double dt, const ControlInput& control) = 0;

  // Fuses the measurements taken at the current time (see warning 1).
  virtual UpdateReport Update(std::span<const Measurement> measurements) = 0;

  // The current belief about the target's position: mean and covariance;
  // a particle filter also fills the weighted particles.
  virtual TargetBelief belief() const = 0;

  // belief() written into `out`, reusing its storage: a particle filter
  // whose particle count is unchanged allocates nothing, so a loop that
  // keeps its beliefs does not ask the allocator for the particles of every
  // target at every step.
  virtual void WriteBelief(TargetBelief& out) const { out = belief(); }

  // belief().mean without building the belief (a particle filter's
  // belief() copies its particles): the position estimate, m.
  virtual Vec2 PositionMean() const = 0;
};

}  // namespace foa::filters
