// The range-sensors-on-a-circle experiment (circle_experiment.h): its
// scenario reader and its run.
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/filters/filter_bank.h"
#include "foa/filters/measurement.h"
#include "foa/io/text_file.h"
#include "foa/simulation/circle_experiment.h"
#include "foa/simulation/common_random_numbers.h"
#include "internal/experiment_rules.h"
#include "internal/experiment_scenario.h"
#include "internal/yaml_reader.h"

namespace foa::simulation {
namespace {

using internal::kMaxLength;
using internal::YamlReader;

// The exact optimum of step 0 (branch and bound) grows fast with the size:
// 32 sensors and 16 robots take a few seconds.
constexpr long long kMaxSensors = 32;

}  // namespace

bool CircleScenario::IsValid(std::string* why) const {
  const auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (steps < 1 || steps > kMaxExperimentSteps) return fail("steps out of range");
  if (num_sensors < 4 || num_sensors > kMaxSensors || num_sensors % 4 != 0) {
    return fail("num_sensors must be a multiple of 4 in [4, " + std::to_string(kMaxSensors) + "]");
  }
  if (num_robots < 1 || num_robots > num_sensors / 2) {
    return fail("num_robots must be in [1, num_sensors / 2]");
  }
  if (!(radius > 0) || !(region_radius > 0) || !(region_radius < radius)) {
    return fail("need 0 < region_radius < radius");
  }
  for (double value : {range_sigma, odometry_sigma, initial_sigma, speed, acceleration_noise}) {
    if (!(value >= 0) || !std::isfinite(value)) return fail("noises and speed must be >= 0");
  }
  if (!(dt > 0) || !(max_speed > 0)) return fail("dt, max_speed must be > 0");
  if (!starts.empty() && static_cast<int>(starts.size()) != num_robots) {
    return fail("starts must hold num_robots points");
  }
  for (const Vec2& start : starts) {
    if (!(start.norm() <= region_radius)) return fail("a start outside the region");
  }
  return true;
}

bool CircleScenario::operator==(const CircleScenario& other) const {
  return steps == other.steps && seed == other.seed && dt == other.dt &&
         num_sensors == other.num_sensors && radius == other.radius &&
         range_sigma == other.range_sigma && num_robots == other.num_robots &&
         region_radius == other.region_radius && speed == other.speed &&
         acceleration_noise == other.acceleration_noise && max_speed == other.max_speed &&
         starts == other.starts && odometry_sigma == other.odometry_sigma &&
         initial_sigma == other.initial_sigma;
}

CircleScenario ParseCircleScenario(const std::string& text, const std::string& source) {
  const YamlReader root = YamlReader::Parse(text, source);
  root.RejectUnknownKeys(
      {"steps", "seed", "dt", "sensors", "robots", "odometry_sigma", "initial_sigma"});
  CircleScenario scenario;
  scenario.source = source;
  if (std::optional<YamlReader> steps = root.Find("steps")) {
    scenario.steps = internal::ReadSteps(*steps);
  }
  if (std::optional<YamlReader> seed = root.Find("seed")) scenario.seed = seed->Seed();
  if (std::optional<YamlReader> dt = root.Find("dt")) scenario.dt = dt->Number(1e-9, kMaxLength);

  std::optional<YamlReader> sensor_count;
  std::optional<YamlReader> sensor_radius;
  if (std::optional<YamlReader> sensors = root.Find("sensors")) {
    sensors->RejectUnknownKeys({"count", "radius", "sigma"});
    if ((sensor_count = sensors->Find("count"))) {
      scenario.num_sensors = static_cast<int>(sensor_count->Integer(4, kMaxSensors));
      if (scenario.num_sensors % 4 != 0) {
        sensor_count->Fail(
            "must be a multiple of 4 (circle-1.42 pairs sensors a quarter turn "
            "apart), got " +
            std::to_string(scenario.num_sensors));
      }
    }
    if ((sensor_radius = sensors->Find("radius"))) {
      scenario.radius = sensor_radius->Number(1e-9, kMaxLength);
    }
    if (std::optional<YamlReader> sigma = sensors->Find("sigma")) {
      scenario.range_sigma = sigma->Number(0, kMaxLength);
    }
  }
  const int max_robots = scenario.num_sensors / 2;

  std::optional<YamlReader> robot_count;
  std::optional<YamlReader> region_radius;
  if (std::optional<YamlReader> robots = root.Find("robots")) {
    robots->RejectUnknownKeys(
        {"count", "region_radius", "speed", "acceleration_noise", "max_speed", "start"});
    if ((robot_count = robots->Find("count"))) {
      scenario.num_robots = static_cast<int>(robot_count->Integer(1, max_robots));
    }
    if ((region_radius = robots->Find("region_radius"))) {
      scenario.region_radius = region_radius->Number(1e-9, kMaxLength);
    }
    if (std::optional<YamlReader> speed = robots->Find("speed")) {
      scenario.speed = speed->Number(0, kMaxLength);
    }
    if (std::optional<YamlReader> noise = robots->Find("acceleration_noise")) {
      scenario.acceleration_noise = noise->Number(0, kMaxLength);
    }
    if (std::optional<YamlReader> max_speed = robots->Find("max_speed")) {
      scenario.max_speed = max_speed->Number(1e-9, kMaxLength);
    }
    if (!(scenario.region_radius < scenario.radius)) {
      (region_radius ? *region_radius : *robots)
          .Fail("region_radius must be below the sensors' radius " +
                internal::FormatNumber(scenario.radius) + " m, got " +
                internal::FormatNumber(scenario.region_radius));
    }
    if (std::optional<YamlReader> start = robots->Find("start")) {
      const int listed =
          robot_count ? scenario.num_robots : static_cast<int>(start->Elements().size());
      if (!robot_count && (listed < 1 || listed > max_robots)) {
        start->Fail("must list 1 to " + std::to_string(max_robots) +
                    " points (two sensors a robot), got " + std::to_string(listed));
      }
      scenario.num_robots = listed;
      scenario.starts = internal::ReadStarts(*start, listed,
                                             Region::Circle(Vec2::Zero(), scenario.region_radius));
    }
  }
  // The defaults against a changed sensor count or radius.
  if (scenario.num_robots > max_robots && sensor_count) {
    sensor_count->Fail("must be at least " + std::to_string(2 * scenario.num_robots) +
                       ", two sensors a robot (robots.count " +
                       std::to_string(scenario.num_robots) + ")");
  }
  if (!(scenario.region_radius < scenario.radius) && sensor_radius) {
    sensor_radius->Fail("must exceed robots.region_radius " +
                        internal::FormatNumber(scenario.region_radius) + " m");
  }
  if (std::optional<YamlReader> odometry = root.Find("odometry_sigma")) {
    scenario.odometry_sigma = odometry->Number(0, kMaxLength);
  }
  if (std::optional<YamlReader> initial = root.Find("initial_sigma")) {
    scenario.initial_sigma = initial->Number(0, kMaxLength);
  }
  return scenario;
}

CircleScenario LoadCircleScenario(const std::string& path, std::int64_t max_input_bytes) {
  return ParseCircleScenario(io::ReadTextFile(path, max_input_bytes), path);
}

Scene CircleScene(const CircleScenario& scenario) {
  Scene scene;
  for (int s = 0; s < scenario.num_sensors; ++s) {
    const double angle = kTwoPi * s / scenario.num_sensors;
    Sensor sensor = Sensor::Range(scenario.radius * Vec2(std::cos(angle), std::sin(angle)));
    if (scenario.range_sigma > 0) sensor.sigma = scenario.range_sigma;
    scene.sensors.push_back(sensor);
  }
  return scene;
}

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

  ExperimentResult result;
  result.experiment = "circle";
  result.scenario = scenario.source;
  result.steps = steps;
  result.seed = scenario.seed;
  result.num_targets = robots;
  TrajectoryOptions motion;
  motion.region = region;
  motion.motion = TruthMotion::kConstantVelocity;
  motion.dt = scenario.dt;
  motion.acceleration_noise = scenario.acceleration_noise;
  motion.max_speed = scenario.max_speed;
  result.truth = GenerateTrajectories(
      motion, internal::MakeStarts(scenario.starts, robots, region, scenario.speed, scenario.seed),
      steps - 1, scenario.seed);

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
  const std::unique_ptr<ErrorMetric> metric = registries.metrics.Create("range-gdop");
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
