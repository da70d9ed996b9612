// TargetBelief: what the trackers currently believe about one target — the
// input every error metric reads.
//
// The mean is the position estimate. The covariance is optional: a target
// without one is uninformative (no prior: a metric that fuses a prior treats
// its information as zero). A particle filter also fills the weighted
// particle set, one column of `particles` per particle with its weight in
// `weights` (weights sum to 1).
//
//   foa::TargetBelief belief;
//   belief.mean = {3, 4};
//   belief.covariance = foa::Mat2::Identity() * 0.25;   // 0.5 m std. dev.
//
// Warnings:
//  1. The covariance, when present, must be symmetric positive semi-definite;
//     IsValid() checks it.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "foa/geometry.h"

namespace foa {

struct TargetBelief {
  Vec2 mean = Vec2::Zero();
  std::optional<Mat2> covariance;  // position covariance, m^2
  Eigen::Matrix2Xd particles;      // 2 x P particle positions, m (may be empty)
  Eigen::VectorXd weights;         // P weights summing to 1

  bool has_particles() const { return particles.cols() > 0; }

  // Finite mean; covariance symmetric PSD; particles and weights of equal
  // count, finite, weights non-negative. Otherwise why in *why.
  bool IsValid(std::string* why) const;
};

}  // namespace foa
