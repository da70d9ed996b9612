// The demo scenario's YAML reader (the format: demo_scenario.h and
// docs/scenarios.md). Every field goes through YamlReader, so every error is
// one "<file>:<line>: /<path>: <what>" line, and every map rejects the keys
// it does not list.
#include "foa/simulation/demo_scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/io/text_file.h"
#include "foa/simulation/common_random_numbers.h"
#include "internal/yaml_reader.h"

namespace foa::simulation {
namespace {

using internal::FormatNumber;
using internal::FormatPoint;
using internal::kMaxLength;
using internal::YamlReader;

constexpr long long kMaxSteps = 100'000'000;
constexpr long long kMaxParticles = 10'000'000;
// Cameras or targets one scatter block may draw.
constexpr long long kMaxScatterCount = 1'000'000;
constexpr double kDefaultJitter = 0.3;
// The shortest time step, s (the circle experiment's too).
constexpr double kMinTimeStep = 1e-9;

// The scatter draws are CommonRandomNumbers keyed by (index, stream, attempt,
// channel) on these pseudo-sensor streams: apart from each other, from the
// truth's (-1) and from every real sensor's (>= 0), so one seed serves all.
constexpr int kScatterCameraStream = -2;
constexpr int kScatterTargetStream = -3;
enum Channel { kChannelX = 0, kChannelY = 1, kChannelHeading = 2 };

// A length, speed or noise level that may be 0: in [0, kMaxLength].
double NonNegative(const YamlReader& node) {
  const double value = node.NumberAtMost(kMaxLength);
  if (!(value >= 0)) node.Fail("must be a finite number >= 0, got " + FormatNumber(value));
  return value;
}

std::string NonEmptyString(const YamlReader& node) {
  std::string text = node.String();
  if (text.empty()) node.Fail("must be a non-empty string");
  return text;
}

// fov_deg, in (0, 360] degrees, as radians (foa::Radians: 360 is exactly
// 2 pi, so omnidirectional).
double FieldOfView(const YamlReader& node) {
  const double degrees = node.Number();
  if (!(degrees > 0 && degrees <= 360)) {
    node.Fail("must be in (0, 360], got " + FormatNumber(degrees));
  }
  return Radians(degrees);
}

// delta_0: a number >= 0, or .inf (every finite-error pair is valid).
double Threshold(const YamlReader& node) {
  const double value = node.Number();
  if (!(value >= 0)) node.Fail("must be a number >= 0 or .inf, got " + FormatNumber(value));
  return value;
}

Region ReadRegion(const YamlReader& node) {
  Region region;
  if (node.Has("center") || node.Has("radius")) {
    node.RejectUnknownKeys({"center", "radius"});
    const Vec2 center = node.Child("center").Point();  // in file order, for the first error
    region = Region::Circle(center, node.Child("radius").Positive());
  } else {
    node.RejectUnknownKeys({"min", "max"});
    const Vec2 min = node.Child("min").Point();
    region = Region::Box(min, node.Child("max").Point());
  }
  std::string why;
  if (!region.IsValid(&why)) node.Fail(why);
  return region;
}

std::string DescribeRegion(const Region& region) {
  if (region.shape == Region::Shape::kDisc) {
    return "disc of centre " + FormatPoint(region.center) + " and radius " +
           FormatNumber(region.radius);
  }
  return "box from " + FormatPoint(region.min) + " to " + FormatPoint(region.max);
}

// The `motion` map into `options` (whose region and dt are read elsewhere).
void ReadMotion(const YamlReader& node, TrajectoryOptions* options) {
  std::string model = "random-walk";
  if (const auto model_node = node.Find("model")) {
    model = model_node->Choice({"random-walk", "constant-velocity"});
  }
  if (model == "random-walk") {
    node.RejectUnknownKeys({"model", "step_sigma"});
    options->motion = TruthMotion::kRandomWalk;
    if (const auto sigma = node.Find("step_sigma")) options->step_sigma = NonNegative(*sigma);
    return;
  }
  node.RejectUnknownKeys({"model", "acceleration_noise", "max_speed"});
  options->motion = TruthMotion::kConstantVelocity;
  if (const auto noise = node.Find("acceleration_noise")) {
    options->acceleration_noise = NonNegative(*noise);
  }
  if (const auto speed = node.Find("max_speed")) options->max_speed = speed->Positive();
}

filters::ResamplingScheme ReadResampling(const YamlReader& node) {
  const std::string name = node.Choice({"systematic", "stratified", "residual", "multinomial"});
  for (const filters::ResamplingScheme scheme :
       {filters::ResamplingScheme::kSystematic, filters::ResamplingScheme::kStratified,
        filters::ResamplingScheme::kResidual, filters::ResamplingScheme::kMultinomial}) {
    if (name == filters::ResamplingSchemeName(scheme)) return scheme;
  }
  node.Fail("unknown resampling scheme '" + name + "'");
}

void ReadFilter(const YamlReader& node, DemoScenario* scenario) {
  node.RejectUnknownKeys({"particles", "initial_sigma", "resampling"});
  if (const auto particles = node.Find("particles")) {
    scenario->particles_per_target = static_cast<int>(particles->Integer(1, kMaxParticles));
  }
  if (const auto sigma = node.Find("initial_sigma")) scenario->initial_sigma = sigma->Positive();
  if (const auto resampling = node.Find("resampling")) {
    scenario->resampling = ReadResampling(*resampling);
  }
}

// The strategy names, and each one's line for the demo's name check.
void ReadStrategies(const YamlReader& node, DemoScenario* scenario) {
  const std::vector<YamlReader> elements = node.Elements();
  if (elements.empty()) node.Fail("must list at least one strategy");
  std::vector<std::string>& names = scenario->strategies;
  names.clear();
  scenario->strategy_lines.clear();
  for (const YamlReader& element : elements) {
    std::string name = NonEmptyString(element);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) {
        element.Fail("duplicate strategy '" + name + "' (also " + elements[i].path() + ")");
      }
    }
    names.push_back(std::move(name));
    scenario->strategy_lines.push_back(element.line());
  }
}

