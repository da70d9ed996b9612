// `foa bench pf|metric|line|circle|demo|assign`: the benchmarks whose
// figures docs/PERFORMANCE.md quotes, each printing one JSON object on
// stdout. The timed routines live in bench/runs/ (particle filter, metric,
// line, circle, assign) and the demo times its own parts
// (foa/simulation/demo.h); this only wires the options.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "foa/registry.h"

// Adds the `bench` command and its subcommands to `app`. After parsing,
// the returned function runs the chosen benchmark and returns its JSON line;
// it is only to be called when `bench` was parsed. `assign` runs the
// assigners of `assigners`, which must outlive the returned function.
std::function<std::string()> AddBenchCommands(CLI::App* app, CLI::App** bench,
                                              const foa::AssignerRegistry& assigners);
