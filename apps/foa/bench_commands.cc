#include "bench_commands.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "foa/logger.h"
#include "foa/simulation/demo.h"
#include "option_checks.h"
#include "runs/assign_benchmark.h"
#include "runs/circle_benchmark.h"
#include "runs/line_benchmark.h"
#include "runs/metric_benchmark.h"
#include "runs/particle_filter_benchmark.h"
#include "runs/scale_benchmark.h"

namespace {

struct BenchOptions {
  int particles = 100'000;
  int steps = 100;
  int threads = 1;
  long long candidates = 1'000'000;
  int targets = 1'000'000;
  unsigned long long seed = 1;
  std::string scenario;  // empty: the embedded default
  int demo_steps = 0;    // 0: the scenario's
  foa::bench::AssignBenchmarkOptions assign;
  foa::bench::ScaleBenchmarkOptions scale;
  std::string objective = "min-error";
  double gap = 1e-3;
};

// `foa bench assign`: every assigner's answer, gap and time on one
// generated instance.
nlohmann::ordered_json BenchAssign(const BenchOptions& options,
                                   const foa::AssignerRegistry& assigners) {
  foa::bench::AssignBenchmarkOptions assign = options.assign;
  const std::optional<foa::Objective> objective = foa::ParseObjective(options.objective);
  if (!objective) {
    throw foa::InputError(
        "command line", "--objective",
        "unknown objective '" + options.objective + "' (known: max-tracks, min-error)");
  }
  assign.objective = *objective;
  assign.parameters["gap"] = options.gap;
  const foa::bench::AssignBenchmarkResult result =
      foa::bench::RunAssignBenchmark(assign, assigners);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const foa::bench::AssignBenchmarkRow& row : result.rows) {
    nlohmann::ordered_json entry = {{"assigner", row.assigner},
                                    {"status", foa::SolveStatusName(row.status)},
                                    {"tracks", row.num_tracks},
                                    {"total_error", row.total_error},
                                    {"seconds", row.seconds}};
    if (row.upper_bound) entry["upper_bound"] = *row.upper_bound;
    if (row.lower_bound) entry["lower_bound"] = *row.lower_bound;
    if (row.gap) entry["gap"] = *row.gap;
    rows.push_back(entry);
  }
  return {{"processor", result.processor},
          {"threads", assign.num_threads},
          {"family", assign.family},
          {"objective", foa::ObjectiveName(assign.objective)},
          {"sensors", result.sensors},
          {"targets", result.targets},
          {"candidates", result.candidates},
          {"components", result.components},
          {"largest_component", result.largest_component},
          {"generate_seconds", result.generate_seconds},
          {"build_seconds", result.build_seconds},
          {"assigners", rows}};
}

// `foa bench scale`: per size and assigner, the stages of one decision and
// the memory; then, per assigner, how the decision time grows from one size
// to the next.
nlohmann::ordered_json BenchScale(const BenchOptions& options, const foa::MetricRegistry& metrics,
                                  const foa::AssignerRegistry& assigners) {
  const foa::bench::ScaleBenchmarkResult result =
      foa::bench::RunScaleBenchmark(options.scale, metrics, assigners);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  nlohmann::ordered_json growth = nlohmann::ordered_json::array();
  const std::size_t per_size = options.scale.assigners.size();
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const foa::bench::ScaleRow& row = result.rows[i];
    rows.push_back({{"cameras", row.cameras},
                    {"targets", row.targets},
                    {"candidates", row.candidates},
                    {"assigner", row.assigner},
                    {"tracks", row.tracks},
                    {"build_seconds", row.build_seconds},
                    {"metric_seconds", row.metric_seconds},
                    {"assign_seconds", row.assign_seconds},
                    {"decision_seconds", row.decision_seconds()},
                    {"cpu_seconds", row.cpu_seconds},
                    {"peak_rss_bytes", row.peak_rss_bytes}});
    if (i >= per_size) {
      const foa::bench::ScaleRow& smaller = result.rows[i - per_size];
      growth.push_back({{"assigner", row.assigner},
                        {"from_cameras", smaller.cameras},
                        {"to_cameras", row.cameras},
                        {"decision_ratio", row.decision_seconds() / smaller.decision_seconds()}});
    }
  }
  return {{"processor", result.processor},
          {"metric", options.scale.metric},
          {"threshold", options.scale.threshold},
          {"threads", options.scale.num_threads},
          {"rows", rows},
          {"growth", growth}};
}