// The keys a bearing camera shares with a scatter block.
void ReadBearingOptics(const YamlReader& node, Sensor* sensor) {
  if (const auto fov = node.Find("fov_deg")) sensor->field_of_view = FieldOfView(*fov);
  if (const auto range = node.Find("range")) sensor->max_range = range->Positive();
  if (const auto sigma = node.Find("sigma_deg")) sensor->sigma = Radians(sigma->Positive());
}

Sensor ReadCamera(const YamlReader& node) {
  std::string kind = "bearing";
  if (const auto kind_node = node.Find("kind")) kind = kind_node->Choice({"bearing", "range"});
  Sensor sensor;
  if (kind == "bearing") {
    node.RejectUnknownKeys({"kind", "position", "heading_deg", "fov_deg", "range", "sigma_deg"});
    sensor = Sensor::Bearing(node.Child("position").Point());
    if (const auto heading = node.Find("heading_deg")) sensor.heading = Radians(heading->Number());
    ReadBearingOptics(node, &sensor);
  } else {
    node.RejectUnknownKeys({"kind", "position", "range", "sigma"});
    sensor = Sensor::Range(node.Child("position").Point());
    if (const auto range = node.Find("range")) sensor.max_range = range->Positive();
    if (const auto sigma = node.Find("sigma")) sensor.sigma = sigma->Positive();
  }
  std::string why;
  if (!sensor.IsValid(&why)) node.Fail(why);
  return sensor;
}

struct Grid {
  int rows = 1;
  int cols = 1;
};

// The rows x cols grid over a width x height box with rows * cols >= count
// whose cells are closest to square: for each number of columns, the fewest
// rows that hold `count`; of those, the cell with the smallest long/short side
// ratio, the fewest columns on a tie. O(count). The ratio is compared as
// |log(width / cols) - log(height / rows)|, which stays finite where the
// ratio itself overflows (a box of 10^9 by 10^-300); the single column holds
// every camera whatever the comparisons say.
Grid ChooseGrid(int count, double width, double height) {
  Grid best{count, 1};
  double best_elongation = std::numeric_limits<double>::infinity();
  for (int cols = 1; cols <= count; ++cols) {
    const int rows = (count + cols - 1) / cols;
    const double elongation =
        std::abs((std::log(width) - std::log(cols)) - (std::log(height) - std::log(rows)));
    // The margin keeps a tie a tie despite rounding (5/4 against 1/(4/5)).
    if (elongation < best_elongation - 1e-12) {
      best = {rows, cols};
      best_elongation = elongation;
    }
  }
  return best;
}

