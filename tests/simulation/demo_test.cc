// Tests of the plane-scattered camera demo (foa/simulation/demo.h): the
// paired design (same seed, same truth, same noise), determinism across
// thread counts, greedy as a floor on the same candidates, an uncovered
// target, range sensors, hand-checkable figures on a tiny scene, progress,
// bad names (with their lines), the memory limit, and the files.
#include "foa/simulation/demo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "foa/input_error.h"
#include "foa/simulation/demo_scenario.h"
#include "foa/simulation/replay_page.h"
#include "replay_reader.h"

namespace foa::simulation {
namespace {

// The scenario with greedy and 2-local only (the default adds lagrangian):
// the tests below pair those two worlds' records.
DemoScenario TwoWorlds(DemoScenario scenario) {
  scenario.strategies = {"greedy", "2-local"};
  return scenario;
}

// Eight scattered cameras, four targets, few particles: a few milliseconds
// a run, with real competition for the cameras. Two worlds, greedy and
// 2-local, whose records the tests pair.
DemoScenario SmallScenario() {
  return TwoWorlds(ParseDemoScenario(R"(
name: small
steps: 25
seed: 7
threshold: 2.0
region: {min: [0, 0], max: [60, 60]}
motion: {model: random-walk, step_sigma: 0.5}
filter: {particles: 200, initial_sigma: 1.0}
scatter_cameras: {count: 8, fov_deg: 180, range: 50, sigma_deg: 1}
occluders:
  - {disc: {center: [30, 30], radius: 4}}
scatter_targets: {count: 4}
)",
                                     "small.yaml"));
}

// The figures that do not depend on timing.
void ExpectSameRecords(const DemoResult& a, const DemoResult& b) {
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    const DemoStepRecord& x = a.records[i];
    const DemoStepRecord& y = b.records[i];
    EXPECT_EQ(x.step, y.step) << i;
    EXPECT_EQ(x.strategy, y.strategy) << i;
    EXPECT_EQ(x.candidates, y.candidates) << i;
    EXPECT_EQ(x.valid_tracks, y.valid_tracks) << i;
    EXPECT_EQ(x.greedy_tracks, y.greedy_tracks) << i;
    EXPECT_EQ(x.tracked_targets, y.tracked_targets) << i;
    EXPECT_EQ(x.weight_collapses, y.weight_collapses) << i;
    EXPECT_EQ(x.reassignments, y.reassignments) << i;
    EXPECT_EQ(x.rmse, y.rmse) << i;  // bit for bit
  }
  ASSERT_EQ(a.strategies.size(), b.strategies.size());
  for (std::size_t s = 0; s < a.strategies.size(); ++s) {
    EXPECT_EQ(a.strategies[s].rmse, b.strategies[s].rmse);
    EXPECT_EQ(a.strategies[s].untracked_target_steps, b.strategies[s].untracked_target_steps);
  }
}

TEST(Demo, SameSeedSameResults) {
  const DemoScenario scenario = SmallScenario();
  const DemoResult first = RunDemo(scenario);
  ExpectSameRecords(first, RunDemo(scenario));
  // And a different seed is a different run (else the test above proves little).
  DemoOptions options;
  options.seed = 8;
  const DemoResult other = RunDemo(scenario, options);
  EXPECT_NE(first.strategies[0].rmse, other.strategies[0].rmse);
}

TEST(Demo, ThreadCountDoesNotChangeResults) {
  const DemoScenario scenario = SmallScenario();
  const DemoResult one = RunDemo(scenario);
  for (int threads : {2, 3, 5}) {
    SCOPED_TRACE(threads);
    DemoOptions options;
    options.num_threads = threads;
    ExpectSameRecords(one, RunDemo(scenario, options));
  }
}

