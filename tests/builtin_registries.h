// The built-in metrics and assigners, registered once for a test binary:
//
//   for (const std::string& name : test_support::Builtins().assigners.names()) { ... }
#pragma once

#include "builtins.h"
#include "foa/registry.h"

namespace foa::test_support {

struct BuiltinRegistries {
  BuiltinRegistries() { plugins::RegisterBuiltins(metrics, assigners); }
  MetricRegistry metrics;
  AssignerRegistry assigners;
};

inline const BuiltinRegistries& Builtins() {
  static const BuiltinRegistries registries;
  return registries;
}

}  // namespace foa::test_support
