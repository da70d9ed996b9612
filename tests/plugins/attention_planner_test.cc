// AttentionPlanner (foa/attention_planner.h) with the built-in metrics and
// assigners: the plan is the builder, greedy and the strategy run by hand;
// the count never drops below the warm start; the previous step as a warm
// start with a switch cost; every status and bad option comes through.
#include "foa/attention_planner.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "foa/input_error.h"
#include "foa/plugins/builtins.h"
#include "foa/testing/random_instances.h"
#include "geometric_instances.h"

namespace foa {
namespace {

using plugins::Builtins;

// Omnidirectional cameras and targets uniform in a 100 m square, beliefs
// with a 1 m standard deviation: many pairs per target, competition for
// the cameras.
struct Step {
  Scene scene;
  std::vector<TargetBelief> beliefs;
};

Step RandomStep(int num_cameras, int num_targets, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto point = [&rng] {
    return Vec2(100 * testing::Uniform01(rng), 100 * testing::Uniform01(rng));
  };
  Step step;
  for (int c = 0; c < num_cameras; ++c) step.scene.sensors.push_back(Sensor::Bearing(point()));
  for (int k = 0; k < num_targets; ++k) {
    TargetBelief belief;
    belief.mean = point();
    belief.covariance = Mat2::Identity();
    step.beliefs.push_back(belief);
  }
  return step;
}

AttentionPlanner::Options OptionsFor(const std::string& assigner, Objective objective) {
  AttentionPlanner::Options options;
  options.assigner = assigner;
  options.objective = objective;
  options.builder.threshold = 40.0;  // posterior-det, m^2: some pairs drop out
  return options;
}

std::string ErrorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(AttentionPlannerTest, PlansAsTheBuilderGreedyAndTheStrategyByHand) {
  for (const char* name : {"2-local", "3-local", "lagrangian", "exact"}) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      SCOPED_TRACE(std::string(name) + ", seed " + std::to_string(seed));
      const Step step = RandomStep(12, 8, seed);
      const Objective objective =
          std::string(name).ends_with("local") ? Objective::kMaxTracks : Objective::kMinError;
      AttentionPlanner planner(OptionsFor(name, objective), Builtins().metrics,
                               Builtins().assigners);
      const AttentionPlanner::Summary plan = planner.Plan(step.scene, step.beliefs);

      const CandidateSet candidates =
          ValidTrackBuilder(OptionsFor(name, objective).builder)
              .Build(step.scene, step.beliefs, *Builtins().metrics.Create("posterior-det"));
      AssignmentProblem problem{.candidates = candidates,
                                .objective = objective,
                                .scene = &step.scene,
                                .beliefs = step.beliefs};
      const AssignmentResult greedy = Builtins().assigners.Create("greedy")->Solve(problem);
      problem.initial = greedy.track_ids;
      const AssignmentResult result = Builtins().assigners.Create(name)->Solve(problem);

      EXPECT_EQ(plan.num_candidates, candidates.size());
      // The summary holds the candidates the assignment's ids index.
      ASSERT_EQ(plan.candidates.size(), candidates.size());
      for (int id = 0; id < candidates.size(); ++id) {
        EXPECT_EQ(plan.candidates[id].sensor_a, candidates[id].sensor_a);
        EXPECT_EQ(plan.candidates[id].sensor_b, candidates[id].sensor_b);
        EXPECT_EQ(plan.candidates[id].target, candidates[id].target);
        EXPECT_EQ(plan.candidates[id].error, candidates[id].error);
      }
      EXPECT_EQ(plan.warm_start_tracks, greedy.num_tracks);
      EXPECT_EQ(plan.assignment.track_ids, result.track_ids);
      EXPECT_EQ(plan.assignment.total_error, result.total_error);
      ASSERT_EQ(plan.tracks.size(), result.track_ids.size());
      for (std::size_t i = 0; i < plan.tracks.size(); ++i) {
        EXPECT_EQ(plan.tracks[i].target, candidates[result.track_ids[i]].target);
        EXPECT_EQ(plan.tracks[i].sensor_a, candidates[result.track_ids[i]].sensor_a);
      }
      EXPECT_GE(plan.build_seconds, 0.0);
      EXPECT_GE(plan.metric_seconds, 0.0);
      EXPECT_GE(plan.assign_seconds, plan.assignment.seconds);  // greedy included
      EXPECT_FALSE(plan.BriefReport().empty());
    }
  }
}