TEST(Demo, RecordsAreStepMajorAndSummariesAddUp) {
  const DemoResult result = RunDemo(SmallScenario());
  ASSERT_EQ(result.strategies.size(), 2u);
  EXPECT_EQ(result.strategies[0].name, "greedy");
  EXPECT_EQ(result.strategies[1].name, "2-local");
  ASSERT_EQ(result.records.size(), 25u * 2u);
  for (int s = 0; s < 2; ++s) {
    double valid = 0.0;
    long long untracked = 0, reassignments = 0;
    for (int step = 1; step <= 25; ++step) {
      const DemoStepRecord& record = result.records[(step - 1) * 2 + s];
      EXPECT_EQ(record.step, step);
      EXPECT_EQ(record.strategy, s);
      EXPECT_LE(record.valid_tracks, record.candidates);
      EXPECT_LE(record.tracked_targets, record.valid_tracks) << "a target needs a track";
      // Only a target tracked the step before can be reassigned.
      const int tracked_before = step == 1 ? 0 : result.records[(step - 2) * 2 + s].valid_tracks;
      EXPECT_LE(record.reassignments, tracked_before) << "step " << step;
      valid += record.valid_tracks;
      untracked += 4 - record.tracked_targets;
      reassignments += record.reassignments;
    }
    EXPECT_DOUBLE_EQ(result.strategies[s].mean_valid_tracks, valid / 25);
    EXPECT_EQ(result.strategies[s].untracked_target_steps, untracked);
    EXPECT_EQ(result.strategies[s].reassignments, reassignments);
    // Four moving targets among eight cameras change pairs now and then.
    EXPECT_GT(reassignments, 0) << result.strategies[s].name;
  }
}

TEST(Demo, GreedyIsAFloorOnTheSameCandidates) {
  DemoScenario scenario = SmallScenario();
  scenario.steps = 40;
  const DemoResult result = RunDemo(scenario);
  bool strictly_better_somewhere = false;
  for (const DemoStepRecord& record : result.records) {
    if (record.strategy == 0) continue;  // greedy's world: greedy_tracks is valid_tracks
    EXPECT_LE(record.greedy_tracks, record.valid_tracks) << "step " << record.step;
    strictly_better_somewhere |= record.valid_tracks > record.greedy_tracks;
  }
  EXPECT_TRUE(strictly_better_somewhere) << "the scenario should let 2-local improve";
  ASSERT_TRUE(result.PairedImprovementPercent().has_value());
  EXPECT_GT(*result.PairedImprovementPercent(), 0.0);
}

// Step 1 is made on the priors propagated one step, with the same filter
// seeds in both worlds: the same beliefs, so the same candidates, and greedy
// picks the same tracks in both. Where 2-local finds no swap it returns
// greedy's tracks, whose summed error then agrees to the bit: other particles
// would change it.
TEST(Demo, FirstStepHasTheSameCandidatesInBothWorlds) {
  int same_answers = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    DemoOptions options;
    options.steps = 1;
    options.seed = seed;
    const DemoResult result = RunDemo(SmallScenario(), options);
    const DemoStepRecord& greedy = result.records[0];
    const DemoStepRecord& two_local = result.records[1];
    EXPECT_EQ(greedy.candidates, two_local.candidates) << seed;
    EXPECT_EQ(greedy.valid_tracks, two_local.greedy_tracks) << seed;
    EXPECT_GE(two_local.valid_tracks, greedy.valid_tracks) << seed;
    if (two_local.valid_tracks == greedy.valid_tracks) {
      EXPECT_EQ(two_local.total_error, greedy.total_error) << seed;
      EXPECT_GT(greedy.total_error, 0.0) << seed;
      ++same_answers;
    }
  }
  EXPECT_GT(same_answers, 0);
}

