// The built-in metrics and assigners, registered once: what the demo and the
// experiments look names up in when the caller gives no registry.
#pragma once

#include "builtins.h"
#include "foa/registry.h"

namespace foa::simulation::internal {

struct BuiltinRegistries {
  BuiltinRegistries() { plugins::RegisterBuiltins(metrics, assigners); }
  MetricRegistry metrics;
  AssignerRegistry assigners;
};

inline const BuiltinRegistries& Builtins() {
  static const BuiltinRegistries registries;
  return registries;
}

}  // namespace foa::simulation::internal