// scatter_cameras: `count` bearing cameras in the first `count` cells of a
// grid over the region's bounding box whose centres lie in the region, in
// row-major order from the lower-left cell (left to right, then bottom to
// top), each at its cell's centre plus a uniform offset of up to `jitter`
// cells per axis (the centre itself where the offset would leave the
// region), heading uniform in [0, 2 pi). A box's grid has `count` cells; a
// disc's the fewest whose centres in the disc number `count`.
void ScatterCameras(const YamlReader& node, const Region& region, const CommonRandomNumbers& draws,
                    std::vector<Sensor>* sensors) {
  node.RejectUnknownKeys({"count", "fov_deg", "range", "sigma_deg", "jitter"});
  const int count = static_cast<int>(node.Child("count").Integer(1, kMaxScatterCount));
  double jitter = kDefaultJitter;
  if (const auto jitter_node = node.Find("jitter")) jitter = jitter_node->Number(0, 0.5);
  Sensor prototype = Sensor::Bearing(Vec2::Zero());
  ReadBearingOptics(node, &prototype);

  const Vec2 size = region.max - region.min;  // the bounding box, for a disc too
  // The cells' centres (clamped: a cell's far edge may round past the box's
  // by an ulp) in the region, from a grid of `cells` cells.
  Grid grid;
  Vec2 cell = Vec2::Zero();
  std::vector<int> inside;  // row-major cell numbers
  auto lay = [&](int cells) {
    grid = ChooseGrid(cells, size.x(), size.y());
    cell = Vec2(size.x() / grid.cols, size.y() / grid.rows);
    inside.clear();
    for (int k = 0; k < grid.rows * grid.cols && static_cast<int>(inside.size()) < count; ++k) {
      const Vec2 centre = region.min + Vec2((k % grid.cols + 0.5) * cell.x(),
                                            (k / grid.cols + 0.5) * cell.y());
      if (region.Contains(centre.cwiseMax(region.min).cwiseMin(region.max))) inside.push_back(k);
    }
  };
  lay(count);
  // A disc holds about pi / 4 of its square's cells: grow the grid until
  // `count` centres fall inside (each step adds at least one cell). Only a
  // disc too small for its coordinates' precision can hold fewer.
  const long long max_cells = 4LL * count + 64;
  for (long long cells = count; static_cast<int>(inside.size()) < count;) {
    cells += std::max(1, (count - static_cast<int>(inside.size())) * 4 / 3);
    if (cells > max_cells) {
      node.Child("count").Fail("the region holds too few distinct points for " +
                               std::to_string(count) + " cameras at this precision");
    }
    lay(static_cast<int>(cells));
  }
  for (int k = 0; k < count; ++k) {
    const int row = inside[k] / grid.cols;
    const int col = inside[k] % grid.cols;
    // Uniform(...) is in (0, 1), so each offset is in (-jitter, jitter) cells.
    const double dx = 2.0 * draws.Uniform(k, kScatterCameraStream, 0, kChannelX) - 1.0;
    const double dy = 2.0 * draws.Uniform(k, kScatterCameraStream, 0, kChannelY) - 1.0;
    auto at = [&](double offset_x, double offset_y) -> Vec2 {
      return Vec2(region.min.x() + (col + 0.5 + offset_x) * cell.x(),
                  region.min.y() + (row + 0.5 + offset_y) * cell.y())
          .cwiseMax(region.min)
          .cwiseMin(region.max);
    };
    Sensor camera = prototype;
    camera.position = at(jitter * dx, jitter * dy);
    if (!region.Contains(camera.position)) camera.position = at(0, 0);
    camera.heading = kTwoPi * draws.Uniform(k, kScatterCameraStream, 0, kChannelHeading);
    sensors->push_back(camera);
  }
}

TargetStart ReadTarget(const YamlReader& node, const Region& region) {
  node.RejectUnknownKeys({"position", "velocity"});
  const YamlReader position = node.Child("position");
  TargetStart target;
  target.position = position.Point();
  if (!region.Contains(target.position)) {
    position.Fail(FormatPoint(target.position) + " is outside the region (" +
                  DescribeRegion(region) + ")");
  }
  if (const auto velocity = node.Find("velocity")) target.velocity = velocity->Point();
  return target;
}

// scatter_targets: `count` targets uniform in the region (Region::UniformPoint;
// try `attempt` of target k is keyed by both), each moving at `speed` in a
// uniform direction (drawn even at speed 0, so the positions do not depend on
// the speed).
void ScatterTargets(const YamlReader& node, const Region& region, const CommonRandomNumbers& draws,
                    std::vector<TargetStart>* targets) {
  node.RejectUnknownKeys({"count", "speed"});
  const int count = static_cast<int>(node.Child("count").Integer(1, kMaxScatterCount));
  double speed = 0.0;
  if (const auto speed_node = node.Find("speed")) speed = NonNegative(*speed_node);
  for (int k = 0; k < count; ++k) {
    TargetStart target;
    target.position = region.UniformPoint([&draws, k](int attempt, int axis) {
      return draws.Uniform(k, kScatterTargetStream, attempt, axis == 0 ? kChannelX : kChannelY);
    });
    const double direction = kTwoPi * draws.Uniform(k, kScatterTargetStream, 0, kChannelHeading);
    target.velocity = speed * Vec2(std::cos(direction), std::sin(direction));
    targets->push_back(target);
  }
}

// The occluder read from `shape` (the value under its disc/polygon/segment
// key), checked by foa::IsValid.
Occluder Checked(Occluder occluder, const YamlReader& shape) {
  std::string why;
  if (!IsValid(occluder, &why)) shape.Fail(why);
  return occluder;
}