// Two cameras see target 0 and only it (their wedges point at it), two more
// see target 1 and only it: each target has one candidate pair, which both
// strategies take. The same tracks every step, the same noise: the worlds
// are bit-identical (common random numbers).
TEST(Demo, SameTracksGiveBitIdenticalWorlds) {
  const DemoScenario scenario = TwoWorlds(ParseDemoScenario(R"(
steps: 30
seed: 3
threshold: .inf
region: {min: [0, 0], max: [100, 40]}
motion: {model: random-walk, step_sigma: 0.3}
filter: {particles: 300, initial_sigma: 1.0}
cameras:
  - {position: [0, 0], heading_deg: 45, fov_deg: 60, range: 40}
  - {position: [40, 0], heading_deg: 135, fov_deg: 60, range: 40}
  - {position: [60, 0], heading_deg: 45, fov_deg: 60, range: 40}
  - {position: [100, 0], heading_deg: 135, fov_deg: 60, range: 40}
targets:
  - {position: [20, 20]}
  - {position: [80, 20]}
)",
                                                            "pairs.yaml"));
  const DemoResult result = RunDemo(scenario);
  for (int step = 0; step < 30; ++step) {
    const DemoStepRecord& greedy = result.records[2 * step];
    const DemoStepRecord& two_local = result.records[2 * step + 1];
    EXPECT_EQ(greedy.valid_tracks, 2) << "step " << step + 1;
    EXPECT_EQ(two_local.valid_tracks, 2) << "step " << step + 1;
    EXPECT_EQ(greedy.rmse, two_local.rmse) << "step " << step + 1;
  }
  EXPECT_EQ(result.strategies[0].rmse, result.strategies[1].rmse);
  ASSERT_TRUE(result.ImprovementPercent().has_value());
  EXPECT_EQ(*result.ImprovementPercent(), 0.0);
}

// Target 1, at (90, 90), is 127 m and 114 m from the two cameras of range
// 20 (sqrt(90^2 + 90^2) and sqrt(70^2 + 90^2)): never a candidate, never
// measured. Its filter keeps predicting: a random walk of 1 m per step and
// axis from an initial sigma of 1 m has variance 1 + n per axis after n
// steps (21 m^2 at n = 20), and nothing becomes NaN.
TEST(Demo, AnUncoveredTargetIsUntrackedAndItsCovarianceGrows) {
  const DemoScenario scenario = ParseDemoScenario(R"(
steps: 20
seed: 5
threshold: .inf
region: {min: [0, 0], max: [100, 100]}
motion: {model: random-walk, step_sigma: 1.0}
filter: {particles: 2000, initial_sigma: 1.0}
cameras:
  - {position: [0, 0], fov_deg: 360, range: 20}
  - {position: [20, 0], fov_deg: 360, range: 20}
targets:
  - {position: [10, 8]}
  - {position: [90, 90]}
)",
                                                  "uncovered.yaml");
  const DemoResult result = RunDemo(scenario);
  for (const DemoStepRecord& record : result.records) {
    EXPECT_LE(record.tracked_targets, 1) << "step " << record.step;
    EXPECT_TRUE(std::isfinite(record.rmse)) << "step " << record.step;
  }
  for (const DemoStrategySummary& summary : result.strategies) {
    EXPECT_GE(summary.untracked_target_steps, 20) << summary.name;
    EXPECT_TRUE(std::isfinite(summary.rmse)) << summary.name;
  }
  const TargetBelief& lost = result.snapshot.beliefs[1];
  ASSERT_TRUE(lost.covariance.has_value());
  // Never updated, the 2000 particles are independent N(., 21) draws per
  // axis: their sample variance has a relative standard deviation of
  // sqrt(2 / (N - 1)) = sqrt(2 / 1999) = 3.2%, so the 15% bound is about
  // 0.15 / 0.032 = 4.7 standard deviations.
  EXPECT_NEAR((*lost.covariance)(0, 0), 21.0, 0.15 * 21.0);
  EXPECT_NEAR((*lost.covariance)(1, 1), 21.0, 0.15 * 21.0);
  EXPECT_TRUE(lost.IsValid(nullptr));
}

