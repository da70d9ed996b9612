#include "builtins.h"

#include <memory>

#include "exact/exact_assigner.h"
#include "greedy/greedy_assigner.h"
#include "metrics/bearing_gdop_metric.h"
#include "metrics/posterior_metrics.h"
#include "metrics/range_gdop_metric.h"
#include "metrics/stereo_metric.h"
#include "two_local/two_local_assigner.h"

namespace foa::plugins {

void RegisterBuiltinMetrics(MetricRegistry& registry) {
  registry.Register("stereo-z-over-b",
                    "Z / b: depth over baseline, bearing pairs (paper 3.2)",
                    [] { return std::make_unique<StereoMetric>(1); });
  registry.Register("stereo-z2-over-b",
                    "Z^2 / b: squared depth over baseline, bearing pairs (paper A.1)",
                    [] { return std::make_unique<StereoMetric>(2); });
  registry.Register("range-gdop", "1 / sin(angle a-k-b), range pairs (paper 3.3, A.2)",
                    [] { return std::make_unique<RangeGdopMetric>(); });
  registry.Register("bearing-gdop",
                    "sqrt det P from two bearings = s_a s_b r_a r_b / |sin angle|, m^2",
                    [] { return std::make_unique<BearingGdopMetric>(); });
  registry.Register("posterior-det",
                    "det of the posterior covariance, prior fused with both measurements, m^4 "
                    "(paper A)",
                    [] { return MakePosteriorDeterminantMetric(); });
  registry.Register("posterior-trace",
                    "trace of the posterior covariance, prior fused with both measurements, m^2",
                    [] { return MakePosteriorTraceMetric(); });
}

void RegisterBuiltinAssigners(AssignerRegistry& registry) {
  registry.Register("greedy", "Table 3: maximal packing in ascending error order",
                    [] { return std::make_unique<GreedyAssigner>(); });
  registry.Register("2-local", "Table 4: 1-out-2-in local search from greedy",
                    [] { return std::make_unique<TwoLocalAssigner>(); });
  registry.Register("exact", "integer program through CBC: the proven optimum",
                    [] { return std::make_unique<ExactAssigner>(); });
}

}  // namespace foa::plugins