// `foa bench demo`: RunDemo() without pictures; steps per second count one
// step of every strategy's world together, as the demo's goal does. Like
// `foa demo` it logs errors only unless --log-level was given (main.cc).
nlohmann::ordered_json BenchDemo(const BenchOptions& options,
                                 std::optional<std::int64_t> max_input_bytes) {
  const foa::simulation::DemoScenario scenario =
      options.scenario.empty()
          ? foa::simulation::DefaultDemoScenario()
          : foa::simulation::LoadDemoScenario(
                options.scenario, max_input_bytes.value_or(foa::io::kDefaultMaxScenarioBytes));
  foa::simulation::DemoOptions demo;
  if (options.demo_steps > 0) demo.steps = options.demo_steps;
  demo.num_threads = options.threads;
  const foa::simulation::DemoResult result = foa::simulation::RunDemo(scenario, demo);
  foa::simulation::DemoTiming parts;
  for (const foa::simulation::DemoStrategySummary& strategy : result.strategies) {
    parts += strategy.seconds;
  }
  return {{"scenario", result.scenario_name},
          {"cameras", result.scene.num_sensors()},
          {"targets", result.num_targets},
          {"particles_per_target", result.particles_per_target},
          {"strategies", result.strategies.size()},
          {"steps", result.steps},
          {"threads", options.threads},
          {"seconds", result.wall_seconds},
          {"steps_per_second", result.steps / result.wall_seconds},
          {"loop_seconds", result.loop_seconds},
          {"seconds_by_part",
           {{"filter", parts.filter},
            {"metric", parts.metric},
            {"build", parts.build},
            {"assign", parts.assign}}}};
}

}  // namespace