// Two range sensors at (0, 0) and (40, 0) and one target starting at (20,
// 20): its lines of sight to them cross at right angles, so one step's two
// ranges (sigma 0.5 m) fix it to about 0.5 m per axis, an RMS distance of
// 0.5 sqrt(2) = 0.71 m, and the filter, fusing them with its prediction,
// does at least about as well. The 2 m bound on the 20-step RMSE leaves a
// factor of almost 3 (a mean squared error 8 times the expected 0.5 m^2).
// A range sensor handed a bearing instead (about 0.8 rad, as if the target
// were 0.8 m from the sensor) would land every particle outside the 10-sigma
// gate: a weight collapse each step and an error of tens of metres.
TEST(Demo, RangeSensorsMeasureDistances) {
  const DemoScenario scenario = ParseDemoScenario(R"(
steps: 20
seed: 4
threshold: .inf
region: {min: [10, 10], max: [30, 30]}
motion: {model: random-walk, step_sigma: 0.2}
filter: {particles: 1000, initial_sigma: 1.0}
cameras:
  - {kind: range, position: [0, 0], sigma: 0.5}
  - {kind: range, position: [40, 0], sigma: 0.5}
targets:
  - {position: [20, 20]}
)",
                                                  "ranges.yaml");
  const DemoResult result = RunDemo(scenario);
  for (const DemoStepRecord& record : result.records) {
    EXPECT_EQ(record.valid_tracks, 1) << "step " << record.step;
    EXPECT_EQ(record.tracked_targets, 1) << "step " << record.step;
    EXPECT_EQ(record.weight_collapses, 0) << "step " << record.step;
  }
  for (const DemoStrategySummary& summary : result.strategies) {
    EXPECT_EQ(summary.weight_collapses, 0) << summary.name;
    EXPECT_LT(summary.rmse, 2.0) << summary.name;
  }
}

