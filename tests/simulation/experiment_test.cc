// The paper's tracking experiments (foa/simulation/experiment.h): the
// statistics on a known series, hand-computed assignments, noise-free runs,
// reproducibility and common random numbers, the proven bounds of the
// reassigning strategies on the estimates they saw (Theorem 7 and
// Theorem 16), the scenario files and their located errors, the outputs.
#include "foa/simulation/experiment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/io/text_file.h"
#include "foa/plugins/circle/circle_assignment.h"
#include "foa/plugins/exact/exact_assigner.h"
#include "foa/plugins/metrics/range_gdop_metric.h"
#include "foa/plugins/metrics/stereo_metric.h"
#include "foa/simulation/circle_experiment.h"
#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/line_experiment.h"
#include "foa/simulation/region.h"
#include "foa/simulation/replay_page.h"
#include "foa/valid_track_builder.h"
#include "replay_reader.h"

namespace foa::simulation {
namespace {

const StrategyOutcome& Find(const ExperimentResult& result, const std::string& name) {
  for (const StrategyOutcome& strategy : result.strategies) {
    if (strategy.name == name) return strategy;
  }
  throw std::runtime_error("no strategy " + name);
}
// The outcome lives in the result: a temporary result would leave the
// reference dangling, so Find(RunLineExperiment(...), ...) does not compile.
const StrategyOutcome& Find(ExperimentResult&& result, const std::string& name) = delete;

std::string ShippedScenario(const std::string& name) {
  return io::ReadTextFile(std::string(FOA_TEST_DATA_DIR) + "/../../scenarios/" + name);
}

// The what() of the InputError `parse` throws, or "" when it throws none.
template <typename Parse>
std::string ErrorOf(Parse parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

LineScenario ShortLine(int steps) {
  LineScenario scenario;
  scenario.steps = steps;
  return scenario;
}

CircleScenario ShortCircle(int steps) {
  CircleScenario scenario;
  scenario.steps = steps;
  return scenario;
}

TEST(ComputeStatistics, MeanAndPopulationVarianceOfAKnownSeries) {
  // {1, 2, 3, 4}: mean 10 / 4 = 2.5; squared deviations 2.25, 0.25, 0.25,
  // 2.25 sum to 5, over the count 4: 1.25.
  const std::vector<double> series = {1, 2, 3, 4};
  const ErrorStatistics statistics = ComputeStatistics(series);
  EXPECT_DOUBLE_EQ(statistics.mean, 2.5);
  EXPECT_DOUBLE_EQ(statistics.variance, 1.25);
  // A constant series far from 0 has variance 0 exactly: its sums are exact
  // (multiples of 0.5 below 2^52), so the mean is the value and every
  // deviation 0, where sum x^2 - n mean^2 would round ((1e8 + 0.5)^2 needs
  // 55 bits).
  const std::vector<double> constant(1000, 1e8 + 0.5);
  EXPECT_EQ(ComputeStatistics(constant).variance, 0.0);
  const ErrorStatistics empty = ComputeStatistics(std::vector<double>{});
  EXPECT_EQ(empty.mean, 0.0);
  EXPECT_EQ(empty.variance, 0.0);
}

TEST(ExperimentOutcome, FiguresFollowFromTheRecords) {
  const ExperimentResult result = RunLineExperiment(ShortLine(200));
  ASSERT_EQ(result.strategies.size(), 3u);
  for (const StrategyOutcome& strategy : result.strategies) {
    long long reassignments = 0;
    long long fallbacks = 0;
    for (int step = 0; step < result.steps; ++step) {
      double sum = 0.0;
      int changed = 0;
      for (int target = 0; target < result.num_targets; ++target) {
        const TargetStep& record = strategy.record(step, target);
        // The squared error is against the truth of the step.
        EXPECT_DOUBLE_EQ(record.squared_error,
                         (record.estimate - result.truth.position(step, target)).squaredNorm());
        sum += record.squared_error;
        fallbacks += record.fallback;
        if (step > 0 && !(record.pair == strategy.record(step - 1, target).pair)) ++changed;
      }
      EXPECT_DOUBLE_EQ(strategy.squared_errors[step], sum / result.num_targets);
      EXPECT_EQ(strategy.reassignments_per_step[step], changed);
      reassignments += changed;
    }
    EXPECT_EQ(strategy.reassignments, reassignments) << strategy.name;
    EXPECT_EQ(strategy.fallbacks, fallbacks) << strategy.name;
    const ErrorStatistics statistics = ComputeStatistics(strategy.squared_errors);
    EXPECT_EQ(strategy.statistics.mean, statistics.mean);
    EXPECT_EQ(strategy.statistics.variance, statistics.variance);
  }
  EXPECT_EQ(result.possible_reassignments(), 199 * 5);
}

TEST(ExperimentOutcome, EveryStepIsADisjointAssignmentOfEveryTarget) {
  // Each step, in every strategy of both experiments: every target has a
  // pair of two different sensors, and no sensor serves two targets.
  for (const ExperimentResult& result :
       {RunLineExperiment(ShortLine(150)), RunCircleExperiment(ShortCircle(150))}) {
    const int sensors = result.experiment == "line" ? 10 : 16;
    for (const StrategyOutcome& strategy : result.strategies) {
      for (int step = 0; step < result.steps; ++step) {
        std::vector<int> uses(sensors, 0);
        for (int target = 0; target < result.num_targets; ++target) {
          const SensorPair& pair = strategy.record(step, target).pair;
          ASSERT_TRUE(pair.tracked()) << strategy.name << " step " << step;
          ASSERT_TRUE(0 <= pair.sensor_a && pair.sensor_a < pair.sensor_b &&
                      pair.sensor_b < sensors);
          ++uses[pair.sensor_a];
          ++uses[pair.sensor_b];
        }
        EXPECT_LE(*std::max_element(uses.begin(), uses.end()), 1)
            << result.experiment << " " << strategy.name << " step " << step;
      }
    }
  }
}

// Cameras at x = 0, 1, 3, 7; two motionless targets at depths 1 and 5.
LineScenario TwoTargetLine() {
  LineScenario scenario;
  scenario.steps = 20;
  scenario.camera_x = {0, 1, 3, 7};
  scenario.bearing_sigma_deg = 0;
  scenario.num_targets = 2;
  scenario.region_min = Vec2(0, 0.5);
  scenario.region_max = Vec2(7, 6);
  scenario.step_sigma = 0;
  scenario.starts = {Vec2(2, 1), Vec2(4, 5)};
  return scenario;
}

TEST(LineExperiment, TwoTargetsTakeTheHandComputedPairs) {
  // The three pairings of the four cameras, the deeper target (Z = 5) on
  // the longer baseline (Lemma 4), in sum of Z / b:
  //   (0,1) b 1 + (3,7) b 4:  5/4 + 1/1 = 2.25
  //   (0,3) b 3 + (1,7) b 6:  5/6 + 1/3 = 1.17   <- the optimum, and Table 1's c_i with c_(2+i)
  //   (0,7) b 7 + (1,3) b 2:  5/7 + 1/2 = 1.21   <- line-greedy's nested pairs
  // Sensors by index: x = 0, 1, 3, 7 are sensors 0, 1, 2, 3.
  const ExperimentResult result = RunLineExperiment(TwoTargetLine());
  for (int step = 0; step < result.steps; ++step) {
    EXPECT_EQ(Find(result, "static").record(step, 0).pair, (SensorPair{0, 2}));
    EXPECT_EQ(Find(result, "static").record(step, 1).pair, (SensorPair{1, 3}));
    EXPECT_EQ(Find(result, "line-2approx").record(step, 0).pair, (SensorPair{0, 2}));
    EXPECT_EQ(Find(result, "line-2approx").record(step, 1).pair, (SensorPair{1, 3}));
    EXPECT_EQ(Find(result, "greedy").record(step, 0).pair, (SensorPair{1, 2}));
    EXPECT_EQ(Find(result, "greedy").record(step, 1).pair, (SensorPair{0, 3}));
  }
  for (const StrategyOutcome& strategy : result.strategies) {
    EXPECT_EQ(strategy.reassignments, 0) << strategy.name;
  }

  // Table 3's greedy takes the least Z / b first: the shallow target on the
  // widest pair, 1/7, leaving x = 1, 3 (b 2) to the deep one: 5/2.
  LineScenario table3 = TwoTargetLine();
  table3.greedy = LineScenario::Greedy::kGreedy;
  const ExperimentResult table3_result = RunLineExperiment(table3);
  const StrategyOutcome& greedy = Find(table3_result, "greedy");
  EXPECT_EQ(greedy.record(0, 0).pair, (SensorPair{0, 3}));
  EXPECT_EQ(greedy.record(0, 1).pair, (SensorPair{1, 2}));
}

TEST(LineExperiment, ExactBearingsTriangulateExactly) {
  LineScenario scenario = ShortLine(300);
  scenario.bearing_sigma_deg = 0;
  const ExperimentResult result = RunLineExperiment(scenario);
  for (const StrategyOutcome& strategy : result.strategies) {
    // Rounding only: positions of about 100 m to 1e-13 relative.
    EXPECT_LT(strategy.statistics.mean, 1e-18) << strategy.name;
    EXPECT_EQ(strategy.fallbacks, 0) << strategy.name;
  }
  EXPECT_EQ(Find(result, "static").reassignments, 0);
}

// 5e-324 degrees is 0 radians in a double: the cameras once declared a
// sigma of 0 to the triangulation, a broken precondition (exit 1). Below
// the smallest radian the bearings are exact, as with sigma_deg 0.
TEST(LineExperiment, ABearingSigmaBelowTheSmallestRadianIsExact) {
  LineScenario tiny = ShortLine(50);
  tiny.bearing_sigma_deg = 5e-324;
  LineScenario exact = tiny;
  exact.bearing_sigma_deg = 0;
  const ExperimentResult tiny_result = RunLineExperiment(tiny);
  const ExperimentResult exact_result = RunLineExperiment(exact);
  ASSERT_EQ(tiny_result.strategies.size(), exact_result.strategies.size());
  for (std::size_t s = 0; s < tiny_result.strategies.size(); ++s) {
    EXPECT_EQ(tiny_result.strategies[s].squared_errors, exact_result.strategies[s].squared_errors)
        << tiny_result.strategies[s].name;
  }
}

TEST(LineExperiment, DegenerateTriangulationsKeepThePreviousEstimate) {
  // 40 degrees of bearing noise: many ray pairs cross behind a camera or
  // not at all. Those steps keep the previous estimate; nothing is NaN.
  LineScenario scenario = ShortLine(300);
  scenario.bearing_sigma_deg = 40;
  const ExperimentResult result = RunLineExperiment(scenario);
  for (const StrategyOutcome& strategy : result.strategies) {
    EXPECT_GT(strategy.fallbacks, 0) << strategy.name;
    EXPECT_TRUE(std::isfinite(strategy.statistics.mean)) << strategy.name;
    EXPECT_TRUE(std::isfinite(strategy.statistics.variance)) << strategy.name;
    EXPECT_TRUE(std::all_of(strategy.squared_errors.begin(), strategy.squared_errors.end(),
                            [](double value) { return std::isfinite(value); }))
        << strategy.name;
    for (int step = 0; step < result.steps; ++step) {
      for (int target = 0; target < result.num_targets; ++target) {
        const TargetStep& record = strategy.record(step, target);
        ASSERT_TRUE(record.estimate.allFinite());
        if (record.fallback) {
          const Vec2 previous = step > 0 ? strategy.record(step - 1, target).estimate
                                         : result.truth.position(0, target);
          EXPECT_EQ(record.estimate, previous);
        }
      }
    }
  }
}

TEST(LineExperiment, SameSeedSameNumbersOtherSeedOtherNumbers) {
  const LineScenario scenario = ShortLine(200);
  const ExperimentResult first = RunLineExperiment(scenario);
  const ExperimentResult again = RunLineExperiment(scenario);
  EXPECT_EQ(ExperimentJson(first), ExperimentJson(again));
  for (std::size_t s = 0; s < first.strategies.size(); ++s) {
    EXPECT_EQ(first.strategies[s].squared_errors, again.strategies[s].squared_errors);
  }
  LineScenario other = scenario;
  other.seed = 2;
  const ExperimentResult different = RunLineExperiment(other);
  for (std::size_t s = 0; s < first.strategies.size(); ++s) {
    EXPECT_NE(first.strategies[s].statistics.mean, different.strategies[s].statistics.mean);
  }
}

TEST(LineExperiment, StrategiesOnTheSamePairSeeTheSameNoise) {
  // The line's estimates depend only on the step's pair and noise (no
  // filter), so wherever two strategies chose the same pair for a target,
  // its squared error is the same to the bit; elsewhere it differs.
  const ExperimentResult result = RunLineExperiment(ShortLine(300));
  int same = 0;
  int different = 0;
  for (std::size_t i = 0; i < result.strategies.size(); ++i) {
    for (std::size_t j = i + 1; j < result.strategies.size(); ++j) {
      for (int step = 0; step < result.steps; ++step) {
        for (int target = 0; target < result.num_targets; ++target) {
          const TargetStep& a = result.strategies[i].record(step, target);
          const TargetStep& b = result.strategies[j].record(step, target);
          if (a.pair == b.pair && !a.fallback && !b.fallback) {
            EXPECT_EQ(a.squared_error, b.squared_error);
            ++same;
          } else if (!(a.pair == b.pair)) {
            different += a.squared_error != b.squared_error;
          }
        }
      }
    }
  }
  EXPECT_GT(same, 100);
  EXPECT_GT(different, 100);
}

TEST(LineExperiment, TwoApproxIsWithinTwiceTheOptimumOnItsEstimates) {
  // Theorem 7: on the estimates each step was assigned on, line-2approx's
  // sum of Z / b is at most twice the exact optimum's on the same estimates.
  const ExperimentResult result = RunLineExperiment(ShortLine(80));
  const LineScenario scenario = ShortLine(80);
  const Scene scene = LineScene(scenario);
  const plugins::StereoMetric metric(1);
  const plugins::ExactAssigner exact;
  const StrategyOutcome& two_approx = Find(result, "line-2approx");
  double worst = 0.0;
  for (int step = 0; step < result.steps; ++step) {
    std::vector<TargetBelief> beliefs(result.num_targets);
    double ours = 0.0;
    for (int target = 0; target < result.num_targets; ++target) {
      const TargetStep& record = two_approx.record(step, target);
      beliefs[target].mean = record.assigned_on;
      ASSERT_TRUE(record.pair.tracked());
    }
    for (int target = 0; target < result.num_targets; ++target) {
      const SensorPair& pair = two_approx.record(step, target).pair;
      ours += PairError(metric, scene, beliefs[target], pair.sensor_a, pair.sensor_b);
    }
    const CandidateSet candidates = ValidTrackBuilder().Build(scene, beliefs, metric);
    const AssignmentResult optimum =
        exact.Solve({.candidates = candidates, .objective = Objective::kMinError});
    ASSERT_EQ(optimum.num_tracks, result.num_targets);
    ASSERT_GT(optimum.total_error, 0.0);
    worst = std::max(worst, ours / optimum.total_error);
  }
  std::printf("worst line-2approx / optimum sum of Z / b over %d steps: %.4f\n", result.steps,
              worst);
  EXPECT_LE(worst, 2.0 + 1e-9);
  EXPECT_GE(worst, 1.0 - 1e-9);
}

TEST(CircleExperiment, ExactMeasurementsOfMotionlessRobotsKeepThemExact) {
  // No noise anywhere and robots that stand still: the filters start at the
  // truth with zero covariance, so the gain is zero and every estimate stays
  // exactly on the truth.
  CircleScenario scenario = ShortCircle(50);
  scenario.range_sigma = 0;
  scenario.odometry_sigma = 0;
  scenario.initial_sigma = 0;
  scenario.speed = 0;
  scenario.acceleration_noise = 0;
  const ExperimentResult result = RunCircleExperiment(scenario);
  for (const StrategyOutcome& strategy : result.strategies) {
    EXPECT_EQ(strategy.statistics.mean, 0.0) << strategy.name;
    EXPECT_EQ(strategy.fallbacks, 0) << strategy.name;
  }
}

TEST(CircleExperiment, ExactRangesPullTheFiltersOntoTheTruth) {
  // Exact ranges and odometry, filters that start 1 m off: each update
  // moves the estimate onto the two range circles; after 200 steps the
  // squared error is a small fraction of the initial ~2 m^2 (2 sigma^2).
  CircleScenario scenario = ShortCircle(200);
  scenario.range_sigma = 0;
  scenario.odometry_sigma = 0;
  const ExperimentResult result = RunCircleExperiment(scenario);
  for (const StrategyOutcome& strategy : result.strategies) {
    EXPECT_LT(strategy.squared_errors.back(), 0.01 * strategy.squared_errors.front())
        << strategy.name;
  }
}

TEST(CircleExperiment, StaticKeepsItsPairsAndEveryStrategyStartsFromTheOptimum) {
  const ExperimentResult result = RunCircleExperiment(ShortCircle(300));
  const StrategyOutcome& fixed = Find(result, "static");
  EXPECT_EQ(fixed.reassignments, 0);
  for (int target = 0; target < result.num_targets; ++target) {
    for (const StrategyOutcome& strategy : result.strategies) {
      // Step 0: the same exact assignment on the same filters and the same
      // noise (common random numbers) in every strategy.
      EXPECT_EQ(strategy.record(0, target).pair, fixed.record(0, target).pair);
      EXPECT_EQ(strategy.record(0, target).squared_error, fixed.record(0, target).squared_error);
    }
  }
  // Step 0 is the least total GDOP over all assignments on the filters'
  // starting means.
  const CircleScenario scenario = ShortCircle(300);
  const Scene scene = CircleScene(scenario);
  const plugins::RangeGdopMetric metric;
  std::vector<TargetBelief> beliefs(result.num_targets);
  double ours = 0.0;
  for (int target = 0; target < result.num_targets; ++target) {
    beliefs[target].mean = fixed.record(0, target).assigned_on;
  }
  for (int target = 0; target < result.num_targets; ++target) {
    const SensorPair& pair = fixed.record(0, target).pair;
    ours += PairError(metric, scene, beliefs[target], pair.sensor_a, pair.sensor_b);
  }
  const CandidateSet candidates = ValidTrackBuilder().Build(scene, beliefs, metric);
  const AssignmentResult optimum =
      plugins::ExactAssigner().Solve({.candidates = candidates, .objective = Objective::kMinError});
  EXPECT_NEAR(ours, optimum.total_error, 1e-6 * optimum.total_error);
}

TEST(CircleExperiment, CircleOneFortyTwoStaysInItsGroupsWithinSqrtTwo) {
  // From step 1 every robot's pair is a quarter-turn pair of its group (the
  // four sensors it started with, shared with one other robot), and — the
  // estimates being inside the circle — its GDOP on the estimate the step
  // was assigned on is at most 1 / sin(3 pi / 4) = sqrt 2 (Theorem 16).
  const CircleScenario scenario = ShortCircle(400);
  const ExperimentResult result = RunCircleExperiment(scenario);
  const Scene scene = CircleScene(scenario);
  const plugins::RangeGdopMetric metric;
  const StrategyOutcome& circle = Find(result, "circle-1.42");
  const int quarter = scenario.num_sensors / 4;
  std::vector<int> group_of(result.num_targets, -1);
  std::vector<int> members(quarter, 0);
  double worst = 0.0;
  for (int step = 1; step < result.steps; ++step) {
    for (int target = 0; target < result.num_targets; ++target) {
      const TargetStep& record = circle.record(step, target);
      ASSERT_TRUE(record.pair.tracked());
      const int gap = record.pair.sensor_b - record.pair.sensor_a;
      EXPECT_TRUE(gap == quarter || gap == 3 * quarter) << "step " << step;
      const int group = record.pair.sensor_a % quarter;
      if (step == 1) {
        group_of[target] = group;
        ++members[group];
      }
      EXPECT_EQ(group, group_of[target]) << "step " << step << ", target " << target;
      ASSERT_LT(record.assigned_on.norm(), scenario.radius);
      TargetBelief belief;
      belief.mean = record.assigned_on;
      worst = std::max(
          worst, PairError(metric, scene, belief, record.pair.sensor_a, record.pair.sensor_b));
    }
  }
  for (int group = 0; group < quarter; ++group) EXPECT_EQ(members[group], 2);
  // The warm start: a group changes pairs only when, under its previous
  // pairs, one of its robots has become defective (GDOP above sqrt 2).
  const auto gdop = [&](const SensorPair& pair, const Vec2& at) {
    TargetBelief belief;
    belief.mean = at;
    return PairError(metric, scene, belief, pair.sensor_a, pair.sensor_b);
  };
  int changes = 0;
  for (int step = 2; step < result.steps; ++step) {
    for (int target = 0; target < result.num_targets; ++target) {
      if (circle.record(step, target).pair == circle.record(step - 1, target).pair) continue;
      ++changes;
      double previous_worst = 0.0;
      for (int member = 0; member < result.num_targets; ++member) {
        if (group_of[member] != group_of[target]) continue;
        previous_worst = std::max(previous_worst, gdop(circle.record(step - 1, member).pair,
                                                       circle.record(step, member).assigned_on));
      }
      EXPECT_GT(previous_worst, 1.0 / plugins::kGoodSine - 1e-12)
          << "step " << step << ", target " << target;
    }
  }
  EXPECT_GT(changes, 0);
  std::printf("worst circle-1.42 GDOP over %d steps: %.4f (bound sqrt 2 = 1.4142)\n", result.steps,
              worst);
  EXPECT_LE(worst, 1.0 / plugins::kGoodSine + 1e-9);
  EXPECT_LT(circle.reassignments, Find(result, "greedy").reassignments);
}

TEST(CircleExperiment, FiltersStartingFarOutsideStayFinite) {
  // The filters start 10 km off (initial_sigma 1e4 m, covariance 1e8 m^2),
  // far outside the circle, where the ranges linearise badly: the figures
  // are huge at first but finite, and the JSON carries numbers, not nulls.
  CircleScenario scenario = ShortCircle(100);
  scenario.initial_sigma = 1e4;
  const ExperimentResult result = RunCircleExperiment(scenario);
  const nlohmann::json json = nlohmann::json::parse(ExperimentJson(result));
  for (const StrategyOutcome& strategy : result.strategies) {
    EXPECT_TRUE(std::all_of(strategy.squared_errors.begin(), strategy.squared_errors.end(),
                            [](double value) { return std::isfinite(value); }))
        << strategy.name;
    // The start: about 2 sigma^2 = 2e8 m^2 off, far above the 1 m^2 of
    // the default start.
    EXPECT_GT(strategy.squared_errors.front(), 1e4) << strategy.name;
    EXPECT_TRUE(json["strategies"][strategy.name]["mse"].is_number()) << strategy.name;
    EXPECT_TRUE(json["strategies"][strategy.name]["variance"].is_number()) << strategy.name;
    // A fallback (no range fused) leaves the prediction the step was
    // assigned on.
    for (int step = 0; step < result.steps; ++step) {
      for (int robot = 0; robot < result.num_targets; ++robot) {
        const TargetStep& record = strategy.record(step, robot);
        if (record.fallback) {
          EXPECT_EQ(record.estimate, record.assigned_on);
        }
      }
    }
  }
}

TEST(CircleExperiment, CircleOneFortyTwoKeepsItsPairsWhileAnEstimateIsOutside) {
  // Filters 10 km off: the estimates start far outside the circle, where
  // the circle-1.42 assigner refuses to run (its precondition); those steps
  // keep the pairs of the step before, and once every estimate is back
  // inside it assigns quarter-turn pairs again.
  CircleScenario scenario = ShortCircle(100);
  scenario.initial_sigma = 1e4;
  const ExperimentResult result = RunCircleExperiment(scenario);
  const StrategyOutcome& circle = Find(result, "circle-1.42");
  const int quarter = scenario.num_sensors / 4;
  int outside_steps = 0;
  int inside_steps = 0;
  for (int step = 1; step < result.steps; ++step) {
    bool outside = false;
    for (int robot = 0; robot < result.num_targets; ++robot) {
      outside = outside || circle.record(step, robot).assigned_on.norm() > scenario.radius;
    }
    outside_steps += outside;
    inside_steps += !outside;
    for (int robot = 0; robot < result.num_targets; ++robot) {
      const SensorPair& pair = circle.record(step, robot).pair;
      if (outside) {
        EXPECT_EQ(pair, circle.record(step - 1, robot).pair) << "step " << step;
      } else {
        const int gap = pair.sensor_b - pair.sensor_a;
        EXPECT_TRUE(gap == quarter || gap == 3 * quarter) << "step " << step;
      }
    }
  }
  EXPECT_GT(outside_steps, 0);
  EXPECT_GT(inside_steps, 0);
}

TEST(CircleExperiment, SameSeedSameNumbersOtherSeedOtherNumbers) {
  const CircleScenario scenario = ShortCircle(150);
  const ExperimentResult first = RunCircleExperiment(scenario);
  EXPECT_EQ(ExperimentJson(first), ExperimentJson(RunCircleExperiment(scenario)));
  CircleScenario other = scenario;
  other.seed = 7;
  const ExperimentResult different = RunCircleExperiment(other);
  for (std::size_t s = 0; s < first.strategies.size(); ++s) {
    EXPECT_NE(first.strategies[s].statistics.mean, different.strategies[s].statistics.mean);
  }
}

TEST(ExperimentScenarios, ShippedFilesAreTheBuiltInDefaults) {
  EXPECT_TRUE(ParseLineScenario(ShippedScenario("line.yaml"), "line.yaml") == LineScenario{});
  EXPECT_TRUE(ParseCircleScenario(ShippedScenario("circle.yaml"), "circle.yaml") ==
              CircleScenario{});
  // And an empty map changes nothing: every key is optional.
  EXPECT_TRUE(ParseLineScenario("{}", "empty.yaml") == LineScenario{});
  EXPECT_TRUE(ParseCircleScenario("{}", "empty.yaml") == CircleScenario{});
}

TEST(ExperimentScenarios, KeysOverrideTheDefaults) {
  const LineScenario line = ParseLineScenario(
      "steps: 30\n"
      "targets:\n"
      "  start: [[10, 20], [50, 60]]\n"
      "greedy: greedy\n",
      "line.yaml");
  EXPECT_EQ(line.steps, 30);
  EXPECT_EQ(line.num_targets, 2);  // set by the start list
  ASSERT_EQ(line.starts.size(), 2u);
  EXPECT_EQ(line.starts[1], Vec2(50, 60));
  EXPECT_EQ(line.greedy, LineScenario::Greedy::kGreedy);
  const CircleScenario circle = ParseCircleScenario(
      "sensors: {count: 8, radius: 20}\nrobots: {count: 3, region_radius: 15}\n", "circle.yaml");
  EXPECT_EQ(circle.num_sensors, 8);
  EXPECT_EQ(circle.num_robots, 3);
  EXPECT_EQ(circle.radius, 20.0);
  EXPECT_EQ(circle.region_radius, 15.0);
  EXPECT_EQ(RunCircleExperiment([&] {
              CircleScenario short_run = circle;
              short_run.steps = 20;
              return short_run;
            }())
                .num_targets,
            3);
}

TEST(ExperimentScenarios, RandomStartsAreKeyedByAttemptAndAxis) {
  // The published figures rest on these starts: target t's start is the
  // region's UniformPoint from the seed's uniforms keyed (attempt, start
  // stream -2, t, axis), a box directly and the circle's disc by rejection
  // from its bounding square.
  const CommonRandomNumbers random(1);
  const auto expected = [&random](const Region& region, int target) {
    return region.UniformPoint([&random, target](int attempt, int axis) {
      return random.Uniform(attempt, -2, target, axis);
    });
  };
  const LineScenario line = ShortLine(1);
  const ExperimentResult line_result = RunLineExperiment(line);
  const CircleScenario circle = ShortCircle(1);
  const ExperimentResult circle_result = RunCircleExperiment(circle);
  const Region box = Region::Box(line.region_min, line.region_max);
  const Region disc = Region::Circle(Vec2::Zero(), circle.region_radius);
  for (int target = 0; target < line_result.num_targets; ++target) {
    EXPECT_EQ(line_result.truth.position(0, target), expected(box, target)) << target;
  }
  for (int robot = 0; robot < circle_result.num_targets; ++robot) {
    const Vec2 start = circle_result.truth.position(0, robot);
    EXPECT_EQ(start, expected(disc, robot)) << robot;
    EXPECT_LE(start.norm(), circle.region_radius);
  }
}

TEST(ExperimentScenarios, SeedsCoverTheWholeUnsignedRange) {
  // 2^64 - 1 = 18446744073709551615 and 2^63 - 1 (the largest signed one)
  // both read back exactly; 2^64 is one past the end.
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(ParseLineScenario("seed: 18446744073709551615\n", "line.yaml").seed, kMax);
  EXPECT_EQ(ParseCircleScenario("seed: 18446744073709551615\n", "circle.yaml").seed, kMax);
  EXPECT_EQ(ParseLineScenario("seed: 9223372036854775807\n", "line.yaml").seed,
            static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  EXPECT_EQ(ParseLineScenario("seed: 0\n", "line.yaml").seed, 0u);
  const std::string past =
      ErrorOf([] { ParseLineScenario("seed: 18446744073709551616\n", "line.yaml"); });
  EXPECT_EQ(past.rfind("line.yaml:1: /seed: ", 0), 0u) << past;
  const std::string negative = ErrorOf([] { ParseCircleScenario("seed: -1\n", "circle.yaml"); });
  EXPECT_EQ(negative.rfind("circle.yaml:1: /seed: ", 0), 0u) << negative;
  // And a run on the largest seed is as reproducible as any other.
  LineScenario scenario = ShortLine(20);
  scenario.seed = kMax;
  const ExperimentResult result = RunLineExperiment(scenario);
  EXPECT_EQ(result.seed, kMax);
  EXPECT_EQ(ExperimentJson(result), ExperimentJson(RunLineExperiment(scenario)));
  EXPECT_NE(ExperimentJson(result).find("\"seed\":18446744073709551615"), std::string::npos);
}

TEST(ExperimentScenarios, ErrorsNameTheFileTheLineAndTheField) {
  const auto line = [](const std::string& text) {
    return ErrorOf([&] { ParseLineScenario(text, "line.yaml"); });
  };
  const auto circle = [](const std::string& text) {
    return ErrorOf([&] { ParseCircleScenario(text, "circle.yaml"); });
  };
  EXPECT_EQ(line("steps: 10\ntargets:\n  colour: red\n")
                .rfind("line.yaml:3: /targets/colour: unknown field 'colour'", 0),
            0u)
      << line("steps: 10\ntargets:\n  colour: red\n");
  EXPECT_EQ(line("steps: 0\n").rfind("line.yaml:1: /steps: must be in [1, 1000000], got 0", 0), 0u);
  EXPECT_EQ(line("cameras:\n  x: [0, 5, 5, 9]\n").rfind("line.yaml:2: /cameras/x/2: ", 0), 0u);
  // Four cameras cannot serve the default five targets.
  EXPECT_EQ(line("cameras:\n  x: [0, 5, 7, 9]\n").rfind("line.yaml:2: /cameras/x: ", 0), 0u);
  EXPECT_EQ(line("targets:\n  count: 6\n").rfind("line.yaml:2: /targets/count: ", 0), 0u);
  EXPECT_EQ(line("targets:\n  region: {min: [0, 0], max: [9, 9]}\n")
                .rfind("line.yaml:2: /targets/region/min: ", 0),
            0u);
  EXPECT_EQ(line("targets:\n  count: 2\n  start:\n    - [1, 20]\n    - [1, 200]\n")
                .rfind("line.yaml:5: /targets/start/1: must lie inside the region", 0),
            0u);
  EXPECT_EQ(line("greedy: fastest\n").rfind("line.yaml:1: /greedy: must be one of", 0), 0u);
  EXPECT_EQ(line("steps: [1\n").rfind("line.yaml:", 0), 0u);
  EXPECT_EQ(circle("sensors:\n  count: 15\n")
                .rfind("circle.yaml:2: /sensors/count: must be a "
                       "multiple of 4",
                       0),
            0u);
  EXPECT_EQ(circle("robots:\n  count: 9\n").rfind("circle.yaml:2: /robots/count: ", 0), 0u);
  EXPECT_EQ(
      circle("robots:\n  region_radius: 50\n").rfind("circle.yaml:2: /robots/region_radius: ", 0),
      0u);
  EXPECT_EQ(circle("sensors:\n  radius: 40\n").rfind("circle.yaml:2: /sensors/radius: ", 0), 0u);
  EXPECT_EQ(circle("odometry_sigma: -1\n").rfind("circle.yaml:1: /odometry_sigma: ", 0), 0u);
  EXPECT_EQ(
      ErrorOf([] { LoadLineScenario("no-such-dir/line.yaml"); }).rfind("no-such-dir/line.yaml", 0),
      0u);
}

TEST(RunExperiment, OverridesAndUnknownNames) {
  ExperimentRequest request;
  request.experiment = "line";
  request.steps = 40;
  request.seed = 9;
  std::vector<long long> progress;
  request.progress = [&progress](long long done, long long total) {
    EXPECT_EQ(total, 40);
    progress.push_back(done);
  };
  const ExperimentResult result = RunExperiment(request);
  EXPECT_EQ(result.steps, 40);
  EXPECT_EQ(result.seed, 9u);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back(), 40);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_LE(progress.size(), 41u);

  request.steps = 0;
  EXPECT_EQ(ErrorOf([&] { RunExperiment(request); }).rfind("command line: --steps: ", 0), 0u);
  request.steps.reset();
  request.experiment = "square";
  EXPECT_NE(ErrorOf([&] { RunExperiment(request); }).find("unknown experiment 'square'"),
            std::string::npos);
}

TEST(RunExperiment, StrategiesAreTheNamedOnesInOrderAndAnyAssignerJoins) {
  ExperimentRequest request;
  request.experiment = "circle";
  request.steps = 60;
  const ExperimentResult paper = RunExperiment(request);
  request.strategies.names = {"lagrangian", "static", "exact"};
  const ExperimentResult chosen = RunExperiment(request);
  ASSERT_EQ(chosen.strategies.size(), 3u);
  EXPECT_EQ(chosen.strategies[0].name, "lagrangian");
  EXPECT_EQ(chosen.strategies[1].name, "static");
  EXPECT_EQ(chosen.strategies[2].name, "exact");
  // A strategy's numbers do not depend on the others run beside it (common
  // random numbers): static is the same, bit for bit.
  EXPECT_EQ(Find(chosen, "static").squared_errors, Find(paper, "static").squared_errors);
  // exact reassigns each step to the least GDOP on its estimates; it starts,
  // like every strategy, from the exact optimum, so step 0 agrees.
  for (int target = 0; target < chosen.num_targets; ++target) {
    EXPECT_EQ(Find(chosen, "exact").record(0, target).pair,
              Find(paper, "static").record(0, target).pair);
  }
  EXPECT_GT(Find(chosen, "exact").reassignments, 0);
}

TEST(RunExperiment, ASwitchCostKeepsPairs) {
  ExperimentRequest request;
  request.experiment = "circle";
  request.steps = 200;
  request.strategies.names = {"exact"};
  const long long free = RunExperiment(request).strategies[0].reassignments;
  request.strategies.switch_cost = 0.5;
  const long long costly = RunExperiment(request).strategies[0].reassignments;
  EXPECT_LT(costly, free / 10) << "a switch costs more than most changes gain";
  // Keeping all eight pairs keeps the most tracks, and a switch cost above
  // any error saved makes exact keep them: no reassignment at all.
  request.strategies.switch_cost = 1e6;
  EXPECT_EQ(RunExperiment(request).strategies[0].reassignments, 0);
  request.strategies.switch_cost = -1;
  EXPECT_EQ(ErrorOf([&] { RunExperiment(request); }).rfind("command line: --switch-cost: ", 0), 0u);
  // line-greedy reads the geometry, not the errors: it cannot weigh a switch.
  request.experiment = "line";
  request.strategies = {.names = {"line-greedy"}, .switch_cost = 1.0};
  EXPECT_NE(ErrorOf([&] { RunExperiment(request); }).find("switch cost"), std::string::npos);
}

TEST(RunExperiment, BadStrategiesFailBeforeAnythingRuns) {
  ExperimentRequest request;
  request.experiment = "circle";
  request.steps = 20;
  bool ran = false;
  request.progress = [&ran](long long, long long) { ran = true; };
  const auto error = [&](std::vector<std::string> names) {
    request.strategies.names = std::move(names);
    return ErrorOf([&] { RunExperiment(request); });
  };
  EXPECT_EQ(error({"greedy", "greedy"}), "command line: --strategies: 'greedy' is named twice");
  EXPECT_NE(error({"nope"}).find("unknown strategy 'nope' (known: static, greedy, circle-1.42, "),
            std::string::npos);
  // Cameras on a line are not range sensors on a circle.
  EXPECT_NE(error({"line-2approx"}).find("assigner 'line-2approx' cannot run here: "),
            std::string::npos);
  EXPECT_FALSE(ran);
}

TEST(ExperimentOutput, SummaryCsvAndHistograms) {
  const ExperimentResult result = RunLineExperiment(ShortLine(30));
  const OutputFolder folder = ExperimentOutput(result);
  EXPECT_EQ(folder.names(), (std::vector<std::string>{"summary.json", "errors.csv", "errors.png",
                                                      "errors.svg", "replay.html"}));
  EXPECT_EQ(folder.contents("replay.html"), ReplayHtml(ExperimentReplay(result)));
  EXPECT_EQ(ExperimentOutput(result, /*replay=*/false).names().size(), 4u);
  EXPECT_EQ(folder.contents("summary.json"), ExperimentJson(result));

  const nlohmann::json json = nlohmann::json::parse(folder.contents("summary.json"));
  EXPECT_EQ(json["experiment"], "line");
  EXPECT_EQ(json["steps"], 30);
  EXPECT_EQ(json["seed"], 1);
  for (const StrategyOutcome& strategy : result.strategies) {
    const nlohmann::json& figures = json["strategies"][strategy.name];
    EXPECT_EQ(figures["mse"].get<double>(), strategy.statistics.mean);
    EXPECT_EQ(figures["variance"].get<double>(), strategy.statistics.variance);
    EXPECT_EQ(figures["reassignments"].get<long long>(), strategy.reassignments);
  }

  // A header and one row per step and strategy; the numbers read back.
  const std::string& csv = folder.contents("errors.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 30 * 3);
  EXPECT_EQ(csv.rfind("step,strategy,squared_error,reassignments,fallbacks\n0,static,", 0), 0u);
  const std::string row = "\n7,greedy,";
  const std::size_t at = csv.find(row);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stod(csv.substr(at + row.size())), Find(result, "greedy").squared_errors[7]);

  EXPECT_EQ(folder.contents("errors.png").substr(1, 3), "PNG");
  EXPECT_NE(folder.contents("errors.svg").find("<svg"), std::string::npos);
}

// The replay holds the run: the sensors, and per step and strategy each
// target's pair, its estimate (within the quantisation step) and, as "not
// measured", the fallbacks.
TEST(ExperimentOutput, TheReplayHoldsEveryStrategysPairsAndEstimates) {
  for (const ExperimentResult& result :
       {RunLineExperiment(ShortLine(30)), RunCircleExperiment(ShortCircle(20))}) {
    const std::string bytes = ExperimentReplay(result);
    const ReplayReader replay(bytes);
    const int steps = result.steps, targets = result.num_targets;
    EXPECT_EQ(replay.header["kind"], result.experiment);
    EXPECT_EQ(replay.header["first_step"], 0);
    EXPECT_EQ(replay.header["recorded_steps"], steps);
    EXPECT_EQ(replay.header["sensors"], result.scene.num_sensors());
    EXPECT_EQ(replay.header["metric"], result.metric);
    const std::vector<double> pair_a = replay.Values("pair_a"), pair_b = replay.Values("pair_b"),
                              status = replay.Values("status"),
                              estimate = replay.Values("estimate"), rmse = replay.Values("rmse");
    const std::vector<double> low = replay.header["box"]["low"],
                              high = replay.header["box"]["high"];
    int fallbacks = 0;
    for (std::size_t s = 0; s < result.strategies.size(); ++s) {
      const StrategyOutcome& strategy = result.strategies[s];
      for (int step = 0; step < steps; ++step) {
        EXPECT_FLOAT_EQ(rmse[s * steps + step], std::sqrt(strategy.squared_errors[step]));
        for (int t = 0; t < targets; ++t) {
          const TargetStep& record = strategy.record(step, t);
          const std::size_t slot = (s * steps + step) * targets + t;
          EXPECT_EQ(pair_a[slot], record.pair.sensor_a) << s << " " << step << " " << t;
          EXPECT_EQ(pair_b[slot], record.pair.sensor_b) << s << " " << step << " " << t;
          EXPECT_EQ(status[slot], !record.pair.tracked() ? 5
                                  : record.fallback      ? 4
                                                         : 0)
              << s << " " << step << " " << t;
          fallbacks += record.fallback;
          // Within the quantisation step, or clamped to the box's edge.
          for (int axis = 0; axis < 2; ++axis) {
            const double span = high[axis] - low[axis];
            EXPECT_NEAR(low[axis] + estimate[2 * slot + axis] / 65534 * span,
                        std::clamp(record.estimate[axis], low[axis], high[axis]), span / 65534)
                << s << " " << step << " " << t;
          }
        }
      }
    }
    EXPECT_EQ(fallbacks, [&] {
      long long total = 0;
      for (const StrategyOutcome& strategy : result.strategies) total += strategy.fallbacks;
      return total;
    }());
  }
}

TEST(ExperimentOutput, ANonFiniteFigureIsABrokenInvariantNotANull) {
  // nlohmann would write NaN as null; the writer refuses it instead.
  ExperimentResult result = RunLineExperiment(ShortLine(5));
  EXPECT_NO_THROW(ExperimentJson(result));
  result.strategies[1].statistics.mean = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExperimentJson(result), InvariantError);
  result.strategies[1].statistics.mean = 1.0;
  result.strategies[1].statistics.variance = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ExperimentJson(result), InvariantError);
}

TEST(ExperimentReport, PutsThePapersFiguresBesideOurs) {
  const ExperimentResult result = RunCircleExperiment(ShortCircle(20));
  const std::string report = ExperimentReport(result);
  EXPECT_NE(report.find("3.3.1"), std::string::npos);
  for (const char* paper : {"87.50", "70.90", "68.40", "61241", "2206"}) {
    EXPECT_NE(report.find(paper), std::string::npos) << paper << "\n" << report;
  }
  ASSERT_TRUE(PaperFiguresOf("line", "line-2approx").has_value());
  EXPECT_EQ(PaperFiguresOf("line", "line-2approx")->mse, 2.69);
  EXPECT_FALSE(PaperFiguresOf("line", "circle-1.42").has_value());
}

}  // namespace
}  // namespace foa::simulation
