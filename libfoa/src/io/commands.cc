#include "foa/io/commands.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <variant>
#include <vector>

#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/io/assignment_json.h"
#include "foa/io/instance_json.h"
#include "foa/logger.h"
#include "foa/valid_track_builder.h"
#include "json_reader.h"

namespace foa::io {
namespace {

const char* const kCommandLine = "command line";

[[noreturn]] void FailOption(std::string_view option, const std::string& message) {
  throw InputError(kCommandLine, std::string(option), message);
}

std::string Format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void CheckRanges(const SolveOptions& options) {
  if (!(options.threshold >= 0)) {
    FailOption("--threshold", "must be a number >= 0, got " + Format(options.threshold));
  }
  if (!(options.time_limit_seconds > 0)) {
    FailOption("--time-limit",
               "must be a number of seconds > 0, got " + Format(options.time_limit_seconds));
  }
  if (options.num_threads < 1 || options.num_threads > kMaxThreads) {
    FailOption("--threads", "must be an integer in [1, " + std::to_string(kMaxThreads) + "], got " +
                                std::to_string(options.num_threads));
  }
  if (!(options.switch_cost >= 0 && options.switch_cost <= kMaxTrackError)) {
    FailOption("--switch-cost",
               "must be a number in [0, 1e300], got " + Format(options.switch_cost));
  }
  if (options.max_input_bytes < 0) {
    FailOption("--max-input-bytes",
               "must be an integer >= 0, got " + std::to_string(options.max_input_bytes));
  }
  if (options.switch_cost > 0 && options.initial_path.empty()) {
    FailOption("--switch-cost", "needs --initial, the assignment whose tracks it keeps");
  }
}

Objective CheckObjective(const SolveOptions& options, const Assigner& assigner,
                         const AssignerRegistry& assigners) {
  const std::optional<Objective> objective = ParseObjective(options.objective);
  if (!objective) {
    FailOption("--objective",
               "unknown objective '" + options.objective + "' (known: max-tracks, min-error)");
  }
  if (!assigner.traits().Supports(*objective)) {
    std::string able;
    for (const std::string& name : assigners.names()) {
      if (assigners.Create(name)->traits().Supports(*objective)) {
        able += (able.empty() ? "" : ", ") + name;
      }
    }
    FailOption("--objective", "assigner '" + options.assigner + "' does not support objective " +
                                  options.objective +
                                  " (assigners that do: " + (able.empty() ? "none" : able) + ")");
  }
  return *objective;
}

// Where a bad assigner parameter is reported: the options that gave the
// parameters ("--epsilon", "--param gap, --param iterations"). The message
// names the parameter.
std::string ParameterLocation(const SolveOptions& options) {
  std::string location;
  for (const auto& [name, unused] : options.assigner_parameters) {
    const auto given = options.parameter_options.find(name);
    location += (location.empty() ? "" : ", ") +
                (given != options.parameter_options.end() ? given->second : "--param " + name);
  }
  return location;
}

// The candidates of an explicit instance: its tracks up to the threshold.
CandidateSet PruneTracks(ExplicitInstance& instance, double threshold) {
  std::erase_if(instance.tracks,
                [threshold](const CandidateTrack& track) { return track.error > threshold; });
  return CandidateSet(instance.num_sensors, instance.num_targets, std::move(instance.tracks));
}

// The candidates of a scene: its valid tracks (paper 3.5).
CandidateSet BuildTracks(const SceneInstance& instance, const std::string& source,
                         const ErrorMetric* override_metric, const SolveOptions& options,
                         const MetricRegistry& metrics) {
  std::unique_ptr<ErrorMetric> file_metric;
  if (override_metric == nullptr) {
    file_metric = metrics.Create(instance.metric.value_or(kDefaultMetric), source, "/metric");
  }
  ValidTrackBuilder::Options builder_options;
  builder_options.threshold = std::min(instance.threshold, options.threshold);
  builder_options.num_threads = options.num_threads;
  try {
    return ValidTrackBuilder(builder_options)
        .Build(instance.scene, instance.beliefs,
               override_metric != nullptr ? *override_metric : *file_metric);
  } catch (const InputError& error) {  // a size limit: name the file
    throw InputError(source, error.location(), error.message());
  }
}

std::string Objectives(const AssignerTraits& traits) {
  std::string names;
  for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
    if (traits.Supports(objective))
      names += (names.empty() ? "" : ", ") + std::string(ObjectiveName(objective));
  }
  return names.empty() ? "none" : names;
}

std::string Ratios(const AssignerTraits& traits) {
  std::string ratios;
  if (traits.max_tracks_ratio) {
    ratios += "max-tracks: OPT count / ours <= " + Format(*traits.max_tracks_ratio);
  }
  if (traits.min_error_ratio) {
    ratios += (ratios.empty() ? "" : "; ") + std::string("min-error: ours / OPT error <= ") +
              Format(*traits.min_error_ratio);
  }
  return ratios.empty() ? "none" : ratios;
}

}  // namespace

