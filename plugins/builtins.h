// The built-in metrics and assigners, registered by name.
//
//   foa::MetricRegistry metrics;
//   foa::AssignerRegistry assigners;
//   foa::plugins::RegisterBuiltins(metrics, assigners);
//
// Adding an algorithm: one folder under plugins/ and one line here.
#pragma once

#include "foa/registry.h"

namespace foa::plugins {

void RegisterBuiltinMetrics(MetricRegistry& registry);
void RegisterBuiltinAssigners(AssignerRegistry& registry);

inline void RegisterBuiltins(MetricRegistry& metrics, AssignerRegistry& assigners) {
  RegisterBuiltinMetrics(metrics);
  RegisterBuiltinAssigners(assigners);
}

}  // namespace foa::plugins
