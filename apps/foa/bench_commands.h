// `foa bench pf|metric|line|circle|demo|assign|scale`: the benchmarks whose
// figures docs/PERFORMANCE.md quotes, each printing one JSON object on
// stdout. The timed routines live in bench/runs/ (particle filter, metric,
// line, circle, assign, scale) and the demo times its own parts
// (foa/simulation/demo.h); this only wires the options.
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
// it is only to be called when `bench` was parsed. `assign` and `scale` run
// the names of `metrics` and `assigners`, which must outlive the returned
// function.
std::function<std::string(std::optional<std::int64_t> max_input_bytes)> AddBenchCommands(
    CLI::App* app, CLI::App** bench, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners);
