// The example runtime plugin, libfoa_example_plugin.so: the metric
// "long-range-penalty" and the assigner "first-fit", for any foa command
// that takes a metric or an assigner (docs/plugins.md walks through it):
//
//   build/bin/foa solve scenarios/solve_example.json --assigner first-fit
//       --metric long-range-penalty --plugin build/lib/libfoa_example_plugin.so
//
// The registration function is an ordinary function over the host's
// registries; FOA_DECLARE_PLUGIN exports it, with the ABI version check, as
// the entry point the loader looks for.
#include <memory>

#include "example_plugin/first_fit_assigner.h"
#include "example_plugin/long_range_penalty_metric.h"
#include "foa/logger.h"
#include "foa/plugin_api.h"

namespace foa::plugins {
namespace {

void RegisterExamplePlugin(MetricRegistry& metrics, AssignerRegistry& assigners) {
  metrics.Register("long-range-penalty",
                   "sqrt det P x (1 + mean range / 10 m): the posterior spread, prior fused, "
                   "penalised at long range, m^2 (example plugin)",
                   [] { return std::make_unique<LongRangePenaltyMetric>(); });
  assigners.Register("first-fit", "candidates in id order, each kept if it fits (example plugin)",
                     [] { return std::make_unique<FirstFitAssigner>(); });
  logger()->debug("example plugin: registered metric long-range-penalty, assigner first-fit");
}

}  // namespace
}  // namespace foa::plugins

FOA_DECLARE_PLUGIN(foa::plugins::RegisterExamplePlugin)