SolveOutcome Solve(const SolveOptions& options, const MetricRegistry& metrics,
                   const AssignerRegistry& assigners) {
  // Options first: a typo fails at once, not after reading a large file.
  CheckRanges(options);
  const std::unique_ptr<Assigner> assigner =
      assigners.Create(options.assigner, options.assigner_parameters, kCommandLine, "--assigner",
                       ParameterLocation(options));
  const Objective objective = CheckObjective(options, *assigner, assigners);
  if (options.switch_cost > 0 && assigner->traits().needs_scene) {
    FailOption("--switch-cost", "assigner '" + options.assigner +
                                    "' reads the scene, not the candidates' errors, so it cannot "
                                    "weigh a switch cost");
  }
  std::unique_ptr<ErrorMetric> override_metric;
  if (options.metric) override_metric = metrics.Create(*options.metric, kCommandLine, "--metric");

  Instance instance = ReadInstance(options.instance_path, options.max_input_bytes);
  CandidateSet candidates;
  std::optional<std::string> metric_name;
  std::optional<double> threshold;
  const Scene* scene = nullptr;
  std::span<const TargetBelief> beliefs;
  if (auto* explicit_form = std::get_if<ExplicitInstance>(&instance.form)) {
    if (options.metric) {
      FailOption("--metric", "applies to scene-form instances only, and " + instance.source +
                                 " is in explicit form");
    }
    candidates = PruneTracks(*explicit_form, options.threshold);
    if (std::isfinite(options.threshold)) threshold = options.threshold;
  } else {
    const SceneInstance& scene_form = std::get<SceneInstance>(instance.form);
    candidates = BuildTracks(scene_form, instance.source, override_metric.get(), options, metrics);
    metric_name = options.metric.value_or(scene_form.metric.value_or(kDefaultMetric));
    threshold = std::min(scene_form.threshold, options.threshold);
    scene = &scene_form.scene;
    beliefs = scene_form.beliefs;
  }
  logger()->info("{}: {} candidate tracks", instance.source, candidates.size());
  if (assigner->traits().needs_scene && scene == nullptr) {
    FailOption("--assigner", "assigner '" + options.assigner +
                                 "' needs a scene-form instance, and " + instance.source +
                                 " is in explicit form");
  }

  AssignmentProblem problem{.candidates = candidates,
                            .objective = objective,
                            .scene = scene,
                            .beliefs = beliefs,
                            .initial = {},
                            .time_limit_seconds = options.time_limit_seconds,
                            .bound = options.bound,
                            .num_threads = options.num_threads,
                            .switch_cost = options.switch_cost};
  if (!options.initial_path.empty()) {
    problem.initial = ReadAssignment(options.initial_path, candidates, options.max_input_bytes);
  }

  SolveOutcome outcome;
  outcome.result = assigner->Solve(problem);
  if (outcome.result.status == SolveStatus::kPreconditionFailed) {
    // The instance lacks what the assigner needs (collinear cameras, equal
    // spacing, ...): bad input for this command, so exit 2, not an answer.
    throw InputError(instance.source, "", outcome.result.message);
  }
  outcome.num_candidates = candidates.size();
  logger()->info("{}: {}", options.assigner, outcome.result.BriefReport());
  outcome.json = FormatAssignment(outcome.result, candidates, options.assigner, objective,
                                  metric_name, threshold);
  return outcome;
}

std::string ListAssigners(const AssignerRegistry& assigners) {
  std::string text;
  for (const std::string& name : assigners.names()) {
    const AssignerTraits traits = assigners.Create(name)->traits();
    text += name + "\n";
    text += "    " + assigners.description(name) + "\n";
    text += "    objectives: " + Objectives(traits) + "\n";
    text += "    exact: " + std::string(traits.exact ? "yes" : "no") + "\n";
    text += "    proven ratio: " + Ratios(traits) + "\n";
    text += "    needs a scene: " + std::string(traits.needs_scene ? "yes" : "no") + "\n";
    for (const ParameterInfo& parameter : assigners.parameters(name)) {
      text += "    --param " + parameter.name + "=X: " + parameter.description + "\n";
    }
    if (!traits.summary.empty()) text += "    " + traits.summary + "\n";
  }
  return text;
}

std::string ListMetrics(const MetricRegistry& metrics) {
  std::string text;
  for (const std::string& name : metrics.names()) {
    text += name + "\n    " + metrics.description(name) + "\n";
  }
  return text;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

std::string OneLine(std::string_view message) {
  return internal::Printable(message, std::string_view::npos);
}

}  // namespace foa::io
