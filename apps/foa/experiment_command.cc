#include "experiment_command.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "foa/input_error.h"
#include "foa/io/commands.h"
#include "foa/simulation/experiment.h"
#include "option_checks.h"
#include "plugin_option.h"
#include "progress_bar.h"

namespace {

// One subcommand, `line` or `circle`, and its options, typed and checked by
// CLI11 (option_checks.h).
struct ExperimentFlags {
  CLI::App* command = nullptr;
  std::string scenario;
  int steps = 0;
  std::uint64_t seed = 0;
  std::string out;
  std::vector<std::string> strategies;
  double switch_cost = 0;
  bool json = false;
  bool no_replay = false;
  CLI::Option* scenario_option = nullptr;
  CLI::Option* steps_option = nullptr;
  CLI::Option* seed_option = nullptr;
  CLI::Option* out_option = nullptr;
  CLI::Option* strategies_option = nullptr;
  CLI::Option* switch_cost_option = nullptr;
};

[[noreturn]] void Fail(const std::string& option, const std::string& message) {
  throw foa::InputError("command line", option, message);
}

void AddFlags(ExperimentFlags* flags, const std::string& name, const std::string& paper_strategy,
              std::vector<std::string>* plugin_paths) {
  CLI::App* command = flags->command;
  flags->scenario_option =
      command
          ->add_option("--scenario", flags->scenario,
                       "The scenario YAML file (default: the built-in one, the same as "
                       "scenarios/" +
                           name + ".yaml)")
          ->type_name("FILE");
  flags->steps_option =
      command
          ->add_option("--steps", flags->steps,
                       "Time steps, 1 to " + std::to_string(foa::simulation::kMaxExperimentSteps) +
                           ", instead of the scenario's (default 10000)")
          ->type_name("N")
          ->check(IntegerIn(1, foa::simulation::kMaxExperimentSteps));
  flags->seed_option =
      command
          ->add_option("--seed", flags->seed,
                       "Seed of the truth, the starts and the noise, instead of the "
                       "scenario's (default 1); the same seed gives the same numbers")
          ->type_name("S")
          ->check(Digits<std::uint64_t>());
  flags->out_option =
      command
          ->add_option("--out", flags->out,
                       "Also write DIR/summary.json (what --json prints), DIR/errors.csv (one "
                       "row per step and strategy), the histograms DIR/errors.png|svg and "
                       "DIR/replay.html (the run to play back in a browser); created when "
                       "missing, written only after a successful run")
          ->type_name("DIR");
  flags->strategies_option =
      command
          ->add_option("--strategies", flags->strategies,
                       "Comma-separated strategies to compare, in order: static, greedy, " +
                           paper_strategy +
                           " (the paper's, the default), or any assigner `foa assigners` lists, "
                           "reassigning every step")
          ->delimiter(',')
          ->type_name("LIST");
  flags->switch_cost_option =
      command
          ->add_option("--switch-cost", flags->switch_cost,
                       "The --strategies assigners keep a target's pair of the step before C "
                       "cheaper (in the metric's unit), so they reassign only where that "
                       "gains more (default 0)")
          ->type_name("C")
          ->check(Number());
  AddPluginOption(command, plugin_paths);
  command->add_flag("--no-replay", flags->no_replay, "With --out, do not write replay.html");
  command->add_flag("--json", flags->json,
                    "Print one JSON object (experiment, steps, seed, strategies: mse, "
                    "variance, reassignments) instead of the table");
}

}  // namespace

std::function<std::string(std::optional<std::int64_t>)> AddExperimentCommand(
    CLI::App* app, CLI::App** experiment, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths) {
  *experiment = app->add_subcommand(
      "experiment",
      "The paper's tracking experiments: cameras on a line (3.2.3) and range sensors on a "
      "circle (3.3.1); prints each strategy's error and reassignments beside the paper's");
  (*experiment)->require_subcommand(1);
  (*experiment)
      ->footer(
          "Per-step squared error: the mean over targets of |estimate - truth|^2, m^2; mse and "
          "variance\nare over the steps. Setup, units and results: docs/experiments.md.");
  auto all = std::make_shared<std::array<ExperimentFlags, 2>>();
  struct Kind {
    const char* name;
    const char* paper_strategy;
    const char* description;
  };
  const std::array<Kind, 2> kinds = {{
      {"line", "line-2approx",
       "10 bearing cameras on a line, 5 random-walking targets, each estimate a triangulation: "
       "static, greedy, line-2approx (paper 3.2.3, Fig. 5)"},
      {"circle", "circle-1.42",
       "16 range sensors on a circle, 8 robots localising with odometry and their pair's "
       "ranges: static, greedy, circle-1.42 (paper 3.3.1, Fig. 12)"},
  }};
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    (*all)[i].command = (*experiment)->add_subcommand(kinds[i].name, kinds[i].description);
    AddFlags(&(*all)[i], kinds[i].name, kinds[i].paper_strategy, plugin_paths);
  }

  const foa::MetricRegistry* metric_registry = &metrics;
  const foa::AssignerRegistry* assigner_registry = &assigners;
  return [all, metric_registry,
          assigner_registry](std::optional<std::int64_t> max_input_bytes) -> std::string {
    const ExperimentFlags* flags = nullptr;
    for (const ExperimentFlags& candidate : *all) {
      if (candidate.command->parsed()) flags = &candidate;
    }
    if (flags == nullptr) Fail("experiment", "needs line or circle");
    // The options first, so that a typo fails before any work.
    foa::simulation::ExperimentRequest request;
    request.experiment = flags->command->get_name();
    if (flags->scenario_option->count() > 0 && flags->scenario.empty()) {
      Fail("--scenario", "needs a file name");
    }
    request.scenario_path = flags->scenario;
    request.max_input_bytes = max_input_bytes.value_or(request.max_input_bytes);
    if (flags->steps_option->count() > 0) request.steps = flags->steps;
    if (flags->seed_option->count() > 0) request.seed = flags->seed;
    if (flags->strategies_option->count() > 0) {
      for (const std::string& name : flags->strategies) {
        if (name.empty()) Fail("--strategies", "names an empty strategy");
      }
      request.strategies.names = flags->strategies;
    }
    request.strategies.metrics = metric_registry;
    request.strategies.assigners = assigner_registry;
    if (flags->switch_cost_option->count() > 0) {
      request.strategies.switch_cost = flags->switch_cost;
    }
    if (flags->out_option->count() > 0) {
      if (flags->out.empty()) Fail("--out", "needs a directory name");
      // A --out that can never be written fails now, not after the run.
      foa::simulation::OutputFolder::CheckDirectory(flags->out);
    }

    foa::simulation::ExperimentResult result;
    {
      ProgressBar bar("experiment " + request.experiment);
      request.progress = bar.Callback();
      result = foa::simulation::RunExperiment(request);
    }
    std::string text = flags->json ? foa::simulation::ExperimentJson(result)
                                   : foa::simulation::ExperimentReport(result);
    if (!flags->out.empty()) {
      const foa::simulation::OutputFolder folder =
          foa::simulation::ExperimentOutput(result, !flags->no_replay);
      folder.Write(flags->out);
      if (!flags->json) {
        text += "wrote " + flags->out + "/: " + foa::io::JoinNames(folder.names()) + "\n";
      }
    }
    return text;
  };
}
