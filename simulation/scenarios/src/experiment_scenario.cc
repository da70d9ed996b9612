// The scenarios of the two experiments (experiment_scenario.h): their
// checks, their YAML readers and their scenes.
#include "foa/simulation/experiment_scenario.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "foa/io/text_file.h"
#include "foa/simulation/region.h"
#include "internal/yaml_reader.h"

namespace foa::simulation {
namespace {

using internal::kMaxLength;
using internal::YamlReader;

// The exact optimum of step 0 (branch and bound) grows fast with the size:
// 32 cameras and 16 targets take about a second, 32 sensors and 16 robots a
// few seconds.
constexpr long long kMaxCameras = 32;
constexpr long long kMaxSensors = 32;

// `steps` in [1, kMaxExperimentSteps].
int ReadSteps(const YamlReader& node) {
  return static_cast<int>(node.Integer(1, kMaxExperimentSteps));
}

// A list of `count` points inside `region`, or the error at the list (wrong
// length) or at the point (outside).
std::vector<Vec2> ReadStarts(const YamlReader& node, int count, const Region& region) {
  const std::vector<YamlReader> elements = node.Elements();
  if (static_cast<int>(elements.size()) != count) {
    node.Fail("must list " + std::to_string(count) + " points, one a target, got " +
              std::to_string(elements.size()));
  }
  std::vector<Vec2> starts;
  starts.reserve(elements.size());
  for (const YamlReader& element : elements) {
    const Vec2 point = element.Point();
    if (!region.Contains(point)) element.Fail("must lie inside the region");
    starts.push_back(point);
  }
  return starts;
}

}  // namespace

bool LineScenario::IsValid(std::string* why) const {
  const auto fail = [why](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  const int cameras = static_cast<int>(camera_x.size());
  if (steps < 1 || steps > kMaxExperimentSteps) return fail("steps out of range");
  if (cameras < 2 || cameras > kMaxCameras) {
    return fail("need 2 to " + std::to_string(kMaxCameras) + " cameras");
  }
  std::vector<double> sorted = camera_x;
  std::sort(sorted.begin(), sorted.end());
  if (!std::all_of(sorted.begin(), sorted.end(), [](double x) { return std::isfinite(x); }) ||
      std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    return fail("camera positions must be finite and distinct");
  }
  if (num_targets < 1 || num_targets > cameras / 2) {
    return fail("num_targets must be in [1, cameras / 2]");
  }
  if (!(bearing_sigma_deg >= 0) || !std::isfinite(bearing_sigma_deg)) {
    return fail("bearing_sigma_deg must be finite and >= 0");
  }
  const Region region = Region::Box(region_min, region_max);
  std::string region_why;
  if (!region.IsValid(&region_why)) return fail("region: " + region_why);
  if (!(region_min.y() > 0)) return fail("the region must lie in front: min y > 0");
  if (!(step_sigma >= 0) || !std::isfinite(step_sigma)) return fail("step_sigma must be >= 0");
  if (!starts.empty() && static_cast<int>(starts.size()) != num_targets) {
    return fail("starts must hold num_targets points");
  }
  for (const Vec2& start : starts) {
    if (!region.Contains(start)) return fail("a start outside the region");
  }
  return true;
}

bool LineScenario::operator==(const LineScenario& other) const {
  return steps == other.steps && seed == other.seed && camera_x == other.camera_x &&
         bearing_sigma_deg == other.bearing_sigma_deg && num_targets == other.num_targets &&
         region_min == other.region_min && region_max == other.region_max &&
         step_sigma == other.step_sigma && starts == other.starts && greedy == other.greedy;
}

LineScenario ParseLineScenario(const std::string& text, const std::string& source) {
  const YamlReader root = YamlReader::Parse(text, source);
  root.RejectUnknownKeys({"steps", "seed", "cameras", "targets", "greedy"});
  LineScenario scenario;
  scenario.source = source;
  if (std::optional<YamlReader> steps = root.Find("steps")) {
    scenario.steps = ReadSteps(*steps);
  }
  if (std::optional<YamlReader> seed = root.Find("seed")) scenario.seed = seed->Seed();

  std::optional<YamlReader> camera_list;
  if (std::optional<YamlReader> cameras = root.Find("cameras")) {
    cameras->RejectUnknownKeys({"x", "sigma_deg"});
    if ((camera_list = cameras->Find("x"))) {
      const std::vector<YamlReader> elements = camera_list->Elements();
      if (elements.size() < 2 || static_cast<long long>(elements.size()) > kMaxCameras) {
        camera_list->Fail("must list 2 to " + std::to_string(kMaxCameras) +
                          " camera positions, got " + std::to_string(elements.size()));
      }
      scenario.camera_x.clear();
      for (const YamlReader& element : elements) {
        const double x = element.Number(-kMaxLength, kMaxLength);
        if (std::find(scenario.camera_x.begin(), scenario.camera_x.end(), x) !=
            scenario.camera_x.end()) {
          element.Fail("a second camera at the same position");
        }
        scenario.camera_x.push_back(x);
      }
    }
    if (std::optional<YamlReader> sigma = cameras->Find("sigma_deg")) {
      scenario.bearing_sigma_deg = sigma->Number(0, 90);
    }
  }
  const int max_targets = static_cast<int>(scenario.camera_x.size()) / 2;

  std::optional<YamlReader> count;
  if (std::optional<YamlReader> targets = root.Find("targets")) {
    targets->RejectUnknownKeys({"count", "region", "step_sigma", "start"});
    if ((count = targets->Find("count"))) {
      scenario.num_targets = static_cast<int>(count->Integer(1, max_targets));
    }
    if (std::optional<YamlReader> region = targets->Find("region")) {
      region->RejectUnknownKeys({"min", "max"});
      const YamlReader min = region->Child("min");
      scenario.region_min = min.Point();
      scenario.region_max = region->Child("max").Point();
      if (!(scenario.region_min.array() < scenario.region_max.array()).all()) {
        region->Fail("min must be below max on both axes");
      }
      if (!(scenario.region_min.y() > 0)) {
        min.Fail("must lie in front of the cameras (y > 0), the paper's clearance");
      }
    }
    if (std::optional<YamlReader> step = targets->Find("step_sigma")) {
      scenario.step_sigma = step->Number(0, kMaxLength);
    }
    if (std::optional<YamlReader> start = targets->Find("start")) {
      // Without `count` the list sets it.
      const int listed = count ? scenario.num_targets : static_cast<int>(start->Elements().size());
      if (!count && (listed < 1 || listed > max_targets)) {
        start->Fail("must list 1 to " + std::to_string(max_targets) +
                    " points (two cameras a target), got " + std::to_string(listed));
      }
      scenario.num_targets = listed;
      scenario.starts =
          ReadStarts(*start, listed, Region::Box(scenario.region_min, scenario.region_max));
    }
  }
  if (camera_list && scenario.num_targets > max_targets) {
    // The default count and a short camera list.
    camera_list->Fail("must list at least " + std::to_string(2 * scenario.num_targets) +
                      " cameras, two a target (targets.count " +
                      std::to_string(scenario.num_targets) + ")");
  }
  if (std::optional<YamlReader> greedy = root.Find("greedy")) {
    scenario.greedy = greedy->Choice({"line-greedy", "greedy"}) == "greedy"
                          ? LineScenario::Greedy::kGreedy
                          : LineScenario::Greedy::kLineGreedy;
  }
  return scenario;
}

LineScenario LoadLineScenario(const std::string& path, std::int64_t max_input_bytes) {
  return ParseLineScenario(io::ReadTextFile(path, max_input_bytes), path);
}

Scene LineScene(const LineScenario& scenario) {
  Scene scene;
  for (double x : scenario.camera_x) {
    Sensor camera = Sensor::Bearing({x, 0.0});
    camera.heading = kPi / 2;
    camera.field_of_view = kPi;
    // Exact bearings (0, or degrees too few to be a radian in a double)
    // keep the declared 1 degree (experiment_scenario.h, warning 3).
    if (Radians(scenario.bearing_sigma_deg) > 0) camera.sigma = Radians(scenario.bearing_sigma_deg);
    scene.sensors.push_back(camera);
  }
  return scene;
}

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
    scenario.steps = ReadSteps(*steps);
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
      scenario.starts =
          ReadStarts(*start, listed, Region::Circle(Vec2::Zero(), scenario.region_radius));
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

}  // namespace foa::simulation