TEST(AttentionPlannerTest, NoAssignerEndsBelowItsWarmStart) {
  for (const std::string& name : Builtins().assigners.names()) {
    if (Builtins().assigners.Create(name)->traits().needs_scene) continue;  // not this geometry
    for (Objective objective : {Objective::kMaxTracks, Objective::kMinError}) {
      if (!Builtins().assigners.Create(name)->traits().Supports(objective)) continue;
      AttentionPlanner planner(OptionsFor(name, objective), Builtins().metrics,
                               Builtins().assigners);
      for (std::uint64_t seed = 10; seed < 16; ++seed) {
        SCOPED_TRACE(name + " " + ObjectiveName(objective) + ", seed " + std::to_string(seed));
        const Step step = RandomStep(10, 9, seed);
        const AttentionPlanner::Summary plan = planner.Plan(step.scene, step.beliefs);
        ASSERT_EQ(plan.assignment.status, SolveStatus::kSolved) << plan.assignment.message;
        EXPECT_GE(plan.assignment.num_tracks, plan.warm_start_tracks);
      }
    }
  }
}

TEST(AttentionPlannerTest, NoSceneAssignerEndsBelowItsWarmStartOnItsGeometry) {
  // The assigners made for one geometry, each planned on scenes of the
  // paper's two (6 equidistant cameras on a line and 5 targets, rated by
  // Z / b; 8 range sensors on a circle and 6 targets, by range GDOP), with
  // more targets than the sensors can pair: on the scenes it accepts, the
  // count is never below greedy's warm start; each accepts some.
  std::vector<std::pair<plugins::testing::GeometricInstance, std::string>> scenes;
  for (std::uint64_t seed = 20; seed < 26; ++seed) {
    scenes.emplace_back(plugins::testing::RandomEquidistantInstance(6, 5, seed), "stereo-z-over-b");
    std::mt19937_64 rng(seed);
    scenes.emplace_back(
        plugins::testing::SensorsOnCircle(
            8, plugins::testing::RandomPointsInDisc(6, 1.8, Vec2::Zero(), rng), /*radius=*/2.0),
        "range-gdop");
  }
  for (const std::string& name : Builtins().assigners.names()) {
    if (!Builtins().assigners.Create(name)->traits().needs_scene) continue;
    int accepted = 0;
    for (const auto& [instance, metric] : scenes) {
      AttentionPlanner::Options options = OptionsFor(name, Objective::kMinError);
      options.metric = metric;
      options.builder.threshold = kInfiniteError;
      AttentionPlanner planner(options, Builtins().metrics, Builtins().assigners);
      const AttentionPlanner::Summary plan = planner.Plan(instance.scene, instance.beliefs);
      if (plan.assignment.status == SolveStatus::kPreconditionFailed) continue;  // not its geometry
      ++accepted;
      SCOPED_TRACE(name + " with " + metric);
      ASSERT_EQ(plan.assignment.status, SolveStatus::kSolved) << plan.assignment.message;
      EXPECT_GE(plan.assignment.num_tracks, plan.warm_start_tracks);
    }
    EXPECT_GT(accepted, 0) << name << " refused every scene";
  }
}

TEST(AttentionPlannerTest, GreedyFromGreedyRunsOnce) {
  const Step step = RandomStep(10, 6, 3);
  AttentionPlanner planner(OptionsFor("greedy", Objective::kMaxTracks), Builtins().metrics,
                           Builtins().assigners);
  const AttentionPlanner::Summary plan = planner.Plan(step.scene, step.beliefs);
  EXPECT_EQ(plan.warm_start_tracks, plan.assignment.num_tracks);
  EXPECT_EQ(plan.assign_seconds, plan.assignment.seconds);
}

// A tracker that keeps one Summary (Plan into it, its storage reused) gets
// at every step what a fresh Summary gets, with the previous step's warm
// start, over steps whose scenes grow and shrink.
TEST(AttentionPlannerTest, PlanningIntoAKeptSummaryPlansAsAFreshOne) {
  AttentionPlanner::Options options = OptionsFor("2-local", Objective::kMaxTracks);
  options.warm_start = AttentionPlanner::WarmStart::kPrevious;
  AttentionPlanner fresh(options, Builtins().metrics, Builtins().assigners);
  AttentionPlanner kept(options, Builtins().metrics, Builtins().assigners);
  AttentionPlanner::Summary plan;
  for (std::uint64_t step_number = 0; step_number < 8; ++step_number) {
    const Step step = RandomStep(step_number % 2 == 0 ? 30 : 9, 12 - step_number, step_number);
    const AttentionPlanner::Summary expected = fresh.Plan(step.scene, step.beliefs);
    kept.Plan(step.scene, step.beliefs, &plan);
    SCOPED_TRACE("step " + std::to_string(step_number));
    ASSERT_EQ(plan.num_candidates, expected.num_candidates);
    ASSERT_EQ(plan.candidates.size(), expected.candidates.size());
    for (int id = 0; id < expected.candidates.size(); ++id) {
      ASSERT_EQ(plan.candidates[id].error, expected.candidates[id].error);
      ASSERT_EQ(plan.candidates[id].target, expected.candidates[id].target);
    }
    EXPECT_EQ(plan.warm_start_tracks, expected.warm_start_tracks);
    EXPECT_EQ(plan.assignment.track_ids, expected.assignment.track_ids);
    EXPECT_EQ(plan.tracks.size(), expected.tracks.size());
    EXPECT_GT(expected.assignment.num_tracks, 0);
  }
}

