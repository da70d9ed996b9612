// The runtime plugin ABI: how a shared library adds metrics and assigners to
// a foa program that loads it (`foa solve --plugin libmine.so --metric mine`).
//
// A plugin is a shared library (a CMake MODULE library) that exports one
// extern "C" function, foa_register_plugin. The host (the `foa` command
// line, or any program using foa::plugins::LoadPlugin from
// foa/plugins/loader/plugin_loader.h) opens the library, calls that function once
// with a PluginContext, and the plugin registers its factories into the
// host's registries, as foa::plugins::RegisterBuiltins() does for the
// built-in algorithms. Use a plugin to add a metric or an assigner to the
// `foa` tools without rebuilding foa; to add one to your own program, just
// call MetricRegistry::Register() there (docs/plugins.md, "link time").
//
// Write an ordinary registration function and declare it, once per library:
//
//   #include "foa/plugin_api.h"
//
//   void RegisterMine(foa::MetricRegistry& metrics) {
//     metrics.Register("mine", "what it computes, in m^2",
//                      [] { return std::make_unique<MyMetric>(); });
//   }
//   FOA_DECLARE_PLUGIN(RegisterMine)
//
// The function takes the registries it fills: (MetricRegistry&) for a
// plugin of metrics, (AssignerRegistry&) for one of assigners, or
// (MetricRegistry&, AssignerRegistry&) for both.
//
// The version rule: a plugin reports the kPluginAbiVersion it was compiled
// against, and the host refuses a plugin whose version differs from its own,
// naming both. The function FOA_DECLARE_PLUGIN defines checks the host's
// version first and registers nothing on a mismatch.
//
// Warnings:
//  1. C++ objects cross the boundary (std::string, std::function,
//     std::unique_ptr, Eigen matrices, exceptions, virtual calls): build the
//     plugin with the same compiler, the same C++ standard library and the
//     same foa as the host. The version check enforces the foa part only; a
//     plugin built with another compiler or standard library may crash.
//  2. A plugin is never unloaded: the registries hold factories whose code
//     lives in the library, so it stays mapped for the life of the process.
//  3. Registration may throw (a name registered already, by foa or by another
//     plugin): the loader reports it as an InputError. Whatever the plugin
//     registered before the throw stays registered.
//  4. A plugin that links foa::core statically (the default build) carries
//     its own copy of foa's globals. FOA_DECLARE_PLUGIN points the copy's
//     foa::logger() at the host's logger when the plugin is loaded; a logger
//     the host installs later with SetLogger() does not reach the plugin.
//  5. Not thread-safe: load plugins at start-up, before the registries are
//     used from other threads.
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <type_traits>

#include "foa/logger.h"
#include "foa/registry.h"

// Marks the entry point as exported even when the plugin is compiled with
// hidden visibility (recommended: it keeps the plugin's copy of foa private).
#if defined(__GNUC__) || defined(__clang__)
#define FOA_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define FOA_PLUGIN_EXPORT
#endif

namespace foa {

// The plugin ABI version this header describes. It changes whenever
// anything a plugin's code depends on changes: the ErrorMetric and Assigner
// interfaces and the types they take or return (Scene, TargetBelief,
// CandidateSet, AssignmentProblem, AssignmentResult, ...), Registry, and
// PluginContext below. Version 3: AssignerStats' algorithm-specific
// members became named figures (AssignerFigures). Version 4: ErrorMetric
// gained the virtual EvaluateBatch (a new slot in every metric's vtable).
inline constexpr int kPluginAbiVersion = 4;

// What the host hands the plugin. Only `abi_version` is frozen, as the first
// member in every version, so that any plugin can read it safely; the other
// members may change from one version to the next.
struct PluginContext {
  // The host's kPluginAbiVersion.
  int abi_version = kPluginAbiVersion;
  // The host's registries; the plugin adds its factories to them.
  MetricRegistry* metrics = nullptr;
  AssignerRegistry* assigners = nullptr;
  // The host's foa::logger(), for the plugin's copy of foa (warning 4).
  std::shared_ptr<spdlog::logger> logger;
};

// The name of the exported entry point, for dlsym().
inline constexpr char kPluginEntryPoint[] = "foa_register_plugin";

}  // namespace foa

// The entry point every plugin exports (FOA_DECLARE_PLUGIN defines it). It
// returns the plugin's kPluginAbiVersion, and registers only when
// context->abi_version equals it. Its name and this signature are frozen for
// every version.
extern "C" FOA_PLUGIN_EXPORT int foa_register_plugin(const foa::PluginContext* context);

namespace foa {

using PluginEntryPoint = decltype(&foa_register_plugin);

namespace internal {

// The body of the entry point FOA_DECLARE_PLUGIN defines: hands
// `register_function` the registries it takes.
template <typename RegisterFunction>
int RegisterPlugin(const PluginContext* context, RegisterFunction register_function) {
  constexpr bool kTakesBoth =
      std::is_invocable_v<RegisterFunction, MetricRegistry&, AssignerRegistry&>;
  constexpr bool kTakesMetrics = std::is_invocable_v<RegisterFunction, MetricRegistry&>;
  constexpr bool kTakesAssigners = std::is_invocable_v<RegisterFunction, AssignerRegistry&>;
  static_assert(kTakesBoth || kTakesMetrics || kTakesAssigners,
                "FOA_DECLARE_PLUGIN needs a function of (foa::MetricRegistry&), "
                "(foa::AssignerRegistry&) or (foa::MetricRegistry&, foa::AssignerRegistry&)");
  if (context == nullptr || context->abi_version != kPluginAbiVersion) return kPluginAbiVersion;
  if (context->logger) SetLogger(context->logger);
  if constexpr (kTakesBoth) {
    register_function(*context->metrics, *context->assigners);
  } else if constexpr (kTakesMetrics) {
    register_function(*context->metrics);
  } else {
    register_function(*context->assigners);
  }
  return kPluginAbiVersion;
}

}  // namespace internal
}  // namespace foa

// Defines the plugin's entry point around `register_function`, a function
// void(foa::MetricRegistry&), void(foa::AssignerRegistry&) or
// void(foa::MetricRegistry&, foa::AssignerRegistry&). Use it once, at
// namespace scope, in one source file of the plugin.
#define FOA_DECLARE_PLUGIN(register_function)                                               \
  extern "C" FOA_PLUGIN_EXPORT int foa_register_plugin(const foa::PluginContext* context) { \
    return ::foa::internal::RegisterPlugin(context, register_function);                     \
  }
