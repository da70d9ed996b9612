#include "runs/assign_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "foa/candidate_components.h"
#include "foa/input_error.h"
#include "foa/testing/random_instances.h"

namespace foa::bench {
namespace {

[[noreturn]] void Fail(const std::string& option, const std::string& message) {
  throw InputError("command line", option, message);
}

CandidateSet Generate(const AssignBenchmarkOptions& options) {
  if (options.targets < 1) Fail("--targets", "must be >= 1");
  if (options.family == "nearest") {
    if (options.nearest < 2) Fail("--nearest", "must be >= 2");
    return testing::NearestSensorCandidates(options.targets, options.nearest, options.seed);
  }
  if (options.family != "scattered") {
    Fail("--family", "unknown family '" + options.family + "' (known: nearest, scattered)");
  }
  const double threshold = options.threshold > 0 ? options.threshold : 2.0 / options.targets;
  if (!(options.threshold >= 0 && std::isfinite(options.threshold))) {
    Fail("--threshold", "must be a number > 0");
  }
  if (!(options.blocked >= 0 && options.blocked < 1)) Fail("--blocked", "must be in [0, 1)");
  if (options.cameras < 0) Fail("--cameras", "must be >= 2");
  return testing::ScatteredCameraCandidates(
      {.num_targets = options.targets,
       .num_cameras = options.cameras > 0 ? options.cameras : 2 * options.targets,
       .threshold = threshold,
       .blocked_fraction = options.blocked},
      options.seed);
}

}  // namespace

AssignBenchmarkResult RunAssignBenchmark(const AssignBenchmarkOptions& options,
                                         const AssignerRegistry& assigners) {
  if (options.num_threads < 1) Fail("--threads", "must be >= 1");
  if (!(options.time_limit_seconds > 0)) Fail("--time-limit", "must be > 0");
  std::vector<std::unique_ptr<Assigner>> solvers;
  for (const std::string& name : options.assigners) {
    Parameters declared;
    for (const ParameterInfo& info : assigners.parameters(name)) {
      if (auto value = options.parameters.find(info.name); value != options.parameters.end()) {
        declared.emplace(info.name, value->second);
      }
    }
    solvers.push_back(assigners.Create(name, declared, "command line", "--assigners"));
  }

  AssignBenchmarkResult result;
  result.processor = ProcessorModel();
  const auto start = std::chrono::steady_clock::now();
  const CandidateSet candidates = Generate(options);
  result.generate_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The least of a few builds, as the assigners' rows are compared with
  // warm runs of the same job (an assigner named three times runs three
  // times).
  constexpr int kBuilds = 3;
  result.build_seconds = std::numeric_limits<double>::infinity();
  for (int build = 0; build < kBuilds; ++build) {
    std::vector<CandidateTrack> tracks(candidates.tracks().begin(), candidates.tracks().end());
    const auto build_start = std::chrono::steady_clock::now();
    const CandidateSet built(candidates.num_sensors(), candidates.num_targets(), std::move(tracks));
    result.build_seconds = std::min(
        result.build_seconds,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count());
  }
  result.sensors = candidates.num_sensors();
  result.targets = candidates.num_targets();
  result.candidates = candidates.size();
  std::vector<int> target_component;
  result.components = LabelComponents(candidates, nullptr, &target_component);
  std::vector<int> sizes(result.components, 0);
  for (int label : target_component) {
    if (label >= 0) ++sizes[label];
  }
  result.largest_component = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());

  for (std::size_t i = 0; i < solvers.size(); ++i) {
    const AssignmentResult answer =
        solvers[i]->Solve({.candidates = candidates,
                           .objective = options.objective,
                           .time_limit_seconds = options.time_limit_seconds,
                           .bound = options.bound,
                           .num_threads = options.num_threads});
    result.rows.push_back({options.assigners[i], answer.status, answer.num_tracks,
                           answer.total_error, answer.seconds, answer.stats.upper_bound,
                           answer.stats.lower_bound, answer.stats.gap});
  }
  return result;
}

}  // namespace foa::bench
