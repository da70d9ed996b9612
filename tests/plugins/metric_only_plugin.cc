// A runtime plugin of metrics alone, for the loader's tests: its
// registration function takes only the metric registry. It adds
// "inverse-baseline", 1 / |a - b| in m^-1.
#include <memory>

#include "foa/error_metric.h"
#include "foa/measurement_information.h"
#include "foa/plugin_api.h"

namespace {

class InverseBaselineMetric : public foa::PairErrorMetric {
 public:
  double PairError(const foa::Sensor& a, const foa::Sensor& b,
                   const foa::TargetBelief& /*belief*/) const override {
    return foa::FiniteOrInfinite(1.0 / (a.position - b.position).norm());
  }
};

void RegisterMetrics(foa::MetricRegistry& metrics) {
  metrics.Register("inverse-baseline", "1 / baseline, m^-1 (test plugin)",
                   [] { return std::make_unique<InverseBaselineMetric>(); });
}

}  // namespace

FOA_DECLARE_PLUGIN(RegisterMetrics)
