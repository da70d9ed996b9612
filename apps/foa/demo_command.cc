#include "demo_command.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <system_error>

#include "foa/input_error.h"
#include "foa/io/commands.h"
#include "foa/io/text_file.h"
#include "foa/logger.h"
#include "foa/simulation/demo.h"
#include "foa/simulation/demo_scenario.h"
#include "option_checks.h"
#include "plugin_option.h"
#include "progress_bar.h"

namespace {

constexpr char kDefaultOut[] = "foa-demo-out";
// As many steps as a scenario file may ask for.
constexpr int kMaxSteps = 100'000'000;

// The flags, typed and checked by CLI11 (option_checks.h); an option given
// overrides the scenario's value.
struct DemoFlags {
  std::string scenario;
  int steps = 0;
  std::uint64_t seed = 0;
  std::string out = kDefaultOut;
  std::string metric;
  int threads = 1;
  bool json = false;
  bool no_replay = false;
  int replay_particles = foa::simulation::ReplayOptions{}.particles_per_target;
  CLI::Option* scenario_option = nullptr;
  CLI::Option* steps_option = nullptr;
  CLI::Option* seed_option = nullptr;
  CLI::Option* metric_option = nullptr;
  CLI::Option* threads_option = nullptr;
  CLI::Option* replay_particles_option = nullptr;
};

[[noreturn]] void Fail(const std::string& option, const std::string& message) {
  throw foa::InputError("command line", option, message);
}

}  // namespace

std::function<std::string(std::optional<std::int64_t>)> AddDemoCommand(
    CLI::App* app, CLI::App** demo, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners, std::vector<std::string>* plugin_paths) {
  auto flags = std::make_shared<DemoFlags>();
  *demo = app->add_subcommand(
      "demo",
      "The plane-scattered camera demo (paper 3.5.1): cameras track moving targets with "
      "particle filters, greedy against 2-local; prints a table and writes a folder of results");
  (*demo)->footer(
      "Writes DIR/steps.csv (one row per step and strategy), DIR/summary.json (what --json "
      "prints),\nDIR/scene.png|svg (the last step, like Fig. 14 left), "
      "DIR/valid_tracks.png|svg and DIR/replay.html\n(the run to play back in a browser, "
      "docs/replay.md).\nScenario files: docs/scenarios.md; the default is scenarios/demo.yaml.");
  flags->scenario_option =
      (*demo)
          ->add_option("--scenario", flags->scenario,
                       "The scenario YAML file (default: the embedded scenarios/demo.yaml)")
          ->type_name("FILE");
  flags->steps_option =
      (*demo)
          ->add_option("--steps", flags->steps, "Time steps, 1 to 10^8, instead of the scenario's")
          ->type_name("N")
          ->check(IntegerIn(1, kMaxSteps));
  flags->seed_option = (*demo)
                           ->add_option("--seed", flags->seed,
                                        "Seed of the truth, the noise and the filters, instead "
                                        "of the scenario's (scattered cameras and target "
                                        "starts stay the file's)")
                           ->type_name("S")
                           ->check(Digits<std::uint64_t>());
  (*demo)
      ->add_option(
          "--out", flags->out,
          "Output directory, created when missing (default " + std::string(kDefaultOut) + ")")
      ->type_name("DIR");
  (*demo)->add_flag("--json", flags->json, "Print summary.json instead of the table");
  flags->threads_option =
      (*demo)
          ->add_option("--threads", flags->threads,
                       "Threads, 1 to " + std::to_string(foa::kMaxThreads) +
                           " (default 1): the strategies side by side, then the candidate "
                           "builder, then the pictures; the results do not depend on it")
          ->type_name("N")
          ->check(IntegerIn(1, foa::kMaxThreads));
  flags->metric_option = (*demo)
                             ->add_option("--metric", flags->metric,
                                          "Error metric instead of the scenario's (default "
                                          "particle-expected); `foa metrics` lists them")
                             ->type_name("NAME");
  (*demo)->add_flag("--no-replay", flags->no_replay, "Do not record the run nor write replay.html");
  flags->replay_particles_option =
      (*demo)
          ->add_option("--replay-particles", flags->replay_particles,
                       "Particles a target and step that replay.html shows, 0 to 100000 "
                       "(default " +
                           std::to_string(flags->replay_particles) + ")")
          ->type_name("N")
          ->check(IntegerIn(0, 100'000));
  AddPluginOption(*demo, plugin_paths);

  const foa::MetricRegistry* metric_registry = &metrics;
  const foa::AssignerRegistry* assigner_registry = &assigners;
  return [app, flags, metric_registry,
          assigner_registry](std::optional<std::int64_t> max_input_bytes) -> std::string {
    // The options first, so that a typo fails before any work.
    foa::simulation::DemoOptions options;
    options.metrics = metric_registry;
    options.assigners = assigner_registry;
    if (flags->steps_option->count() > 0) options.steps = flags->steps;
    if (flags->seed_option->count() > 0) options.seed = flags->seed;
    options.num_threads = flags->threads;
    if (flags->metric_option->count() > 0) {
      if (flags->metric.empty()) Fail("--metric", "needs a metric name");
      options.metric = flags->metric;
    }
    if (flags->no_replay && flags->replay_particles_option->count() > 0) {
      Fail("--replay-particles", "has no replay to shape with --no-replay");
    }
    if (!flags->no_replay) {
      options.replay =
          foa::simulation::ReplayOptions{.particles_per_target = flags->replay_particles};
    }
    if (flags->out.empty()) Fail("--out", "needs a directory name");
    // A --out that can never be a directory fails now, not after the run.
    foa::simulation::OutputFolder::CheckDirectory(flags->out);
    const bool from_file = flags->scenario_option->count() > 0;
    if (from_file && flags->scenario.empty()) Fail("--scenario", "needs a file name");

    const foa::simulation::DemoScenario scenario =
        from_file
            ? foa::simulation::LoadDemoScenario(
                  flags->scenario, max_input_bytes.value_or(foa::io::kDefaultMaxScenarioBytes))
            : foa::simulation::DefaultDemoScenario();
    foa::simulation::DemoResult result;
    {
      ProgressBar bar("demo");
      options.progress = bar.Callback();
      result = foa::simulation::RunDemo(scenario, options);
    }
    const foa::simulation::OutputFolder folder =
        foa::simulation::DemoOutputs(result, options.num_threads);
    folder.Write(flags->out);
    if (flags->json) return folder.contents("summary.json");
    return foa::simulation::DemoTable(result) + "\nwrote " + flags->out +
           "/: " + foa::io::JoinNames(folder.names()) + "\n";
  };
}
