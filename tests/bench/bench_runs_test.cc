// The routines behind `foa bench` (bench/runs/): not timing tests, but
// checks that each runs the workload its header documents and reports it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "foa/error_metric.h"
#include "foa/input_error.h"
#include "foa/plugins/builtins.h"
#include "foa/plugins/metrics/particle_expected_metric.h"
#include "foa/registry.h"
#include "runs/assign_benchmark.h"
#include "runs/benchmark_timing.h"
#include "runs/circle_benchmark.h"
#include "runs/line_benchmark.h"
#include "runs/metric_benchmark.h"
#include "runs/particle_filter_benchmark.h"

namespace foa::bench {
namespace {

bool IsPositiveTime(double seconds) { return std::isfinite(seconds) && seconds > 0; }

TEST(ParticleFilterBenchmarkTest, RunsTheWorkloadAndTracks) {
  // The filter it times follows the target (bearings of 1 degree at 60-90
  // m: about 1.5 m).
  const ParticleFilterBenchmarkResult result = RunParticleFilterBenchmark(2000, 30, 2, 1);
  EXPECT_EQ(result.particles, 2000);
  EXPECT_EQ(result.steps, 30);
  EXPECT_EQ(result.threads, 2);
  EXPECT_EQ(result.resamplings, 30);  // systematic resampling every step
  EXPECT_EQ(result.collapses, 0);
  EXPECT_TRUE(IsPositiveTime(result.seconds));
  EXPECT_DOUBLE_EQ(result.particle_updates_per_second, 2000.0 * 30 / result.seconds);
  EXPECT_LT(result.rms_position_error, 3.0);
}

TEST(MetricBenchmarkTest, ReportsWhatItEvaluated) {
  // 1,000 candidates round up to whole targets of 190 pairs: 6 x 190.
  const MetricBenchmarkResult result = RunMetricBenchmark(1000, /*seed=*/4);
  EXPECT_EQ(result.candidates, 1140);
  EXPECT_EQ(result.targets, 6);
  EXPECT_EQ(result.sensors_per_target, 20);
  EXPECT_EQ(result.infinite, 0);  // every belief has a covariance
}

TEST(MetricBenchmarkScene, CoversTheRequestWithWholeTargets) {
  // 1000 = 5 * 190 + 50: six targets of 20 sensors, 1140 candidates.
  const MetricBenchmarkScene scene = MakeMetricBenchmarkScene(1000, 0, /*seed=*/1);
  EXPECT_EQ(scene.sensors_per_target, 20);
  EXPECT_EQ(scene.num_targets(), 6);
  EXPECT_EQ(scene.num_candidates(), 1140);
  // Small requests use fewer sensors: 100 <= NumPairs(15) = 105, > NumPairs(14) = 91.
  EXPECT_EQ(MakeMetricBenchmarkScene(100, 0, 1).num_candidates(), 105);
  EXPECT_EQ(MakeMetricBenchmarkScene(1, 0, 1).num_candidates(), 1);
  EXPECT_EQ(MakeMetricBenchmarkScene(190, 0, 1).num_candidates(), 190);
  EXPECT_EQ(MakeMetricBenchmarkScene(0, 0, 1).num_candidates(), 0);
}

TEST(MetricBenchmarkScene, TargetsSeeDistinctAscendingSensors) {
  const MetricBenchmarkScene scene = MakeMetricBenchmarkScene(5000, 7, /*seed=*/2);
  const int m = scene.sensors_per_target;
  ASSERT_EQ(static_cast<long long>(scene.target_sensors.size()),
            static_cast<long long>(scene.num_targets()) * m);
  for (int k = 0; k < scene.num_targets(); ++k) {
    for (int i = 1; i < m; ++i) {
      EXPECT_LT(scene.target_sensors[k * m + i - 1], scene.target_sensors[k * m + i]);
    }
    EXPECT_LT(scene.target_sensors[k * m + m - 1], scene.scene.num_sensors());
    const TargetBelief& belief = scene.beliefs[k];
    EXPECT_TRUE(belief.IsValid(nullptr));
    EXPECT_TRUE(belief.covariance.has_value());
    EXPECT_EQ(belief.particles.cols(), 7);
  }
  std::string why;
  EXPECT_TRUE(scene.scene.IsValid(&why)) << why;
}

TEST(MetricBenchmarkScene, EvaluatesEveryTargetsPairsInOrder) {
  const MetricBenchmarkScene scene = MakeMetricBenchmarkScene(600, 20, /*seed=*/3);
  const std::unique_ptr<ErrorMetric> metric = plugins::MakeParticleExpectedMetric();
  std::vector<double> errors(scene.num_candidates());
  EvaluateMetricBenchmarkScene(*metric, scene, errors);
  const int m = scene.sensors_per_target;
  std::size_t next = 0;
  for (int k = 0; k < scene.num_targets(); ++k) {
    for (int i = 0; i < m; ++i) {
      for (int j = i + 1; j < m; ++j, ++next) {
        const double expected =
            foa::PairError(*metric, scene.scene, scene.beliefs[k], scene.target_sensors[k * m + i],
                           scene.target_sensors[k * m + j]);
        EXPECT_EQ(errors[next], expected);
        EXPECT_TRUE(std::isfinite(errors[next]));
      }
    }
  }
  EXPECT_EQ(next, errors.size());
}

TEST(GeometricBenchmarkTest, LineAndCircleReportTheirTimingsAndASort) {
  for (const BenchmarkTiming& timing :
       {RunLineBenchmark(2000, /*seed=*/3), RunCircleBenchmark(2001, /*seed=*/3)}) {
    EXPECT_TRUE(IsPositiveTime(timing.seconds));
    EXPECT_TRUE(IsPositiveTime(timing.sort_seconds));
  }
  EXPECT_EQ(RunLineBenchmark(2000, 3).targets, 2000);
  EXPECT_EQ(RunCircleBenchmark(2001, 3).targets, 2001);
  EXPECT_TRUE(IsPositiveTime(SecondsToSortDoubles(1000, /*seed=*/1)));
}

TEST(AssignBenchmarkTest, CertifiesEveryRowOfTheNearestFamily) {
  AssignerRegistry assigners;
  plugins::RegisterBuiltinAssigners(assigners);
  // 30 targets, 60 sensors, every pair of a target's 5 nearest: 10 a target.
  AssignBenchmarkOptions options;
  options.targets = 30;
  options.nearest = 5;
  options.assigners = {"greedy", "lagrangian"};
  const AssignBenchmarkResult result = RunAssignBenchmark(options, assigners);
  EXPECT_FALSE(result.processor.empty());
  EXPECT_EQ(result.sensors, 60);
  EXPECT_EQ(result.targets, 30);
  EXPECT_EQ(result.candidates, 300);
  ASSERT_EQ(result.rows.size(), 2u);
  for (const AssignBenchmarkRow& row : result.rows) {
    SCOPED_TRACE(row.assigner);
    EXPECT_EQ(row.status, SolveStatus::kSolved);
    ASSERT_TRUE(row.upper_bound && row.lower_bound && row.gap);
    EXPECT_LE(row.num_tracks, *row.upper_bound);
    EXPECT_GE(*row.gap, 0.0);
  }
  // lagrangian is never behind greedy: more tracks, or as many with no
  // more error.
  const AssignBenchmarkRow &greedy = result.rows[0], &lagrangian = result.rows[1];
  EXPECT_GE(lagrangian.num_tracks, greedy.num_tracks);
  if (lagrangian.num_tracks == greedy.num_tracks) {
    EXPECT_LE(lagrangian.total_error, greedy.total_error * (1 + 1e-12));
  }
  options.assigners = {"no-such"};
  EXPECT_THROW(RunAssignBenchmark(options, assigners), InputError);
}

}  // namespace
}  // namespace foa::bench
