// `foa experiment line|circle`: the paper's tracking experiments (3.2.3 and
// 3.3.1; docs/cli.md). The simulation is library code
// (foa/simulation/experiment.h); this only wires the flags, draws the
// progress bar and prints.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foa/registry.h"

// Adds the `experiment` command and its subcommands to `app`, their
// --plugin paths collecting in `plugin_paths` (loaded by main before the
// command runs); --strategies names, and the experiment's own assigners and
// metric, are looked up in `assigners` and `metrics`. After
// parsing, the returned function runs the chosen experiment, writes its
// output folder when --out is given, and returns what goes to stdout; it is
// only to be called when `experiment` was parsed. It reads the scenario
// file with at most the bytes it is given (foa --max-input-bytes;
// io::kDefaultMaxScenarioBytes without).
std::function<std::string(std::optional<std::int64_t> max_input_bytes)> AddExperimentCommand(
    CLI::App* app, CLI::App** experiment, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths);
