// The campaign machinery's cost (docs/PERFORMANCE.md, "Campaigns"): the 40
// cells of bench/campaign-40.yaml run by hand — each cell's scenario parsed
// and RunDemo'd in a loop — against RunCampaign with one and two threads,
// its cell files and its outputs (cells.csv, summary.json, the plots)
// written. The ratio of the first two is the overhead; the speed-up across
// processes is scripts/bench-campaign.sh's. One run each: this machine's
// noise needs repetitions, interleaved (docs/PERFORMANCE.md):
//   build/bin/foa_campaign_bench --benchmark_repetitions=5
//       --benchmark_enable_random_interleaving=true     (one command line)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "foa/logger.h"
#include "foa/simulation/campaign.h"
#include "foa/simulation/campaign_file.h"
#include "foa/simulation/demo.h"
#include "foa/simulation/demo_scenario.h"
#include "runs/benchmark_timing.h"

namespace {

namespace fs = std::filesystem;

const foa::simulation::CampaignFile& Campaign() {
  static const foa::simulation::CampaignFile campaign =
      foa::simulation::LoadCampaignFile(FOA_CAMPAIGN_FILE);
  return campaign;
}

void BM_CellsByHand(benchmark::State& state) {
  const foa::simulation::CampaignFile& campaign = Campaign();
  for (auto _ : state) {
    for (long long cell = 0; cell < campaign.num_cells(); ++cell) {
      foa::simulation::DemoScenario scenario =
          foa::simulation::ParseDemoScenario(campaign.CellScenarioText(cell), "cell");
      if (!campaign.strategies.empty()) {
        scenario.strategies = campaign.strategies;
        scenario.strategy_lines.clear();
      }
      benchmark::DoNotOptimize(foa::simulation::RunDemo(scenario));
    }
  }
  state.counters["cells"] = static_cast<double>(campaign.num_cells());
}
BENCHMARK(BM_CellsByHand)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_Campaign(benchmark::State& state) {
  const foa::simulation::CampaignFile& campaign = Campaign();
  const fs::path out = fs::temp_directory_path() / "foa_campaign_bench";
  for (auto _ : state) {
    fs::remove_all(out);
    foa::simulation::CampaignOptions options;
    options.out_directory = out.string();
    options.num_threads = static_cast<int>(state.range(0));
    const foa::simulation::CampaignResult result = foa::simulation::RunCampaign(campaign, options);
    foa::simulation::CampaignOutputs(campaign, result.cells).Write(out.string());
  }
  fs::remove_all(out);
  state.counters["cells"] = static_cast<double>(campaign.num_cells());
}
BENCHMARK(BM_Campaign)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("processor", foa::bench::ProcessorModel());
  // The filters' warnings (particles re-spread) would interleave the table.
  foa::logger()->set_level(spdlog::level::err);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