TEST(AttentionPlannerTest, ThePreviousStepWithASwitchCostKeepsItsPairs) {
  AttentionPlanner::Options options = OptionsFor("exact", Objective::kMinError);
  options.warm_start = AttentionPlanner::WarmStart::kPrevious;
  options.switch_cost = 1e6;                   // above any error a switch could save
  options.builder.threshold = kInfiniteError;  // every pair stays a candidate
  AttentionPlanner planner(options, Builtins().metrics, Builtins().assigners);
  Step step = RandomStep(12, 6, 5);
  const AttentionPlanner::Summary first = planner.Plan(step.scene, step.beliefs);
  EXPECT_EQ(first.warm_start_tracks, 0);  // no previous step
  ASSERT_EQ(first.assignment.num_tracks, 6);
  // The targets move: other pairs now rate better, but the previous ones
  // are still candidates and worth keeping.
  for (TargetBelief& belief : step.beliefs) belief.mean += Vec2(8.0, -5.0);
  const AttentionPlanner::Summary second = planner.Plan(step.scene, step.beliefs);
  EXPECT_EQ(second.warm_start_tracks, 6);
  EXPECT_EQ(*second.assignment.stats.reassignments, 0);
  ASSERT_EQ(second.tracks.size(), first.tracks.size());
  for (std::size_t i = 0; i < first.tracks.size(); ++i) {
    EXPECT_EQ(second.tracks[i].sensor_a, first.tracks[i].sensor_a);
    EXPECT_EQ(second.tracks[i].sensor_b, first.tracks[i].sensor_b);
  }
  // Without the cost, the same move changes some pair (a fixed-seed fact
  // that keeps the test above meaningful).
  options.switch_cost = 0.0;
  AttentionPlanner free(options, Builtins().metrics, Builtins().assigners);
  Step again = RandomStep(12, 6, 5);
  free.Plan(again.scene, again.beliefs);
  for (TargetBelief& belief : again.beliefs) belief.mean += Vec2(8.0, -5.0);
  EXPECT_GT(*free.Plan(again.scene, again.beliefs).assignment.stats.reassignments, 0);
}

TEST(AttentionPlannerTest, BadOptionsAreInputErrorsAndAFailedPreconditionAStatus) {
  const auto make = [](AttentionPlanner::Options options) {
    return ErrorOf([&] { AttentionPlanner(options, Builtins().metrics, Builtins().assigners); });
  };
  AttentionPlanner::Options options;
  options.metric = "nope";
  EXPECT_EQ(make(options).rfind("planner: metric: ", 0), 0u) << make(options);
  options = {};
  options.assigner = "2-local";
  options.objective = Objective::kMinError;
  EXPECT_EQ(make(options).rfind("planner: objective: ", 0), 0u) << make(options);
  options = {};
  options.assigner_parameters = {{"epsilon", 0.5}};  // 2-local takes none
  EXPECT_EQ(make(options).rfind("planner: assigner_parameters: ", 0), 0u) << make(options);
  options = {};
  options.switch_cost = 1.0;  // with a greedy warm start
  EXPECT_EQ(make(options).rfind("planner: switch_cost: ", 0), 0u) << make(options);
  options = {};
  options.builder.threshold = -1;
  EXPECT_EQ(make(options).rfind("planner: builder.threshold: ", 0), 0u) << make(options);
  options = {};
  options.time_limit_seconds = 0;
  EXPECT_EQ(make(options).rfind("planner: time_limit_seconds: ", 0), 0u) << make(options);

  // line-2approx needs cameras on a line; these are scattered.
  AttentionPlanner line(OptionsFor("line-2approx", Objective::kMinError), Builtins().metrics,
                        Builtins().assigners);
  const Step step = RandomStep(8, 3, 1);
  const AttentionPlanner::Summary refused = line.Plan(step.scene, step.beliefs);
  EXPECT_EQ(refused.assignment.status, SolveStatus::kPreconditionFailed);
  EXPECT_FALSE(refused.assignment.message.empty());
  EXPECT_TRUE(refused.tracks.empty());
}

TEST(AttentionPlannerTest, AStoppedSearchComesThroughWithItsStatus) {
  AttentionPlanner::Options options = OptionsFor("exact", Objective::kMinError);
  options.time_limit_seconds = 1e-9;
  AttentionPlanner planner(options, Builtins().metrics, Builtins().assigners);
  const Step step = RandomStep(30, 14, 8);
  const AttentionPlanner::Summary plan = planner.Plan(step.scene, step.beliefs);
  EXPECT_EQ(plan.assignment.status, SolveStatus::kTimeLimitReached) << plan.BriefReport();
  EXPECT_GE(plan.assignment.num_tracks, plan.warm_start_tracks);
}

}  // namespace
}  // namespace foa
