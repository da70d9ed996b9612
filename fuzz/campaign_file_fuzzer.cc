// Fuzzes the campaign file of `foa campaign` (docs/campaigns.md):
// ParseCampaignFile, which reads the grid and checks every axis's key
// against the base scenario's parser, then the first and the last cell's
// scenario text (the base with the cell's values set), as a run would make
// them. A relative `scenario:` is looked for in a folder that does not
// exist, so the harness reads no file but the built-in scenarios.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foa/simulation/campaign_file.h"
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return foa::fuzz::Run(data, size, [](const std::string& text) {
    const foa::simulation::CampaignFile campaign =
        foa::simulation::ParseCampaignFile(text, "fuzz.yaml", "/nonexistent-fuzz-directory");
    for (long long cell : {0LL, campaign.num_cells() - 1}) {
      campaign.CellLabel(cell);
      campaign.CellScenarioText(cell);
    }
    campaign.Fingerprint();
  });
}
