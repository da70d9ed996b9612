#include "runs/scale_benchmark.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <limits>
#include <memory>

#include "foa/attention_planner.h"
#include "foa/input_error.h"
#include "runs/benchmark_timing.h"
#include "runs/city_scene.h"

namespace foa::bench {
namespace {

long long PeakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The best of kBenchmarkRepetitions plans of `planner` on `city`, per stage.
ScaleRow TimePlans(AttentionPlanner& planner, const CityScene& city) {
  ScaleRow row;
  row.build_seconds = row.metric_seconds = row.assign_seconds = row.cpu_seconds =
      std::numeric_limits<double>::infinity();
  AttentionPlanner::Summary plan;  // one for every step, as a tracker keeps it
  for (int repetition = 0; repetition < kBenchmarkRepetitions; ++repetition) {
    planner.Reset();
    const double cpu_start = ProcessCpuSeconds();
    planner.Plan(city.scene, city.beliefs, &plan);
    row.cpu_seconds = std::min(row.cpu_seconds, ProcessCpuSeconds() - cpu_start);
    row.candidates = plan.num_candidates;
    row.tracks = plan.assignment.num_tracks;
    // The metric's seconds are summed over the builder's threads (warning 4).
    const double metric_wall = plan.metric_seconds / planner.options().builder.num_threads;
    row.build_seconds = std::min(row.build_seconds, plan.build_seconds - metric_wall);
    row.metric_seconds = std::min(row.metric_seconds, plan.metric_seconds);
    row.assign_seconds = std::min(row.assign_seconds, plan.assign_seconds);
  }
  return row;
}

}  // namespace

ScaleBenchmarkResult RunScaleBenchmark(const ScaleBenchmarkOptions& options,
                                       const MetricRegistry& metrics,
                                       const AssignerRegistry& assigners) {
  for (std::size_t i = 0; i < options.cameras.size(); ++i) {
    if (options.cameras[i] < 4 || (i > 0 && options.cameras[i] <= options.cameras[i - 1])) {
      throw InputError("command line", "--cameras", "must be ascending sizes, each >= 4");
    }
  }
  // Planners first, so that a bad name fails before any scene is made.
  std::vector<std::unique_ptr<AttentionPlanner>> planners;
  for (const std::string& assigner : options.assigners) {
    AttentionPlanner::Options planner_options;
    planner_options.metric = options.metric;
    planner_options.assigner = assigner;
    planner_options.builder.threshold = options.threshold;
    planner_options.builder.num_threads = options.num_threads;
    planners.push_back(std::make_unique<AttentionPlanner>(planner_options, metrics, assigners));
  }

  ScaleBenchmarkResult result;
  result.processor = ProcessorModel();
  for (int cameras : options.cameras) {
    const CityScene city = MakeCityScene(cameras, options.seed);
    for (std::size_t i = 0; i < planners.size(); ++i) {
      ScaleRow row = TimePlans(*planners[i], city);
      row.cameras = cameras;
      row.targets = static_cast<int>(city.beliefs.size());
      row.assigner = options.assigners[i];
      row.peak_rss_bytes = PeakResidentBytes();
      result.rows.push_back(std::move(row));
    }
  }
  return result;
}

}  // namespace foa::bench
