// The range-sensors-on-a-circle experiment's run (circle_experiment.h); its
// scenario is read in scenarios/ (experiment_scenario.h).
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/filters/filter_bank.h"
#include "foa/filters/measurement.h"
#include "foa/simulation/circle_experiment.h"
#include "foa/simulation/common_random_numbers.h"
#include "internal/experiment_rules.h"

namespace foa::simulation {
ExperimentResult RunCircleExperiment(const CircleScenario& scenario,
                                     const ProgressCallback& progress,
                                     const StrategyChoice& choice) {
  std::string why;
  FOA_CHECK(scenario.IsValid(&why)) << why;
  const auto start_time = std::chrono::steady_clock::now();
  const Scene scene = CircleScene(scenario);
  const Region region = Region::Circle(Vec2::Zero(), scenario.region_radius);
  const int steps = scenario.steps;
  const int robots = scenario.num_robots;

  const TrajectoryOptions motion{.region = region,
                                 .motion = TruthMotion::kConstantVelocity,
                                 .dt = scenario.dt,
                                 .acceleration_noise = scenario.acceleration_noise,
                                 .max_speed = scenario.max_speed};
  ExperimentResult result =
      internal::StartRun("circle", scenario, robots, motion, scenario.speed, scene, "range-gdop");

  const CommonRandomNumbers noise(scenario.seed);
  const auto noise_pair = [&noise](long long step, int stream, int robot) {
    return Vec2(noise.Normal(step, stream, robot, 0), noise.Normal(step, stream, robot, 1));
  };
  // Each robot's localisation filter is a Gaussian belief over its position;
  // every strategy's filters start alike, at the truth plus common noise.
  std::vector<TargetBelief> start(robots);
  for (int robot = 0; robot < robots; ++robot) {
    start[robot].mean =
        result.truth.position(0, robot) +
        scenario.initial_sigma * noise_pair(0, internal::kInitialEstimateStream, robot);
    start[robot].covariance = scenario.initial_sigma * scenario.initial_sigma * Mat2::Identity();
  }

  // Every strategy starts from the exact optimum on the starting means.
  const internal::Registries registries = internal::RegistriesOf(choice);
  const std::unique_ptr<ErrorMetric> metric = registries.metrics.Create(result.metric);
  const std::vector<SensorPair> optimum =
      internal::AssignPairs(*registries.assigners.Create("exact"), scene, start, *metric);
  const internal::OwnStrategy own[] = {
      {"static", [&] { return internal::MakeStaticRule(optimum); }},
      {"greedy",
       [&] {
         return internal::MakeReassignRule(scene, *metric, registries.assigners.Create("greedy"),
                                           optimum);
       }},
      {"circle-1.42",
       [&] {
         return internal::MakeCircleGroupRule(scene, *metric, registries.assigners, optimum);
       }},
  };
  std::vector<internal::Strategy> strategies = internal::MakeStrategies(
      choice, own, {.scene = scene, .metric = *metric, .start = start, .first = optimum}, steps,
      robots);
  // One bank of EKFs per strategy, predicted by the odometry (a control
  // input: mean + measured displacement, covariance + its noise; a random
  // walk without diffusion, since the odometry is all the motion they know)
  // and updated by the pair's two ranges.
  filters::FilterOptions localisation;
  localisation.type = filters::FilterType::kExtendedKalman;
  localisation.motion = filters::MotionType::kRandomWalk;
  localisation.process_noise = 0.0;
  std::vector<filters::FilterBank> banks;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    banks.emplace_back(localisation);
    for (const TargetBelief& belief : start) banks.back().Add(belief);
  }
  std::vector<filters::ControlInput> odometry(
      robots, {.covariance = scenario.odometry_sigma * scenario.odometry_sigma * Mat2::Identity()});
  std::vector<std::vector<filters::Measurement>> ranges(robots);

  ProgressMeter meter(progress, steps);
  for (int step = 0; step < steps; ++step) {
    // The measured displacements, the same for every strategy.
    for (int robot = 0; robot < robots && step > 0; ++robot) {
      odometry[robot].value =
          result.truth.position(step, robot) - result.truth.position(step - 1, robot) +
          scenario.odometry_sigma * noise_pair(step, internal::kOdometryStream, robot);
    }
    for (std::size_t s = 0; s < strategies.size(); ++s) {
      filters::FilterBank& bank = banks[s];
      if (step > 0) bank.Predict(scenario.dt, odometry);
      const std::vector<TargetBelief> beliefs = bank.Beliefs();
      const std::vector<SensorPair> pairs = strategies[s].rule->Choose(step, beliefs);
      StrategyOutcome& outcome = strategies[s].outcome;
      for (int robot = 0; robot < robots; ++robot) {
        TargetStep& record = outcome.records[static_cast<std::size_t>(step) * robots + robot];
        record.assigned_on = beliefs[robot].mean;
        record.pair = pairs[robot];
        ranges[robot].clear();
        if (!record.pair.tracked()) continue;
        const Vec2& truth = result.truth.position(step, robot);
        for (int index : {record.pair.sensor_a, record.pair.sensor_b}) {
          const Sensor& sensor = scene.sensors[index];
          ranges[robot].push_back(filters::Measurement::FromSensor(
              sensor, (truth - sensor.position).norm() +
                          scenario.range_sigma * noise.Normal(step, index, robot)));
        }
      }
      const std::vector<filters::UpdateReport> reports = bank.Update(ranges);
      for (int robot = 0; robot < robots; ++robot) {
        TargetStep& record = outcome.records[static_cast<std::size_t>(step) * robots + robot];
        // No pair, or both ranges rejected, leaves the prediction (a
        // fallback); with one rejected the update uses the other.
        record.fallback = reports[robot].num_fused == 0;
        record.estimate = bank.filter(robot).PositionMean();
        record.squared_error = (record.estimate - result.truth.position(step, robot)).squaredNorm();
      }
    }
    meter.Advance();
  }
  meter.Finish();
  internal::FinishRun(&strategies, start_time, &result);
  return result;
}

}  // namespace foa::simulation