// Two omnidirectional cameras 20 m apart and one target between them: one
// candidate, taken every step by both strategies, each camera measuring.
// The figures follow from the records by hand.
TEST(Demo, TinySceneFiguresAreHandCheckable) {
  const DemoScenario scenario = TwoWorlds(ParseDemoScenario(R"(
name: tiny
steps: 12
seed: 2
threshold: .inf
region: {min: [0, 0], max: [20, 20]}
motion: {model: random-walk, step_sigma: 0.2}
filter: {particles: 500, initial_sigma: 0.5}
cameras:
  - {position: [0, 0], fov_deg: 360}
  - {position: [20, 0], fov_deg: 360}
targets:
  - {position: [10, 10]}
)",
                                                            "tiny.yaml"));
  const DemoResult result = RunDemo(scenario);
  ASSERT_EQ(result.records.size(), 24u);
  double sum_of_squares = 0.0;
  for (const DemoStepRecord& record : result.records) {
    EXPECT_EQ(record.candidates, 1);
    EXPECT_EQ(record.valid_tracks, 1);
    EXPECT_EQ(record.greedy_tracks, 1);
    EXPECT_EQ(record.tracked_targets, 1);
    if (record.strategy == 0) sum_of_squares += record.rmse * record.rmse;
  }
  const DemoStrategySummary& greedy = result.strategies[0];
  EXPECT_DOUBLE_EQ(greedy.mean_valid_tracks, 1.0);
  EXPECT_EQ(greedy.untracked_target_steps, 0);
  // One target: the summary RMSE is sqrt(mean over steps of rmse_t^2).
  EXPECT_NEAR(greedy.rmse, std::sqrt(sum_of_squares / 12), 1e-12);
  // Two 1-degree bearings at about 14 m and right angles: a spread of about
  // 14 * 0.0175 = 0.25 m per axis; the filter does at least that well.
  EXPECT_LT(greedy.rmse, 0.5);
  // The last record of the last strategy is the snapshot's |estimate - truth|.
  const DemoSnapshot& last = result.snapshot;
  EXPECT_EQ(last.strategy, "2-local");
  EXPECT_EQ(last.step, 12);
  ASSERT_EQ(last.tracks.size(), 1u);
  EXPECT_EQ(last.tracks[0].sensor_a, 0);
  EXPECT_EQ(last.tracks[0].sensor_b, 1);
  EXPECT_DOUBLE_EQ(result.records.back().rmse,
                   (last.beliefs[0].mean - last.true_positions[0]).norm());
  EXPECT_EQ(*result.ImprovementPercent(), 0.0);
  EXPECT_EQ(*result.PairedImprovementPercent(), 0.0);

  // The CSV: a header and one row per step and strategy, the rmse to 9
  // digits.
  std::istringstream csv(DemoStepsCsv(result));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "step,strategy,candidates,valid_tracks,greedy_tracks,tracked_targets,rmse,"
            "assign_seconds,filter_seconds,metric_seconds,build_seconds,weight_collapses,"
            "total_error,reassignments");
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 24u);
  EXPECT_EQ(rows[0].rfind("1,greedy,1,1,1,1,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("1,2-local,1,1,1,1,", 0), 0u) << rows[1];
  const std::string first_rmse = rows[0].substr(std::string("1,greedy,1,1,1,1,").size());
  EXPECT_NEAR(std::stod(first_rmse), result.records[0].rmse, 1e-8 * result.records[0].rmse);

  // The JSON: the contract's fields, with the summary's values.
  const nlohmann::json json = nlohmann::json::parse(DemoSummaryJson(result));
  EXPECT_EQ(json["scenario"], "tiny");
  EXPECT_EQ(json["steps"], 12);
  EXPECT_EQ(json["seed"], 2);
  EXPECT_EQ(json["metric"], "particle-expected");
  EXPECT_EQ(json["cameras"], 2);
  EXPECT_EQ(json["targets"], 1);
  EXPECT_TRUE(json["threshold"].is_null()) << "JSON has no infinity: .inf is written as null";
  EXPECT_EQ(json["improvement_percent"], 0.0);
  EXPECT_EQ(json["paired_improvement_percent"], 0.0);
  for (const char* name : {"greedy", "2-local"}) {
    const nlohmann::json& strategy = json["strategies"][name];
    EXPECT_EQ(strategy["mean_valid_tracks"], 1.0) << name;
    EXPECT_EQ(strategy["untracked_target_steps"], 0) << name;
    EXPECT_EQ(strategy["reassignments"], 0) << name << ": the one pair every step";
    EXPECT_GE(strategy["assign_seconds_per_step"].get<double>(), 0.0) << name;
    for (const char* part : {"filter", "metric", "build", "assign"}) {
      EXPECT_GE(strategy["seconds"][part].get<double>(), 0.0) << name << " " << part;
    }
  }
  EXPECT_EQ(json["strategies"]["greedy"]["rmse"].get<double>(), greedy.rmse);
}

TEST(Demo, ImprovementIsNullWithoutBothStrategies) {
  DemoScenario scenario = SmallScenario();
  scenario.strategies = {"2-local"};
  scenario.steps = 3;
  const DemoResult result = RunDemo(scenario);
  EXPECT_FALSE(result.ImprovementPercent().has_value());
  EXPECT_FALSE(result.PairedImprovementPercent().has_value());
  const nlohmann::json json = nlohmann::json::parse(DemoSummaryJson(result));
  EXPECT_TRUE(json["improvement_percent"].is_null());
  EXPECT_EQ(result.records.size(), 3u);
}

// Progress counts world-steps (steps x strategies), rises, ends at the
// total, and is reported about a hundred times. 150 steps x 2 worlds = 300
// world-steps, reported every 300 / 100 = 3: every world's steps count,
// whichever lane ran them, so the reports are exactly 3, 6, ..., 297 (99 of
// them) and then 300 once at the end. With one thread they come in exactly
// that order; with two, both lanes report, one call at a time, and a report
// overtaken by a later one at the same instant is dropped, so the reports
// are a strictly rising selection of those, still ending at 300.
TEST(Demo, ProgressRisesToTheTotal) {
  std::vector<long long> expected;
  for (long long done = 3; done < 300; done += 3) expected.push_back(done);
  expected.push_back(300);
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    std::vector<long long> reports;
    std::vector<long long> totals;
    DemoOptions options;
    options.steps = 150;
    options.num_threads = threads;
    options.progress = [&reports, &totals](long long done, long long total) {
      reports.push_back(done);
      totals.push_back(total);
    };
    DemoScenario scenario = SmallScenario();
    scenario.particles_per_target = 20;
    RunDemo(scenario, options);
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back(), 300) << "Finish() reports the total last";
    EXPECT_EQ(totals, std::vector<long long>(totals.size(), 300));
    if (threads == 1) {
      EXPECT_EQ(reports, expected);
    } else {
      // Strictly rising: no neighbour at or below the one before it.
      EXPECT_EQ(std::adjacent_find(reports.begin(), reports.end(), std::greater_equal<>()),
                reports.end());
      EXPECT_TRUE(std::includes(expected.begin(), expected.end(), reports.begin(), reports.end()));
      EXPECT_GE(reports.size(), 50u);  // a drop needs two reports at one instant
    }
  }
}

