#include "example_plugin/long_range_penalty_metric.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "foa/check.h"
#include "foa/measurement_information.h"

namespace foa::plugins {

LongRangePenaltyMetric::LongRangePenaltyMetric(double scale) : scale_(scale) {
  FOA_CHECK(std::isfinite(scale) && scale > 0) << "the penalty scale must be > 0 m, got " << scale;
}

double LongRangePenaltyMetric::PairError(const Sensor& a, const Sensor& b,
                                         const TargetBelief& belief) const {
  const std::optional<Mat2> information_a = MeasurementInformation(a, belief.mean);
  const std::optional<Mat2> information_b = MeasurementInformation(b, belief.mean);
  if (!information_a || !information_b) return kInfiniteError;  // the target at a sensor
  // I_a + I_b and r_a + r_b are sums of two terms, so swapping a and b
  // gives bitwise the same error.
  const std::optional<Mat2> posterior =
      PosteriorCovariance(belief.covariance, *information_a + *information_b);
  if (!posterior) return kInfiniteError;
  // P is PSD; rounding may leave a singular P's determinant a hair below 0.
  const double spread = std::sqrt(std::max(0.0, posterior->determinant()));
  const double mean_range =
      0.5 * ((a.position - belief.mean).norm() + (b.position - belief.mean).norm());
  return FiniteOrInfinite(spread * (1.0 + mean_range / scale_));
}

}  // namespace foa::plugins
