// RunAssignBenchmark: the figures behind `foa bench assign` — registered
// assigners side by side on one generated instance, each answer with its
// proven gap, the time of each, and the processor they ran on.
//
//   foa::bench::AssignBenchmarkOptions options{.targets = 1000};
//   foa::bench::AssignBenchmarkResult result = foa::bench::RunAssignBenchmark(options,
//   registry); for (const auto& row : result.rows) std::cout << row.assigner << " " << row.gap <<
//   "\n";
//
// The families (foa/testing/random_instances.h):
//  * "nearest": 2N sensors, N targets uniform in the unit square, every pair
//    of a target's `nearest` nearest sensors a candidate (190 a target by
//    default), error r_a r_b / |sin angle|;
//  * "scattered": `cameras` cameras (default 2N), candidates under delta_0 =
//    `threshold` (default 2 / N: about 100-200 a target), `blocked` of the
//    views blocked.
// Every answer is certified (AssignmentProblem::bound), so each row's gap is
// proven whatever the assigner; the bound's time is part of `seconds`.
// Without the bound (`bound` false) `seconds` is the assigner's alone, and
// build_seconds + seconds is what a program pays for that answer from the
// instance's tracks in memory: the CandidateSet built (its checks and
// indices), then Assigner::Solve.
//
// Warnings:
//  1. Wall-clock seconds of one run on whatever else the machine runs;
//     compare rows of one result, not figures of different runs.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/registry.h"
#include "runs/benchmark_timing.h"

namespace foa::bench {

struct AssignBenchmarkOptions {
  std::string family = "nearest";  // "nearest" or "scattered"
  int targets = 1000;              // N, >= 1
  int cameras = 0;                 // scattered: 0 for 2N
  int nearest = 20;                // nearest: sensors a target pairs, >= 2
  double threshold = 0.0;          // scattered: delta_0 > 0; 0 for 2 / N
  double blocked = 0.0;            // scattered: fraction of views blocked, [0, 1)
  std::uint64_t seed = 1;
  std::vector<std::string> assigners = {"greedy", "2-local", "lagrangian"};
  Objective objective = Objective::kMinError;
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  int num_threads = 1;
  bool bound = true;  // certify every answer
  // Parameters of every assigner that declares them (e.g. {"gap", 1e-3}).
  Parameters parameters;
};

struct AssignBenchmarkRow {
  std::string assigner;
  SolveStatus status = SolveStatus::kSolved;
  int num_tracks = 0;
  double total_error = 0.0;
  double seconds = 0.0;
  std::optional<long long> upper_bound;
  std::optional<double> lower_bound;
  std::optional<double> gap;
};

struct AssignBenchmarkResult {
  std::string processor;  // /proc/cpuinfo's model name, or "unknown"
  int sensors = 0;
  int targets = 0;
  int candidates = 0;
  int components = 0;
  int largest_component = 0;  // targets
  double generate_seconds = 0.0;
  // CandidateSet(num_sensors, num_targets, tracks) from a copy of the
  // instance's tracks: the checks and indices, the copy not timed; the
  // least of three builds.
  double build_seconds = 0.0;
  std::vector<AssignBenchmarkRow> rows;
};

// Throws InputError("command line", option, ...) for a bad option or an
// unknown assigner name.
AssignBenchmarkResult RunAssignBenchmark(const AssignBenchmarkOptions& options,
                                         const AssignerRegistry& assigners);

}  // namespace foa::bench
