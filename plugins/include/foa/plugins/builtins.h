// The built-in metrics and assigners, registered by name: into registries
// of your own (to add plugins beside them), or once, on first use, into the
// shared pair Builtins() returns (for code that needs nothing else).
//
//   foa::MetricRegistry metrics;
//   foa::AssignerRegistry assigners;
//   foa::plugins::RegisterBuiltins(metrics, assigners);
//   metrics.Register("mine", ...);
//
//   const foa::plugins::BuiltinRegistries& builtins = foa::plugins::Builtins();
//   std::unique_ptr<foa::Assigner> exact = builtins.assigners.Create("exact");
//
// Adding an algorithm: one folder under plugins/ and one line in
// builtins.cc.
//
// Warnings:
//  1. Builtins() is filled once, thread-safely, and never changes: it is
//     const, so it takes no plugins. A program that loads plugins fills its
//     own registries with RegisterBuiltins() and hands those on (the demo's
//     and the experiments' options take them).
#pragma once

#include "foa/registry.h"

namespace foa::plugins {

void RegisterBuiltinMetrics(MetricRegistry& registry);
void RegisterBuiltinAssigners(AssignerRegistry& registry);

inline void RegisterBuiltins(MetricRegistry& metrics, AssignerRegistry& assigners) {
  RegisterBuiltinMetrics(metrics);
  RegisterBuiltinAssigners(assigners);
}

struct BuiltinRegistries {
  MetricRegistry metrics;
  AssignerRegistry assigners;
};

// The built-ins, registered on the first call (warning 1).
const BuiltinRegistries& Builtins();

}  // namespace foa::plugins
