#include "foa/error_metric.h"

#include "foa/check.h"

namespace foa {

void PairErrorMetric::EvaluatePairs(const Scene& scene, const TargetBelief& belief,
                                    std::span<const int> sensors, std::span<double> errors) const {
  FOA_DCHECK(static_cast<long long>(errors.size()) == NumPairs(sensors.size()));
  std::size_t next = 0;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    for (std::size_t j = i + 1; j < sensors.size(); ++j) {
      errors[next++] = PairError(scene.sensors[sensors[i]], scene.sensors[sensors[j]], belief);
    }
  }
}

void ErrorMetric::EvaluateBatch(const Scene& scene, const PairBatch& batch) const {
  for (int t = 0; t < batch.size(); ++t) {
    EvaluatePairs(scene, batch.belief(t), batch.sensors_of(t), batch.errors_of(t));
  }
}

double PairError(const ErrorMetric& metric, const Scene& scene, const TargetBelief& belief, int a,
                 int b) {
  FOA_CHECK(a != b) << "a pair needs two sensors";
  const int sensors[2] = {std::min(a, b), std::max(a, b)};
  double error = 0.0;
  metric.EvaluatePairs(scene, belief, sensors, std::span<double>(&error, 1));
  return error;
}

}  // namespace foa
