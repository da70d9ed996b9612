// `foa demo`: the plane-scattered camera demo (paper 3.5.1; docs/cli.md).
// The simulation is library code (foa/simulation/demo.h); this only wires
// the flags, draws the progress bar and prints.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foa/registry.h"

// Adds the `demo` command to `app`, its --plugin paths collecting in
// `plugin_paths` (loaded by main before the command runs). After parsing,
// the returned function runs the demo, writes its output folder, and
// returns what goes to stdout; it is only to be called when `demo` was
// parsed. It reads the scenario file with at most the bytes it is given
// (foa --max-input-bytes; io::kDefaultMaxScenarioBytes without). Bad input throws foa::InputError
// before anything is written.
std::function<std::string(std::optional<std::int64_t> max_input_bytes)> AddDemoCommand(
    CLI::App* app, CLI::App** demo, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths);
