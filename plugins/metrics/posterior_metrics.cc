#include "foa/plugins/metrics/posterior_metrics.h"

#include "foa/posterior_covariance_metric.h"

namespace foa::plugins {

std::unique_ptr<ErrorMetric> MakePosteriorDeterminantMetric() {
  return std::make_unique<PosteriorCovarianceMetric<Determinant>>();
}

std::unique_ptr<ErrorMetric> MakePosteriorTraceMetric() {
  return std::make_unique<PosteriorCovarianceMetric<Trace>>();
}

}  // namespace foa::plugins
