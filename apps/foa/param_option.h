// `--param NAME=VALUE`: a parameter an assigner declares, by name, for any
// assigner, built-in or plugin (docs/cli.md); `foa assigners` lists them.
// The older one-parameter flags (--epsilon, --swap-size, --gap,
// --iterations) are synonyms, and both go through SetAssignerParameter(),
// so a parameter given twice, either way, is one error.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "foa/io/commands.h"

// Adds `--param NAME=VALUE`, repeatable, to `command`; the texts collect in
// `texts`, in command-line order.
void AddParamOption(CLI::App* command, std::vector<std::string>* texts);

// Sets assigner parameter `name` of `options` to `value`, given by `option`
// ("--epsilon", "--param epsilon"); InputError("command line", "--param
// NAME", ...) when `name` was given already.
void SetAssignerParameter(const std::string& option, const std::string& name, double value,
                          foa::io::SolveOptions* options);

// SetAssignerParameter() for each "NAME=VALUE" of `texts`, the --param
// values. InputError at "--param" for a text that is not NAME=VALUE, at
// "--param NAME" for a VALUE that is not a number (ToNumber).
void SetParamOptions(const std::vector<std::string>& texts, foa::io::SolveOptions* options);
