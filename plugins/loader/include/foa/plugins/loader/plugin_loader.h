// LoadPlugin: opens a runtime plugin (a shared library exporting the entry
// point of foa/plugin_api.h) and lets it register its metrics and assigners
// — what `foa ... --plugin LIB` does, for any program built on foa.
//
//   foa::MetricRegistry metrics;
//   foa::AssignerRegistry assigners;
//   foa::plugins::RegisterBuiltins(metrics, assigners);
//   foa::plugins::LoadPlugin("build/lib/libfoa_example_plugin.so", metrics, assigners);
//   std::unique_ptr<foa::ErrorMetric> metric = metrics.Create("long-range-penalty");
//
// It refuses, with an InputError(path, "--plugin", what is wrong), a missing
// file, anything but a regular file (a directory, a FIFO, a device: never
// opened), a file that is not a loadable shared library (the reason from the
// dynamic loader: not ELF, an unresolved symbol, ...), a library without the
// entry point foa_register_plugin, a plugin built against another plugin ABI
// version (the message names both versions), and a registration that throws
// (a name registered already).
//
// Warnings:
//  1. POSIX only (dlopen). The library is opened with RTLD_NOW | RTLD_LOCAL:
//     every symbol it needs is resolved at once, and its own symbols stay out
//     of the global namespace, so two plugins cannot clash.
//  2. `path` is a file path, relative to the working directory or absolute;
//     a bare name is not looked up in the library search path.
//  3. Never unloaded, not even after a failed registration (plugin_api.h,
//     warnings 2 and 3). Loading the same file again runs its registration
//     again, which fails on its first name: a plugin is loaded once.
//  4. Not thread-safe: call it at start-up, before the registries are shared.
#pragma once

#include <string>

#include "foa/registry.h"

namespace foa::plugins {

void LoadPlugin(const std::string& path, MetricRegistry& metrics, AssignerRegistry& assigners);

}  // namespace foa::plugins
