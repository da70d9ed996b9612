// foa: the command line — `foa demo`, `foa experiment`, `foa campaign`,
// `foa solve`, `foa assigners`, `foa metrics` and `foa bench` (docs/cli.md). This file
// wires the commands' flags (the commands themselves are library code:
// foa::io, foa::simulation) and loads the --plugin libraries.
//
// Exit status: 0 on success; 2 on bad input or options, with one line on
// stderr ("file: /json/pointer: what is wrong") and no output file written;
// 1 on an internal error (a broken invariant), also one line.
#include <glog/logging.h>
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "bench_commands.h"
#include "campaign_command.h"
#include "demo_command.h"
#include "experiment_command.h"
#include "foa/input_error.h"
#include "foa/io/commands.h"
#include "foa/io/text_file.h"
#include "foa/logger.h"
#include "foa/plugins/builtins.h"
#include "foa/plugins/loader/plugin_loader.h"
#include "option_checks.h"
#include "param_option.h"
#include "plugin_option.h"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 1;

int Run(int argc, char** argv) {
  foa::MetricRegistry metrics;
  foa::AssignerRegistry assigners;
  foa::plugins::RegisterBuiltins(metrics, assigners);

  CLI::App app(
      "foa: focus of attention. Assigns disjoint pairs of sensors to targets so that\n"
      "as many targets as possible are tracked with small estimation error.",
      "foa");
  app.require_subcommand(1);
  app.fallthrough();  // --log-level may follow the subcommand
  app.footer(
      "Exit status: 0 on success; 2 on bad input or options, with one line on stderr\n"
      "(FILE: /json/pointer: what is wrong) and no output file written; 1 on an internal\n"
      "error. File formats: docs/formats.md. Commands and flags: docs/cli.md.");
  std::string log_level = "warn";
  const CLI::Option* log_level_option =
      app.add_option("--log-level", log_level,
                     "Log level of the library on stderr: trace, debug, info, warn, error, "
                     "critical or off (default warn; error for demo, experiment, campaign and "
                     "bench demo)")
          ->type_name("LEVEL")
          ->check(LogLevelName());
  std::int64_t max_input_bytes_value = 0;
  CLI::Option* max_input_bytes_option =
      app.add_option("--max-input-bytes", max_input_bytes_value,
                     "The most bytes an input file may hold (default 268435456, 256 MiB, for an "
                     "instance or a warm start; 4194304, 4 MiB, for a scenario)")
          ->type_name("N")
          ->check(Digits<std::int64_t>("a number of bytes, an integer"));

  std::vector<std::string> plugin_paths;  // of the one command that runs
  foa::io::SolveOptions options;
  std::string metric, out;
  double epsilon = 0, gap = 0;
  int iterations = 0, swap_size = 0;
  std::vector<std::string> params;
  CLI::App* solve = app.add_subcommand(
      "solve", "Solve one instance and print the assignment JSON (or write it with --out)");
  solve->footer(
      "INSTANCE is a JSON object in one of two forms (docs/formats.md):\n"
      "  explicit: {\"num_sensors\": S, \"num_targets\": T, \"tracks\": [[a, b, k, error], ...]}\n"
      "  scene:    {\"sensors\": [...], \"targets\": [...], \"occluders\": [...],\n"
      "             \"metric\": NAME, \"threshold\": X}\n"
      "The output lists assigner, objective, tracks ({\"sensors\": [a, b], \"target\": k,\n"
      "\"error\": e}), num_tracks, total_error, max_error, untracked_targets, seconds (inside\n"
      "the assigner) and stats; it is accepted by --initial.");
  solve->add_option("INSTANCE", options.instance_path, "Instance JSON file")->required();
  solve
      ->add_option("--assigner", options.assigner,
                   "Assignment algorithm: " + foa::io::JoinNames(assigners.names()) +
                       ", or one a --plugin adds (default 2-local; see `foa assigners`)")
      ->type_name("NAME");
  solve
      ->add_option("--objective", options.objective,
                   "max-tracks: most disjoint tracks; min-error: every target if possible, "
                   "least total error (default max-tracks)")
      ->type_name("OBJECTIVE");
  solve
      ->add_option("--initial", options.initial_path,
                   "Warm start: an assignment JSON, e.g. a previous output; every track must be "
                   "a candidate, no two sharing a sensor or target")
      ->type_name("ASSIGNMENT.json");
  solve
      ->add_option(
          "--switch-cost", options.switch_cost,
          "With --initial: a target keeping its track of the initial assignment costs C less, so "
          "the answer reassigns only where that gains more than C (default 0); stats report "
          "reassignments and penalized_error")
      ->type_name("C")
      ->check(Number());
  solve
      ->add_option(
          "--threshold", options.threshold,
          "Largest error of a candidate track, >= 0 (default inf). Scene form: the smaller of this "
          "and the file's threshold; explicit form: drops listed tracks above it")
      ->type_name("X")
      ->check(Number());
  CLI::Option* epsilon_option = solve->add_option(
      "--epsilon", epsilon,
      "line-ptas only (--param epsilon=X): epsilon in (0, 1], ceil(1 / epsilon^2) blocks per "
      "side; the answer is within 1 + O(epsilon) of the least error, at a cost polynomial of "
      "degree about 1 / epsilon^4 (default 0.5)");
  epsilon_option->type_name("X")->check(Number());
  CLI::Option* gap_option = solve->add_option(
      "--gap", gap,
      "lagrangian only (--param gap=X): stop once the proven relative gap to the optimum is at "
      "most X, in [0, 1) (default 1e-3)");
  gap_option->type_name("X")->check(Number());
  CLI::Option* iterations_option = solve->add_option(
      "--iterations", iterations,
      "lagrangian only (--param iterations=N): at most N price steps of each kind, an integer "
      ">= 0 (default 2000)");
  iterations_option->type_name("N")->check(Integer());
  solve->add_flag("--bound", options.bound,
                  "Prove how far the answer may be from the optimum, for any assigner: adds "
                  "upper_bound (tracks), lower_bound (min-error total error) and gap to stats");
  CLI::Option* swap_size_option = solve->add_option(
      "--swap-size", swap_size,
      "3-local only (--param swap-size=N): the most tracks one swap brings in, 3 (2-out-3-in, "
      "within 9/5 of the most tracks) or 4 (also 3-out-4-in, within 5/3, slower) (default 3)");
  swap_size_option->type_name("N")->check(IntegerIn(3, 4));
  AddParamOption(solve, &params);
  solve
      ->add_option(
          "--time-limit", options.time_limit_seconds,
          "Wall-clock budget of the assigner in seconds, > 0 (default inf); searches that stop "
          "early say so in stats")
      ->type_name("S")
      ->check(Number());
  solve
      ->add_option(
          "--threads", options.num_threads,
          "Threads building a scene's candidates and solving independent components, 1 to " +
              std::to_string(foa::kMaxThreads) + " (default 1); the answer does not depend on it")
      ->type_name("N")
      ->check(Integer());
  CLI::Option* metric_option = solve->add_option(
      "--metric", metric,
      "Error metric for a scene, overriding the file's: " + foa::io::JoinNames(metrics.names()) +
          ", or one a --plugin adds (default: the file's, else posterior-det)");
  metric_option->type_name("NAME");
  CLI::Option* out_option = solve->add_option(
      "--out", out, "Write the JSON to FILE (atomically: complete or not at all)");
  out_option->type_name("FILE");
  AddPluginOption(solve, &plugin_paths);

  CLI::App* list_assigners = app.add_subcommand(
      "assigners", "List the assigners with their objectives, guarantees and running times");
  CLI::App* list_metrics = app.add_subcommand("metrics", "List the error metrics");
  for (CLI::App* command : {list_assigners, list_metrics}) AddPluginOption(command, &plugin_paths);
  CLI::App* demo = nullptr;
  const auto run_demo = AddDemoCommand(&app, &demo, metrics, assigners, &plugin_paths);
  CLI::App* experiment = nullptr;
  const auto run_experiment =
      AddExperimentCommand(&app, &experiment, metrics, assigners, &plugin_paths);
  CLI::App* campaign = nullptr;
  const auto run_campaign = AddCampaignCommand(&app, &campaign, metrics, assigners, &plugin_paths);
  CLI::App* bench = nullptr;
  const auto run_bench = AddBenchCommands(&app, &bench, metrics, assigners);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "command line: " << foa::io::OneLine(error.what()) << "\n";
    return kExitBadInput;
  }

  // The simulations count their filters' warnings (particles re-spread, a
  // singular update) in their figures: unless --log-level was given they
  // log errors only, so that warnings neither break into the progress bar
  // nor fill the terminal of a run that succeeds.
  const bool simulation = demo->parsed() || experiment->parsed() || campaign->parsed() ||
                          (bench->parsed() && bench->got_subcommand("demo"));
  const spdlog::level::level_enum level = log_level_option->count() == 0 && simulation
                                              ? spdlog::level::err
                                              : spdlog::level::from_str(log_level);
  foa::logger()->set_level(level);
  // Ceres, the experiments' triangulation, logs through glog straight to
  // stderr in glog's format: that a refinement failed, which foa counts as
  // a fallback. Such messages are for --log-level debug and trace only.
  FLAGS_minloglevel = level <= spdlog::level::debug ? google::GLOG_INFO : google::GLOG_FATAL;
  std::optional<std::int64_t> max_input_bytes;  // each reader's default when absent
  if (max_input_bytes_option->count() > 0) max_input_bytes = max_input_bytes_value;
  for (const std::string& path : plugin_paths) foa::plugins::LoadPlugin(path, metrics, assigners);
  std::string output;
  if (demo->parsed()) {
    output = run_demo(max_input_bytes);
  } else if (experiment->parsed()) {
    output = run_experiment(max_input_bytes);
  } else if (campaign->parsed()) {
    output = run_campaign(max_input_bytes);
  } else if (solve->parsed()) {
    if (epsilon_option->count() > 0) {
      SetAssignerParameter("--epsilon", "epsilon", epsilon, &options);
    }
    if (gap_option->count() > 0) SetAssignerParameter("--gap", "gap", gap, &options);
    if (iterations_option->count() > 0) {
      SetAssignerParameter("--iterations", "iterations", iterations, &options);
    }
    if (swap_size_option->count() > 0) {
      SetAssignerParameter("--swap-size", "swap-size", swap_size, &options);
    }
    SetParamOptions(params, &options);
    if (metric_option->count() > 0) options.metric = metric;
    options.max_input_bytes = max_input_bytes.value_or(options.max_input_bytes);
    if (out_option->count() > 0 && out.empty()) {
      throw foa::InputError("command line", "--out", "needs a file name");
    }
    output = foa::io::Solve(options, metrics, assigners).json;
    if (!out.empty()) {
      foa::io::WriteTextFileAtomically(out, output);
      return 0;
    }
  } else if (list_assigners->parsed()) {
    output = foa::io::ListAssigners(assigners);
  } else if (list_metrics->parsed()) {
    output = foa::io::ListMetrics(metrics);
  } else if (bench->parsed()) {
    output = run_bench(max_input_bytes);
  }
  if (!(std::cout << output << std::flush)) throw foa::InputError("stdout", "", "cannot write");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // glibc gives the free memory at the top of a thread's heap back to the
  // system once 128 KiB are free, and maps each block above its mmap
  // threshold afresh; either way the next step faults the pages in again.
  // The demo's worlds on two threads, each building and solving a program
  // every step, spent a tenth of their time in those page faults, and as
  // much as a third more in their assigners depending on where the heaps
  // happened to fall (docs/PERFORMANCE.md, "Campaigns"). Blocks up to 32
  // MiB (glibc's largest threshold) come from the heaps, which keep up to
  // 256 MiB free and grow 16 MiB at a time.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
  try {
    return Run(argc, argv);
  } catch (const foa::InputError& error) {
    std::cerr << foa::io::OneLine(error.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "foa: internal error: " << foa::io::OneLine(error.what()) << "\n";
    return kExitInternalError;
  } catch (...) {
    std::cerr << "foa: internal error: unknown exception\n";
    return kExitInternalError;
  }
}
