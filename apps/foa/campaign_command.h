// `foa campaign`: many seeded runs of the demo or an experiment over a grid
// of scenario values, in threads or across MPI ranks (docs/campaigns.md).
// The campaign is library code (foa/simulation/campaign.h); this only wires
// the flags, draws the progress bar on rank 0 and prints.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "foa/registry.h"

// Adds the `campaign` command to `app`, its --plugin paths collecting in
// `plugin_paths`. After parsing, the returned function runs the campaign,
// writes its outputs (rank 0), and returns what goes to stdout (nothing on
// the other ranks); it is only to be called when `campaign` was parsed. A
// malformed campaign file throws foa::InputError before anything is written.
std::function<std::string(std::optional<std::int64_t> max_input_bytes)> AddCampaignCommand(
    CLI::App* app, CLI::App** campaign, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths);
