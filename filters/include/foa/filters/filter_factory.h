// MakeFilter: a per-target filter from a small options struct — the short
// way to the Kalman filter, EKF, UKF or particle filter of kalman_filter.h,
// extended_kalman_filter.h, unscented_kalman_filter.h and particle_filter.h
// over either motion model.
//
//   foa::filters::FilterOptions options;
//   options.type = foa::filters::FilterType::kParticle;
//   options.motion = foa::filters::MotionType::kConstantVelocity;
//   std::unique_ptr<foa::filters::Filter> filter = foa::filters::MakeFilter(options, prior);
//
// The initial belief gives the position mean and covariance; a constant-
// velocity state starts at velocity 0 with standard deviation
// initial_speed_sigma per axis, uncorrelated with the position.
//
// Warnings:
//  1. MakeFilter checks the options and that the initial belief is valid and
//     has a covariance (FOA_CHECK); call FilterOptions::IsValid() first on
//     options that come from a user.
#pragma once

#include <memory>
#include <string>

#include "foa/filters/filter.h"
#include "foa/filters/particle_filter.h"
#include "foa/target_belief.h"

namespace foa::filters {

enum class FilterType { kKalman, kExtendedKalman, kUnscentedKalman, kParticle };
enum class MotionType { kRandomWalk, kConstantVelocity };

// "kalman", "ekf", "ukf" or "particle"; "random-walk" or "constant-velocity".
const char* FilterTypeName(FilterType type);
const char* MotionTypeName(MotionType motion);

struct FilterOptions {
  FilterType type = FilterType::kExtendedKalman;
  MotionType motion = MotionType::kRandomWalk;
  // The random walk's diffusion, m^2/s, or the constant-velocity model's
  // acceleration spectral density, m^2/s^3; finite, >= 0.
  double process_noise = 1.0;
  // Constant velocity only: the initial velocity's standard deviation per
  // axis, m/s; finite, > 0.
  double initial_speed_sigma = 1.0;
  // Particle filter only.
  ParticleFilterOptions particle;

  bool IsValid(std::string* why) const;
};

std::unique_ptr<Filter> MakeFilter(const FilterOptions& options, const TargetBelief& initial);

}  // namespace foa::filters
