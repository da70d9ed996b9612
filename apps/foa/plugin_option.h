// `--plugin LIB`: the one option every command that takes a metric or an
// assigner name shares (docs/plugins.md).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

// Adds `--plugin LIB`, repeatable, to `command`; the paths collect in
// `paths`, in command-line order, for main to load before the command runs.
void AddPluginOption(CLI::App* command, std::vector<std::string>* paths);