// The what() of the InputError RunDemo throws.
std::string ErrorOf(const DemoScenario& scenario, const DemoOptions& options = {}) {
  try {
    RunDemo(scenario, options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(Demo, BadNamesAreInputErrorsNamingTheField) {
  DemoScenario scenario = SmallScenario();
  scenario.strategies = {"greedy", "no-such-assigner"};
  std::string error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("small.yaml: /strategies/1: unknown assigner 'no-such-assigner'", 0), 0u)
      << error;
  EXPECT_NE(error.find("2-local"), std::string::npos) << "lists the known names: " << error;

  scenario.strategies = {"line-2approx"};  // min-error only
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("small.yaml: /strategies/0: ", 0), 0u) << error;
  EXPECT_NE(error.find("does not maximise"), std::string::npos) << error;

  scenario = SmallScenario();
  scenario.metric = "no-such-metric";
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("small.yaml: /metric: unknown metric 'no-such-metric'", 0), 0u) << error;

  DemoOptions options;
  options.metric = "no-such-metric";
  error = ErrorOf(SmallScenario(), options);
  EXPECT_EQ(error.rfind("command line: --metric: unknown metric", 0), 0u) << error;

  options = {};
  options.num_threads = 0;
  EXPECT_NE(ErrorOf(SmallScenario(), options).find("num_threads"), std::string::npos);
}

// Read from a file, the names keep their lines: the metric on line 3, the
// strategies on lines 5 and 6 (block style) or all on one line (flow style).
TEST(Demo, BadNamesFromAFileNameTheirLines) {
  const std::string cameras =
      "scatter_cameras: {count: 4}\n"
      "scatter_targets: {count: 2}\n";
  std::string error =
      ErrorOf(ParseDemoScenario("name: lines\n"               // 1
                                "steps: 2\n"                  // 2
                                "metric: no-such-metric\n" +  // 3
                                    cameras,
                                "lines.yaml"));
  EXPECT_EQ(error.rfind("lines.yaml:3: /metric: unknown metric 'no-such-metric'", 0), 0u) << error;

  DemoScenario scenario = ParseDemoScenario(
      "name: lines\n"             // 1
      "steps: 2\n"                // 2
      "strategies:\n"             // 3
      "  - line-2approx\n"        // 4
      "  - no-such-assigner\n" +  // 5
          cameras,
      "lines.yaml");
  ASSERT_EQ(scenario.strategy_lines, (std::vector<int>{4, 5}));
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("lines.yaml:4: /strategies/0: ", 0), 0u) << error;
  EXPECT_NE(error.find("does not maximise"), std::string::npos) << error;
  scenario.strategies[0] = "greedy";
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("lines.yaml:5: /strategies/1: unknown assigner 'no-such-assigner'", 0), 0u)
      << error;

  // Strategies replaced in code no longer match the recorded lines: the
  // file alone is named.
  scenario.strategies = {"no-such-assigner"};
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("lines.yaml: /strategies/0: unknown assigner", 0), 0u) << error;

  error = ErrorOf(ParseDemoScenario("strategies: [greedy, 2-local, no-such-assigner]\n" + cameras,
                                    "flow.yaml"));
  EXPECT_EQ(error.rfind("flow.yaml:1: /strategies/2: unknown assigner", 0), 0u) << error;
}

