#include "campaign_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "foa/assigner.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "foa/logger.h"
#include "foa/simulation/campaign.h"
#include "foa/simulation/campaign_file.h"
#include "option_checks.h"
#include "plugin_option.h"
#include "progress_bar.h"

namespace {

constexpr char kDefaultOut[] = "foa-campaign-out";

struct CampaignFlags {
  std::string file;
  std::string out = kDefaultOut;
  bool json = false;
  bool resume = false;
  int threads = 1;
};

}  // namespace

std::function<std::string(std::optional<std::int64_t>)> AddCampaignCommand(
    CLI::App* app, CLI::App** campaign, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths) {
  auto flags = std::make_shared<CampaignFlags>();
  *campaign = app->add_subcommand(
      "campaign",
      "Run a campaign: a grid of scenario values x seeds, each cell one run of the demo or an "
      "experiment with every strategy; means, 95% intervals and paired differences");
  (*campaign)->footer(
      "Writes DIR/cells/<cell>.json as each cell ends (so --resume can go on), then\n"
      "DIR/cells.csv, DIR/summary.json (what --json prints) and the plots\n"
      "<figure>-vs-<axis>.png|svg and <figure>-difference-vs-<axis>.png|svg.\n"
      "Across machines: mpirun -n K foa campaign ... (one rank a process; the output is\n"
      "the same). The file format: docs/campaigns.md.");
  (*campaign)->add_option("CAMPAIGN", flags->file, "The campaign YAML file")->required();
  (*campaign)
      ->add_option(
          "--out", flags->out,
          "Output directory, created when missing (default " + std::string(kDefaultOut) + ")")
      ->type_name("DIR");
  (*campaign)->add_flag("--json", flags->json, "Print summary.json instead of the table");
  (*campaign)->add_flag(
      "--resume", flags->resume,
      "Keep the cells DIR/cells already holds (from an interrupted run of the same "
      "campaign) and run the others");
  (*campaign)
      ->add_option("--threads", flags->threads,
                   "Cells run side by side in each process, 1 to " +
                       std::to_string(foa::kMaxThreads) +
                       " (default 1); the results do not depend on it")
      ->type_name("N")
      ->check(IntegerIn(1, foa::kMaxThreads));
  AddPluginOption(*campaign, plugin_paths);

  const foa::MetricRegistry* metric_registry = &metrics;
  const foa::AssignerRegistry* assigner_registry = &assigners;
  return [app, flags, metric_registry,
          assigner_registry](std::optional<std::int64_t> max_input_bytes) -> std::string {
    if (flags->out.empty()) {
      throw foa::InputError("command line", "--out", "needs a directory name");
    }
    const foa::simulation::CampaignFile file = foa::simulation::LoadCampaignFile(
        flags->file, max_input_bytes.value_or(foa::io::kDefaultMaxScenarioBytes));
    const bool root = foa::simulation::RankFromLauncher().rank == 0;
    if (const std::string note = foa::simulation::MpiNote(); !note.empty() && root) {
      std::cerr << note << "\n";
    }
    foa::simulation::CampaignOptions options;
    options.out_directory = flags->out;
    options.num_threads = flags->threads;
    options.resume = flags->resume;
    options.registries = {metric_registry, assigner_registry};
    foa::simulation::CampaignResult result;
    {
      ProgressBar bar("campaign", "cells");
      if (root) options.progress = bar.Callback();
      result = foa::simulation::RunCampaign(file, options);
    }
    if (!result.gathered) return "";
    const foa::simulation::OutputFolder folder =
        foa::simulation::CampaignOutputs(file, result.cells);
    folder.Write(flags->out);
    if (flags->json) return folder.contents("summary.json");
    return foa::simulation::CampaignTable(file, result.cells) + "\n" +
           std::to_string(result.cells.size()) + " cells (" + std::to_string(result.resumed) +
           " resumed, " + std::to_string(result.failed) + " failed) in " +
           std::to_string(result.processes) + " process" + (result.processes > 1 ? "es" : "") +
           "; wrote " + flags->out + "/: cells/, " + std::to_string(folder.names().size()) +
           " files (cells.csv, summary.json, plots)\n";
  };
}
