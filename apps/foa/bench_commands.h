// `foa bench pf|metric|line|circle|demo|assign`: the benchmarks whose
// figures docs/PERFORMANCE.md quotes, each printing one JSON object on
// stdout. The timed code lives in the libraries
// (filters/particle_filter_benchmark.h, plugins/metrics/metric_benchmark.h,
// plugins/line/line_benchmark.h, plugins/circle/circle_benchmark.h,
// plugins/assign_benchmark/assign_benchmark.h, foa/simulation/demo.h); this
// only wires the options.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "foa/registry.h"

// Adds the `bench` command and its subcommands to `app`. After parsing,
// the returned function runs the chosen benchmark and returns its JSON line
// (`demo` reads its scenario file with at most the bytes it is given);
// it is only to be called when `bench` was parsed. `assign` runs the
// assigners of `assigners`, which must outlive the returned function.
std::function<std::string(std::optional<std::int64_t> max_input_bytes)> AddBenchCommands(
    CLI::App* app, CLI::App** bench, const foa::AssignerRegistry& assigners);