// A run that would need more than kMaxDemoBytes is refused before anything
// is allocated, naming the part that dominates. (Were it not refused, the
// test would try to allocate tens of GiB.)
TEST(Demo, RunsTooLargeForMemoryAreInputErrors) {
  // 10^8 steps of 4 targets: the truth alone is 10^8 x 4 x 16 B = 6.4e9 B,
  // and the records 2 x 10^8 x 2 x sizeof(DemoStepRecord) more.
  DemoOptions options;
  options.steps = 100'000'000;
  std::string error = ErrorOf(SmallScenario(), options);
  EXPECT_EQ(error.rfind("command line: --steps: needs about ", 0), 0u) << error;
  EXPECT_NE(error.find(" GiB of memory, more than the 8 GiB limit"), std::string::npos) << error;

  DemoScenario scenario = SmallScenario();
  scenario.steps = 100'000'000;
  error = ErrorOf(scenario);
  EXPECT_EQ(error.rfind("small.yaml: /steps: needs about ", 0), 0u) << error;

  // 2 worlds x 20 targets x 10^7 particles x 48 B (a random walk's particle:
  // 2 state doubles, a log-weight, 3 belief doubles; a step's scratch is
  // each thread's) = 1.92e10 B; 25 steps add some 16 kB. 1.92e10 / 2^30 =
  // 17.9 GiB.
  scenario = SmallScenario();
  scenario.particles_per_target = 10'000'000;
  const TargetStart first = scenario.targets[0];
  scenario.targets.resize(20, first);
  EXPECT_EQ(ErrorOf(scenario),
            "small.yaml: /filter/particles: needs about 17.9 GiB of memory, more than the 8 GiB "
            "limit");
}

