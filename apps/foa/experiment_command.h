// `foa experiment line|circle`: the paper's tracking experiments (3.2.3 and
// 3.3.1; docs/cli.md). The simulation is library code
// (foa/simulation/experiment.h); this only wires the flags, draws the
// progress bar and prints.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

// Adds the `experiment` command and its subcommands to `app`. After
// parsing, the returned function runs the chosen experiment, writes its
// output folder when --out is given, and returns what goes to stdout; it is
// only to be called when `experiment` was parsed.
std::function<std::string()> AddExperimentCommand(CLI::App* app, CLI::App** experiment);
