// Small builders shared by the metric tests: sensors with a given noise, a
// belief at a point, and the error of one pair in a scene of just that pair.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "foa/error_metric.h"

namespace foa::metric_testing {

inline Sensor Bearing(const Vec2& position, double sigma = Sensor::kDefaultBearingSigma) {
  Sensor sensor = Sensor::Bearing(position);
  sensor.sigma = sigma;
  return sensor;
}

inline Sensor Range(const Vec2& position, double sigma = Sensor::kDefaultRangeSigma) {
  Sensor sensor = Sensor::Range(position);
  sensor.sigma = sigma;
  return sensor;
}

inline TargetBelief At(const Vec2& mean, std::optional<Mat2> covariance = std::nullopt) {
  TargetBelief belief;
  belief.mean = mean;
  belief.covariance = covariance;
  return belief;
}

// The error of the pair (a, b) through the low-level interface, in a scene
// of just those two sensors.
inline double Rate(const ErrorMetric& metric, const Sensor& a, const Sensor& b,
                   const TargetBelief& belief) {
  Scene scene;
  scene.sensors = {a, b};
  return foa::PairError(metric, scene, belief, 0, 1);
}

// A metric factory with a readable name, for value-parameterised suites.
struct NamedMetric {
  std::string name;
  std::function<std::unique_ptr<ErrorMetric>()> make;
};

inline void ExpectInfinite(double error) {
  EXPECT_TRUE(std::isinf(error) && error > 0) << error;
}

}  // namespace foa::metric_testing
