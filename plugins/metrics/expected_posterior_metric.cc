#include "foa/plugins/metrics/expected_posterior_metric.h"

#include "foa/check.h"
#include "foa/posterior_covariance_metric.h"

namespace foa::plugins {

std::unique_ptr<ErrorMetric> MakeExpectedPosteriorMetric(CovarianceFunctional functional) {
  switch (functional) {
    case CovarianceFunctional::kDeterminant:
      return MakePosteriorDeterminantMetric();
    case CovarianceFunctional::kTrace:
      return MakePosteriorTraceMetric();
    case CovarianceFunctional::kMaxEigenvalue:
      return std::make_unique<PosteriorCovarianceMetric<MaxEigenvalue>>();
  }
  FOA_CHECK(false) << "unknown CovarianceFunctional " << static_cast<int>(functional);
  return nullptr;
}

}  // namespace foa::plugins
