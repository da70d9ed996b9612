// The scale benchmark behind `foa bench scale`: the decision time of one
// focus-of-attention step (the valid-track builder, the metric and the
// assignment, each on its own) and the memory, for city-density scenes of
// 10^2 to 10^5 cameras with a quarter as many targets (runs/city_scene.h),
// so that how the cost grows with the size can be read off, stage by stage.
//
//   foa::bench::ScaleBenchmarkOptions options;   // 100 ... 100000 cameras
//   options.assigners = {"greedy", "2-local"};
//   foa::bench::ScaleBenchmarkResult result =
//       foa::bench::RunScaleBenchmark(options, metrics, assigners);
//   for (const foa::bench::ScaleRow& row : result.rows) { ... row.decision_seconds() ... }
//
// Each step is one AttentionPlanner::Plan() on the scene's beliefs: the
// builder under delta_0 = `threshold`, the greedy warm start and the
// assigner. The builder's time excludes the metric's (Summary::
// metric_seconds, inside the metric), and the assignment's includes the warm
// start. Issue goals (city scale): builder + assignment at 8,000 cameras
// <= 20 ms; time(10^5 cameras) / time(10^4) <= 12; 10^5 cameras decided in
// <= 1 s.
//
// Warnings:
//  1. Wall-clock times: each stage is the best of kBenchmarkRepetitions
//     plans (the planner reset in between, so every plan starts from
//     greedy), to damp the noise of a busy machine.
//  2. `peak_rss_bytes` is the process's peak resident memory so far
//     (getrusage): sizes run in ascending order, so a row's figure is the
//     largest scene's so far, scene, beliefs and candidates included.
//  3. With one thread on a machine other work keeps busy, `cpu_seconds` is
//     the fairer figure of the decision's cost; with more threads it sums
//     them.
//  4. `metric_seconds` sums the builder's threads; the builder's time takes
//     out that sum over the thread count, an estimate of the metric's wall
//     time (as the demo's records do).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foa/registry.h"

namespace foa::bench {

struct ScaleBenchmarkOptions {
  std::vector<int> cameras = {100, 1'000, 10'000, 100'000};  // ascending, >= 4 each
  std::vector<std::string> assigners = {"greedy", "2-local"};
  std::string metric = "posterior-det";
  // delta_0, the metric's unit (m^4 for posterior-det): about 70 candidate pairs a
  // target, some 145,000 at 8,000 cameras, the city workload of the issue.
  double threshold = 3.0;
  int num_threads = 1;  // of the builder and the assigner
  std::uint64_t seed = 1;
};

struct ScaleRow {
  int cameras = 0;
  int targets = 0;
  int candidates = 0;
  std::string assigner;
  int tracks = 0;
  double build_seconds = 0.0;   // the builder without the metric (warning 1)
  double metric_seconds = 0.0;  // inside the metric
  double assign_seconds = 0.0;  // greedy's warm start and the assigner
  // The process's CPU time over the whole plan, all stages and threads: on a
  // busy machine wall times stretch, CPU time much less (warning 3).
  double cpu_seconds = 0.0;
  long long peak_rss_bytes = 0;  // warning 2

  // What the decision-time goal counts: builder and assignment.
  double decision_seconds() const { return build_seconds + assign_seconds; }
};

struct ScaleBenchmarkResult {
  std::string processor;
  std::vector<ScaleRow> rows;  // by size, then by assigner in the options' order
};

// InputError("command line", "--cameras" / "--assigners" / "--metric", ...)
// for a size below 4, sizes not ascending, or an unknown name.
ScaleBenchmarkResult RunScaleBenchmark(const ScaleBenchmarkOptions& options,
                                       const MetricRegistry& metrics,
                                       const AssignerRegistry& assigners);

}  // namespace foa::bench
