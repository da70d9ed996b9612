// CampaignFile: the YAML file of `foa campaign` (docs/campaigns.md) — a base
// scenario, a grid of overrides of its scalar keys, and the strategies —
// and the scenario text of each cell of the grid.
//
//   name: gain-vs-density
//   base: demo                     # demo, line or circle
//   scenario: demo.yaml            # optional, relative to this file; default: the built-in one
//   strategies: [greedy, 2-local]  # optional; default: the base scenario's
//   grid:                          # one axis per key, the first varying slowest
//     scatter_cameras.count: [10, 20, 40]
//     steps: [100]                 # one value: the same for every cell
//     seed: {from: 1, count: 100}  # the integers 1 .. 100
//
//   foa::simulation::CampaignFile campaign =
//       foa::simulation::LoadCampaignFile("campaigns/gain.yaml");
//   for (long long cell = 0; cell < campaign.num_cells(); ++cell) {
//     std::string yaml = campaign.CellScenarioText(cell);  // the base, overridden
//   }
//
// A key is a path of the scenario's map keys joined by '.', with decimal
// indices into lists (`cameras.0.sigma_deg`); it names a scalar. Each cell
// is one point of the grid, so one seeded run of the base with every
// strategy (the strategies share its worlds: a demo's common random
// numbers, an experiment's truth); the `seed` axis, when there is one, is
// the replication: the cells that differ only in it are samples of one
// grid point.
//
// Warnings:
//  1. A bad campaign file throws foa::InputError "<file>:<line>: /<field>:
//     <what>". That includes a key the base's reader does not know (each
//     axis is tried alone, at its first value, through ParseDemoScenario or
//     ParseLineScenario or ParseCircleScenario), a key that names a map or a
//     list, a key inside another axis's, `strategies` as a key, an empty
//     axis, a repeated value, and more than kMaxCampaignCells cells. A bad *value* (`threshold:
//     [-1]`) is the cell's failure, found when the cell runs, not here.
//  2. Values are kept as the YAML text written (`0.30` stays "0.30"), so a
//     cell's scenario reads them exactly as a scenario file would.
//  3. A demo base's scattered cameras and targets are drawn from the cell's
//     seed, so cells of different seeds have different placements too.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/io/text_file.h"

namespace foa::simulation {

// The most cells a campaign may have.
inline constexpr long long kMaxCampaignCells = 10'000'000;

enum class CampaignBase { kDemo, kLine, kCircle };

// "demo", "line" or "circle".
const char* CampaignBaseName(CampaignBase base);

struct GridAxis {
  std::string key;                  // "scatter_cameras.count"
  std::vector<std::string> values;  // as written, distinct, >= 1
};

struct CampaignFile {
  std::string name = "campaign";
  std::string source;  // the file name, for messages
  CampaignBase base = CampaignBase::kDemo;
  std::string scenario_path;            // as resolved; empty: the built-in default scenario
  std::string scenario_text;            // the base scenario's YAML
  std::vector<std::string> strategies;  // distinct; empty: the base scenario's own
  std::vector<GridAxis> axes;           // in the file's order

  // The product of the axes' sizes (1 without axes).
  long long num_cells() const;
  // The index of the `seed` axis, or -1.
  int seed_axis() const;
  // Cell `cell`'s value of each axis, the first axis varying slowest.
  std::vector<std::string> CellValues(long long cell) const;
  // The cell's values as "key=value" joined by ", ", for messages.
  std::string CellLabel(long long cell) const;
  // scenario_text with the cell's values set.
  std::string CellScenarioText(long long cell) const;
  // A 16-hex-digit digest of everything the cells' results depend on (the
  // base, its text, the strategies, the axes), so results written by one
  // campaign are never mistaken for another's.
  std::string Fingerprint() const;
};

// The campaign in `text`; `source` names it in errors, and a relative
// `scenario:` path is read relative to `base_directory`, of at most
// `max_input_bytes`.
CampaignFile ParseCampaignFile(const std::string& text, const std::string& source,
                               const std::string& base_directory,
                               std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);
// The file at `path`; its `scenario:` relative to the file's directory.
CampaignFile LoadCampaignFile(const std::string& path,
                              std::int64_t max_input_bytes = io::kDefaultMaxScenarioBytes);

}  // namespace foa::simulation