TEST(Demo, OutputsHoldTheDataAndThePictures) {
  DemoOptions options;
  options.steps = 6;
  const DemoResult result = RunDemo(SmallScenario(), options);
  const OutputFolder folder = DemoOutputs(result);
  EXPECT_EQ(folder.names(),
            (std::vector<std::string>{"steps.csv", "summary.json", "scene.png", "valid_tracks.png",
                                      "scene.svg", "valid_tracks.svg"}));
  const std::string& csv = folder.contents("steps.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6 * 2);
  EXPECT_EQ(folder.contents("summary.json"), DemoSummaryJson(result));
  for (const char* png : {"scene.png", "valid_tracks.png"}) {
    EXPECT_EQ(folder.contents(png).substr(1, 3), "PNG") << png;
  }
  for (const char* svg : {"scene.svg", "valid_tracks.svg"}) {
    EXPECT_NE(folder.contents(svg).find("<svg"), std::string::npos) << svg;
  }
  EXPECT_NE(DemoTable(result).find("2-local over greedy"), std::string::npos);

  // Drawn again, side by side, every file is the same.
  const OutputFolder threaded = DemoOutputs(result, /*num_threads=*/4);
  ASSERT_EQ(threaded.names(), folder.names());
  for (const std::string& name : folder.names()) {
    EXPECT_TRUE(threaded.contents(name) == folder.contents(name)) << name;
  }
}

// Recording the replay reads each step's plan and posteriors; the run's
// figures do not change.
TEST(Demo, TheReplayDoesNotChangeTheRun) {
  DemoOptions options;
  const DemoResult without = RunDemo(SmallScenario(), options);
  options.replay = ReplayOptions{};
  const DemoResult with = RunDemo(SmallScenario(), options);
  ExpectSameRecords(without, with);
  EXPECT_TRUE(without.replay.empty());
  EXPECT_FALSE(with.replay.empty());
}

// The replay holds every world's steps, and its figures are the records':
// per step and strategy the pairs are the valid tracks, the statuses other
// than "tracked" the untracked targets, the candidates counted the
// candidates, the pairs' errors the total error.
TEST(Demo, TheReplayHoldsEveryWorldsSteps) {
  DemoOptions options;
  options.replay = ReplayOptions{.particles_per_target = 20};
  const DemoResult result = RunDemo(SmallScenario(), options);
  const ReplayReader replay(result.replay);
  const int steps = 25, strategies = 2, targets = 4;
  EXPECT_EQ(replay.header["kind"], "demo");
  EXPECT_EQ(replay.header["recorded_steps"], steps);
  EXPECT_EQ(replay.header["strategies"], (std::vector<std::string>{"greedy", "2-local"}));
  EXPECT_EQ(replay.header["targets"], targets);
  EXPECT_EQ(replay.header["sensors"], 8);
  EXPECT_EQ(replay.header["threshold"], 2.0);
  const std::vector<double> pair_a = replay.Values("pair_a"), status = replay.Values("status"),
                            pair_error = replay.Values("pair_error"),
                            count = replay.Values("candidate_count"), rmse = replay.Values("rmse");
  int untracked_with_candidates = 0;
  for (int s = 0; s < strategies; ++s) {
    for (int step = 0; step < steps; ++step) {
      const DemoStepRecord& record = result.records[step * strategies + s];
      int pairs = 0, untracked = 0, candidates = 0;
      double error = 0.0;
      for (int t = 0; t < targets; ++t) {
        const int slot = (s * steps + step) * targets + t;
        pairs += pair_a[slot] != 255;
        untracked += status[slot] != 0;
        untracked_with_candidates += status[slot] == 2 || status[slot] == 3;
        candidates += static_cast<int>(count[slot]);
        if (pair_a[slot] != 255) error += pair_error[slot];
      }
      EXPECT_EQ(pairs, record.valid_tracks) << s << " " << step;
      EXPECT_EQ(untracked, targets - record.tracked_targets) << s << " " << step;
      EXPECT_EQ(candidates, record.candidates) << s << " " << step;
      EXPECT_NEAR(error, record.total_error, 1e-6 * (1 + record.total_error)) << s << " " << step;
      EXPECT_EQ(rmse[s * steps + step], static_cast<float>(record.rmse)) << s << " " << step;
    }
  }
  // Four targets on eight cameras: some go untracked with candidates left.
  EXPECT_GT(untracked_with_candidates, 0);
  const OutputFolder folder = DemoOutputs(result);
  EXPECT_EQ(folder.names().back(), "replay.html");
  EXPECT_EQ(folder.contents("replay.html"), ReplayHtml(result.replay));
}

TEST(Demo, AReplayStepOverItsBudgetIsABadOption) {
  DemoOptions options;
  // 2 worlds x 4 targets x 100,000 particles of 2 bytes: 1.5 MiB a step.
  options.replay = ReplayOptions{.particles_per_target = 100'000, .max_bytes = 1 << 20};
  try {
    RunDemo(SmallScenario(), options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "command line: --replay-particles: a step of the replay would take 1.5 MiB "
                 "with 100000 particles a target, more than its 1.0 MiB budget");
  }
}

// The default scenario runs (a few steps, the paired floor holding, every
// step with candidates). The shipped files themselves are checked in
// demo_scenario_test.cc.
TEST(Demo, TheDefaultScenarioRuns) {
  DemoOptions options;
  options.steps = 5;
  const DemoResult result = RunDemo(DefaultDemoScenario(), options);
  ASSERT_EQ(result.strategies.size(), 3u);
  EXPECT_EQ(result.strategies[2].name, "lagrangian");
  ASSERT_EQ(result.records.size(), 5u * 3u);
  for (const DemoStepRecord& record : result.records) {
    // Every strategy starts from greedy on its own candidates, so greedy's
    // count there is a floor: lagrangian's as much as 2-local's.
    EXPECT_LE(record.greedy_tracks, record.valid_tracks);
    EXPECT_GT(record.candidates, 0);
  }
}

}  // namespace
}  // namespace foa::simulation