// One of {disc: {center, radius}}, {polygon: [[x, y], ...]}, {segment: [[x, y], [x, y]]}.
Occluder ReadOccluder(const YamlReader& node) {
  node.RejectUnknownKeys({"disc", "polygon", "segment"});
  const int shapes = int{node.Has("disc")} + int{node.Has("polygon")} + int{node.Has("segment")};
  if (shapes != 1) node.Fail("must have exactly one of disc, polygon, segment");
  if (const auto disc = node.Find("disc")) {
    disc->RejectUnknownKeys({"center", "radius"});
    // A negative radius is foa::IsValid's to report, at the disc.
    return Checked(
        Disc{disc->Child("center").Point(), disc->Child("radius").NumberAtMost(kMaxLength)}, *disc);
  }
  if (const auto polygon = node.Find("polygon")) {
    Polygon shape;
    for (const YamlReader& vertex : polygon->Elements()) shape.vertices.push_back(vertex.Point());
    return Checked(std::move(shape), *polygon);
  }
  const YamlReader segment = node.Child("segment");
  const std::vector<YamlReader> ends = segment.Elements();
  if (ends.size() != 2) segment.Fail("must be two points [[x, y], [x, y]]");
  return Checked(Segment{ends[0].Point(), ends[1].Point()}, segment);
}

}  // namespace

DemoScenario ParseDemoScenario(const std::string& text, const std::string& source) {
  const YamlReader root = YamlReader::Parse(text, source);
  root.RejectUnknownKeys({"name", "steps", "seed", "dt", "threshold", "metric", "strategies",
                          "region", "motion", "filter", "cameras", "scatter_cameras", "occluders",
                          "targets", "scatter_targets"});
  DemoScenario scenario;
  scenario.source = source;
  if (const auto name = root.Find("name")) scenario.name = NonEmptyString(*name);
  if (const auto steps = root.Find("steps")) {
    scenario.steps = static_cast<int>(steps->Integer(1, kMaxSteps));
  }
  if (const auto seed = root.Find("seed")) scenario.seed = seed->Seed();
  if (const auto threshold = root.Find("threshold")) scenario.threshold = Threshold(*threshold);
  if (const auto metric = root.Find("metric")) {
    scenario.metric = NonEmptyString(*metric);
    scenario.metric_line = metric->line();
  }
  if (const auto strategies = root.Find("strategies")) ReadStrategies(*strategies, &scenario);

  TrajectoryOptions& motion = scenario.motion;
  motion.region = Region::Box({0, 0}, {100, 100});
  if (const auto region = root.Find("region")) motion.region = ReadRegion(*region);
  // At least kMinTimeStep: the filters' diffusion step_sigma^2 / dt stays finite.
  if (const auto dt = root.Find("dt")) motion.dt = dt->Number(kMinTimeStep, kMaxLength);
  if (const auto motion_node = root.Find("motion")) ReadMotion(*motion_node, &motion);
  std::string why;
  FOA_CHECK(motion.IsValid(&why)) << "every motion field was range-checked above: " << why;
  if (const auto filter = root.Find("filter")) ReadFilter(*filter, &scenario);

  const CommonRandomNumbers draws(scenario.seed);
  std::vector<Sensor>& sensors = scenario.scene.sensors;
  if (const auto cameras = root.Find("cameras")) {
    for (const YamlReader& camera : cameras->Elements()) sensors.push_back(ReadCamera(camera));
  }
  if (const auto scatter = root.Find("scatter_cameras")) {
    ScatterCameras(*scatter, motion.region, draws, &sensors);
  }
  if (sensors.size() < 2) {
    root.Fail("needs at least 2 cameras in cameras and scatter_cameras together, got " +
              std::to_string(sensors.size()));
  }
  if (const auto occluders = root.Find("occluders")) {
    for (const YamlReader& occluder : occluders->Elements()) {
      scenario.scene.occluders.push_back(ReadOccluder(occluder));
    }
  }

  if (const auto targets = root.Find("targets")) {
    for (const YamlReader& target : targets->Elements()) {
      scenario.targets.push_back(ReadTarget(target, motion.region));
    }
  }
  if (const auto scatter = root.Find("scatter_targets")) {
    ScatterTargets(*scatter, motion.region, draws, &scenario.targets);
  }
  if (scenario.targets.empty()) {
    root.Fail("needs at least 1 target in targets and scatter_targets together, got 0");
  }
  return scenario;
}

DemoScenario LoadDemoScenario(const std::string& path, std::int64_t max_input_bytes) {
  return ParseDemoScenario(io::ReadTextFile(path, max_input_bytes), path);
}

DemoScenario DefaultDemoScenario() {
  return ParseDemoScenario(DefaultDemoScenarioText(), "embedded default");
}

}  // namespace foa::simulation