std::function<std::string(std::optional<std::int64_t>)> AddBenchCommands(
    CLI::App* app, CLI::App** bench, const foa::MetricRegistry& metrics,
    const foa::AssignerRegistry& assigners) {
  auto options = std::make_shared<BenchOptions>();
  *bench = app->add_subcommand("bench", "Run a benchmark and print one JSON object");
  (*bench)->require_subcommand(1);

  CLI::App* pf = (*bench)->add_subcommand(
      "pf",
      "Particle filter: a constant-velocity target seen by two bearing sensors (sigma 1 deg) "
      "each step; weighting and systematic resampling every step");
  pf->add_option("--particles", options->particles, "Particles, 1 to 10^8 (default 100000)")
      ->check(IntegerIn(1, 100'000'000));
  pf->add_option("--steps", options->steps, "Filter steps, 1 to 10^7 (default 100)")
      ->check(IntegerIn(1, 10'000'000));
  pf->add_option("--threads", options->threads, "Weighting threads, 1 to 1024 (default 1)")
      ->check(IntegerIn(1, 1024));

  CLI::App* metric = (*bench)->add_subcommand(
      "metric", "expected-posterior on N candidate (pair, target) triples, 20 sensors a target");
  metric
      ->add_option("--candidates", options->candidates,
                   "Candidates, 1 to 10^8, rounded up to whole targets (default 1000000)")
      ->check(IntegerIn(1, 100'000'000));
  CLI::App* line = (*bench)->add_subcommand(
      "line", "line-2approx's core on N targets and 2N cameras, beside a sort of N doubles");
  CLI::App* circle = (*bench)->add_subcommand(
      "circle", "circle-1.42's core on N targets and 2N range sensors, beside a sort of N doubles");
  for (CLI::App* command : {line, circle}) {
    command->add_option("--targets", options->targets, "Targets, 1 to 10^7 (default 1000000)")
        ->check(IntegerIn(1, 10'000'000));
  }
  CLI::App* demo = (*bench)->add_subcommand(
      "demo",
      "The demo's tracking loop (filters, metric, builder, assigners; no pictures) on a "
      "scenario, every strategy's world");
  demo->add_option("--scenario", options->scenario,
                   "Demo scenario YAML (default: the embedded scenarios/demo.yaml)")
      ->type_name("FILE");
  demo->add_option("--steps", options->demo_steps, "Steps, 1 to 10^7 (default: the scenario's)")
      ->check(IntegerIn(1, 10'000'000));
  demo->add_option("--threads", options->threads,
                   "Threads: the worlds side by side, then the builder, 1 to 1024 (default 1)")
      ->check(IntegerIn(1, 1024));
  CLI::App* scale = (*bench)->add_subcommand(
      "scale",
      "One decision (builder, metric, assignment) on city-density scenes of 10^2 to 10^5 "
      "cameras and a quarter as many targets, per assigner, with the memory and the growth");
  foa::bench::ScaleBenchmarkOptions& s = options->scale;
  scale
      ->add_option("--cameras", s.cameras,
                   "Comma-separated sizes, ascending, each 4 to 10^6 (default "
                   "100,1000,10000,100000)")
      ->delimiter(',')
      ->check(IntegerIn(4, 1'000'000));
  scale
      ->add_option("--assigners", s.assigners, "Comma-separated assigners (default greedy,2-local)")
      ->delimiter(',');
  scale->add_option("--metric", s.metric, "Error metric (default posterior-det)");
  scale
      ->add_option("--threshold", s.threshold,
                   "delta_0 > 0, the metric's unit (default 3: about 70 pairs a target)")
      ->check(NumberIn({0, true}, {kInfinity, false}));
  scale
      ->add_option("--threads", s.num_threads,
                   "Builder and assigner threads, 1 to 1024 (default 1)")
      ->check(IntegerIn(1, 1024));
  scale->add_option("--seed", s.seed, "Seed of the scenes (default 1)")
      ->check(Digits<std::uint64_t>());
  CLI::App* assign = (*bench)->add_subcommand(
      "assign",
      "Assigners side by side on a generated instance: tracks, total error, proven gap "
      "(every answer certified), seconds, and the processor");
  foa::bench::AssignBenchmarkOptions& a = options->assign;
  assign->add_option("--targets", a.targets, "Targets N, 1 to 10^6 (default 1000)")
      ->check(IntegerIn(1, 1'000'000));
  assign->add_option("--family", a.family,
                     "nearest: 2N sensors, pairs of each target's nearest; scattered: cameras "
                     "in the square, candidates under a threshold (default nearest)");
  assign
      ->add_option("--nearest", a.nearest, "nearest: sensors a target pairs, 2 to 100 (default 20)")
      ->check(IntegerIn(2, 100));
  assign->add_option("--cameras", a.cameras, "scattered: cameras, 2 to 10^7 (default 2N)")
      ->check(IntegerIn(2, 10'000'000));
  assign->add_option("--threshold", a.threshold, "scattered: delta_0 > 0 (default 2 / N)")
      ->check(NumberIn({0, true}, {kInfinity, false}));
  assign
      ->add_option("--blocked", a.blocked,
                   "scattered: fraction of (camera, target) views blocked, [0, 1) (default 0)")
      ->check(NumberIn({0, false}, {1, true}));
  assign
      ->add_option("--assigners", a.assigners,
                   "Comma-separated assigners (default greedy,2-local,lagrangian)")
      ->delimiter(',');
  assign->add_option("--objective", options->objective,
                     "max-tracks or min-error (default min-error)");
  assign->add_option("--gap", options->gap,
                     "Stop gap of the assigners that take one, in [0, 1) (default 1e-3)");
  assign->add_option("--time-limit", a.time_limit_seconds, "Seconds per assigner (default inf)")
      ->check(NumberIn({0, true}, {kInfinity, false}));
  assign->add_option("--threads", a.num_threads, "Threads per assigner, 1 to 1024 (default 1)")
      ->check(IntegerIn(1, 1024));
  assign->add_flag("!--no-bound", a.bound,
                   "Do not certify the answers: seconds are the assigners' alone, no gap");
  assign->add_option("--seed", a.seed, "Seed of the instance (default 1)")
      ->check(Digits<std::uint64_t>());
  for (CLI::App* command : {pf, metric, line, circle}) {
    command->add_option("--seed", options->seed, "Seed of the generated workload (default 1)")
        ->check(Digits<std::uint64_t>());
  }

  return [app, options, pf, metric, line, circle, demo, assign, scale, &metrics,
          &assigners](std::optional<std::int64_t> max_input_bytes) -> std::string {
    nlohmann::ordered_json out;
    if (scale->parsed()) {
      out = BenchScale(*options, metrics, assigners);
    } else if (assign->parsed()) {
      out = BenchAssign(*options, assigners);
    } else if (demo->parsed()) {
      out = BenchDemo(*options, max_input_bytes);
    } else if (pf->parsed()) {
      const foa::bench::ParticleFilterBenchmarkResult result =
          foa::bench::RunParticleFilterBenchmark(options->particles, options->steps,
                                                 options->threads, options->seed);
      out = {{"particles", result.particles},
             {"steps", result.steps},
             {"threads", result.threads},
             {"seconds", result.seconds},
             {"particle_updates_per_second", result.particle_updates_per_second},
             {"cpu_seconds", result.cpu_seconds},
             {"rms_position_error", result.rms_position_error}};
    } else if (metric->parsed()) {
      const foa::bench::MetricBenchmarkResult result =
          foa::bench::RunMetricBenchmark(options->candidates, options->seed);
      out = {{"candidates", result.candidates}, {"seconds", result.seconds}};
    } else {
      const foa::bench::BenchmarkTiming timing =
          line->parsed() ? foa::bench::RunLineBenchmark(options->targets, options->seed)
                         : foa::bench::RunCircleBenchmark(options->targets, options->seed);
      out = {{"targets", timing.targets},
             {"seconds", timing.seconds},
             {"sort_seconds", timing.sort_seconds}};
    }
    if (!out.contains("processor")) out["processor"] = foa::bench::ProcessorModel();
    return out.dump() + "\n";
  };
}
