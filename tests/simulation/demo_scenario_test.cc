// Tests of the demo scenario format (foa/simulation/demo_scenario.h,
// docs/scenarios.md): every field read back, every error located at its
// line and path, scattering deterministic and where it should be, and the
// shipped scenarios valid.
#include "foa/simulation/demo_scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "foa/input_error.h"
#include "foa/io/text_file.h"

namespace foa::simulation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two cameras and a target: lines 1-5 of most files below.
constexpr const char* kBase =
    "cameras:\n"                 // 1
    "  - {position: [0, 0]}\n"   // 2
    "  - {position: [10, 0]}\n"  // 3
    "targets:\n"                 // 4
    "  - {position: [5, 5]}\n";  // 5

DemoScenario Parse(const std::string& text) { return ParseDemoScenario(text, "test.yaml"); }

// The what() of the InputError that parsing `text` throws ("" and a failure
// when it parses).
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

void ExpectSameSensor(const Sensor& a, const Sensor& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.field_of_view, b.field_of_view);
  EXPECT_EQ(a.max_range, b.max_range);
  EXPECT_EQ(a.sigma, b.sigma);
}

void ExpectSameOccluder(const Occluder& a, const Occluder& b) {
  ASSERT_EQ(a.index(), b.index());
  if (const auto* disc = std::get_if<Disc>(&a)) {
    EXPECT_EQ(disc->center, std::get<Disc>(b).center);
    EXPECT_EQ(disc->radius, std::get<Disc>(b).radius);
  } else if (const auto* polygon = std::get_if<Polygon>(&a)) {
    EXPECT_EQ(polygon->vertices, std::get<Polygon>(b).vertices);
  } else {
    EXPECT_EQ(std::get<Segment>(a).from, std::get<Segment>(b).from);
    EXPECT_EQ(std::get<Segment>(a).to, std::get<Segment>(b).to);
  }
}

// Every field but `source`, exactly.
void ExpectSameScenario(const DemoScenario& a, const DemoScenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.scene.sensors.size(), b.scene.sensors.size());
  for (std::size_t i = 0; i < a.scene.sensors.size(); ++i) {
    SCOPED_TRACE("sensor " + std::to_string(i));
    ExpectSameSensor(a.scene.sensors[i], b.scene.sensors[i]);
  }
  ASSERT_EQ(a.scene.occluders.size(), b.scene.occluders.size());
  for (std::size_t i = 0; i < a.scene.occluders.size(); ++i) {
    SCOPED_TRACE("occluder " + std::to_string(i));
    ExpectSameOccluder(a.scene.occluders[i], b.scene.occluders[i]);
  }
  ASSERT_EQ(a.targets.size(), b.targets.size());
  for (std::size_t i = 0; i < a.targets.size(); ++i) {
    EXPECT_EQ(a.targets[i].position, b.targets[i].position) << "target " << i;
    EXPECT_EQ(a.targets[i].velocity, b.targets[i].velocity) << "target " << i;
  }
  const Region& ra = a.motion.region;
  const Region& rb = b.motion.region;
  EXPECT_EQ(ra.shape, rb.shape);
  EXPECT_EQ(ra.min, rb.min);
  EXPECT_EQ(ra.max, rb.max);
  EXPECT_EQ(ra.center, rb.center);
  EXPECT_EQ(ra.radius, rb.radius);
  EXPECT_EQ(a.motion.motion, b.motion.motion);
  EXPECT_EQ(a.motion.dt, b.motion.dt);
  EXPECT_EQ(a.motion.step_sigma, b.motion.step_sigma);
  EXPECT_EQ(a.motion.acceleration_noise, b.motion.acceleration_noise);
  EXPECT_EQ(a.motion.max_speed, b.motion.max_speed);
  EXPECT_EQ(a.particles_per_target, b.particles_per_target);
  EXPECT_EQ(a.initial_sigma, b.initial_sigma);
  EXPECT_EQ(a.resampling, b.resampling);
  EXPECT_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.metric, b.metric);
  EXPECT_EQ(a.strategies, b.strategies);
}

// ---------------------------------------------------------------------------
// Reading every field.

TEST(DemoScenarioTest, EveryFieldIsReadBack) {
  const DemoScenario scenario = Parse(
      "name: crossing\n"
      "steps: 50\n"
      "seed: 18446744073709551615\n"
      "dt: 0.5\n"
      "threshold: 12.5\n"
      "metric: stereo-z-over-b\n"
      "strategies: [greedy, 2-local, exact]\n"
      "region: {center: [50, 40], radius: 30}\n"
      "motion: {model: constant-velocity, acceleration_noise: 0.05, max_speed: 2.5}\n"
      "filter: {particles: 300, initial_sigma: 1.5, resampling: residual}\n"
      "cameras:\n"
      "  - {position: [20, 40], heading_deg: 45, fov_deg: 90, range: 60, sigma_deg: 2}\n"
      "  - {position: [80, 40], heading_deg: -180}\n"
      "  - {kind: range, position: [50, 75], range: 100, sigma: 0.25}\n"
      "occluders:\n"
      "  - {disc: {center: [50, 50], radius: 5}}\n"
      "  - {polygon: [[20, 20], [30, 20], [25, 28]]}\n"
      "  - {segment: [[60, 10], [60, 30]]}\n"
      "targets:\n"
      "  - {position: [30, 40], velocity: [0.5, -0.25]}\n"
      // Distance 30 from the centre (50, 40): on the edge, which is inside.
      "  - {position: [50, 10]}\n");
  EXPECT_EQ(scenario.name, "crossing");
  EXPECT_EQ(scenario.source, "test.yaml");
  EXPECT_EQ(scenario.steps, 50);
  EXPECT_EQ(scenario.seed, std::numeric_limits<std::uint64_t>::max());  // 2^64 - 1
  EXPECT_EQ(scenario.threshold, 12.5);
  EXPECT_EQ(scenario.metric, "stereo-z-over-b");
  EXPECT_EQ(scenario.strategies, (std::vector<std::string>{"greedy", "2-local", "exact"}));
  // Their lines, for the demo's name errors: all three strategies on line 7.
  EXPECT_EQ(scenario.metric_line, 6);
  EXPECT_EQ(scenario.strategy_lines, (std::vector<int>{7, 7, 7}));

  const TrajectoryOptions& motion = scenario.motion;
  EXPECT_EQ(motion.region.shape, Region::Shape::kDisc);
  EXPECT_EQ(motion.region.center, Vec2(50, 40));
  EXPECT_EQ(motion.region.radius, 30.0);
  EXPECT_EQ(motion.motion, TruthMotion::kConstantVelocity);
  EXPECT_EQ(motion.dt, 0.5);
  EXPECT_EQ(motion.acceleration_noise, 0.05);
  EXPECT_EQ(motion.max_speed, 2.5);
  EXPECT_EQ(scenario.particles_per_target, 300);
  EXPECT_EQ(scenario.initial_sigma, 1.5);
  EXPECT_EQ(scenario.resampling, filters::ResamplingScheme::kResidual);

  ASSERT_EQ(scenario.scene.sensors.size(), 3u);
  const Sensor& first = scenario.scene.sensors[0];
  EXPECT_EQ(first.kind, SensorKind::kBearing);
  EXPECT_EQ(first.position, Vec2(20, 40));
  EXPECT_DOUBLE_EQ(first.heading, kPi / 4);        // 45 deg = 45/360 of 2 pi
  EXPECT_DOUBLE_EQ(first.field_of_view, kPi / 2);  // 90 deg = 90/360 of 2 pi
  EXPECT_EQ(first.max_range, 60.0);
  EXPECT_DOUBLE_EQ(first.sigma, kPi / 90);  // 2 deg = 2 pi/180 = 0.0349 rad
  // The second camera takes the defaults: fov 360 deg (exactly 2 pi, so
  // omnidirectional), unlimited range, sigma 1 deg = pi/180 rad.
  const Sensor& second = scenario.scene.sensors[1];
  EXPECT_DOUBLE_EQ(second.heading, -kPi);  // -180 deg
  EXPECT_EQ(second.field_of_view, kTwoPi);
  EXPECT_EQ(second.max_range, kInf);
  EXPECT_DOUBLE_EQ(second.sigma, kPi / 180);
  const Sensor& third = scenario.scene.sensors[2];
  EXPECT_EQ(third.kind, SensorKind::kRange);
  EXPECT_EQ(third.position, Vec2(50, 75));
  EXPECT_EQ(third.max_range, 100.0);
  EXPECT_EQ(third.sigma, 0.25);  // metres: no conversion

  ASSERT_EQ(scenario.scene.occluders.size(), 3u);
  const Disc& disc = std::get<Disc>(scenario.scene.occluders[0]);
  EXPECT_EQ(disc.center, Vec2(50, 50));
  EXPECT_EQ(disc.radius, 5.0);
  EXPECT_EQ(std::get<Polygon>(scenario.scene.occluders[1]).vertices,
            (std::vector<Vec2>{{20, 20}, {30, 20}, {25, 28}}));
  const Segment& segment = std::get<Segment>(scenario.scene.occluders[2]);
  EXPECT_EQ(segment.from, Vec2(60, 10));
  EXPECT_EQ(segment.to, Vec2(60, 30));

  ASSERT_EQ(scenario.targets.size(), 2u);
  EXPECT_EQ(scenario.targets[0].position, Vec2(30, 40));
  EXPECT_EQ(scenario.targets[0].velocity, Vec2(0.5, -0.25));
  EXPECT_EQ(scenario.targets[1].position, Vec2(50, 10));
  EXPECT_EQ(scenario.targets[1].velocity, Vec2(0, 0));
}

TEST(DemoScenarioTest, OmittedFieldsTakeTheDocumentedDefaults) {
  const DemoScenario scenario = Parse(kBase);
  EXPECT_EQ(scenario.name, "default");
  EXPECT_EQ(scenario.steps, 200);
  EXPECT_EQ(scenario.seed, 1u);
  EXPECT_EQ(scenario.threshold, 0.3);  // the shipped scenarios' delta_0
  EXPECT_EQ(scenario.metric, "particle-expected");
  EXPECT_EQ(scenario.metric_line, 0);
  EXPECT_TRUE(scenario.strategy_lines.empty());
  EXPECT_EQ(scenario.strategies, (std::vector<std::string>{"greedy", "2-local", "lagrangian"}));
  EXPECT_EQ(scenario.motion.region.shape, Region::Shape::kBox);
  EXPECT_EQ(scenario.motion.region.min, Vec2(0, 0));
  EXPECT_EQ(scenario.motion.region.max, Vec2(100, 100));
  EXPECT_EQ(scenario.motion.motion, TruthMotion::kRandomWalk);
  EXPECT_EQ(scenario.motion.dt, 1.0);
  EXPECT_EQ(scenario.motion.step_sigma, 1.0);
  EXPECT_EQ(scenario.particles_per_target, 1000);
  EXPECT_EQ(scenario.initial_sigma, 2.0);
  EXPECT_EQ(scenario.resampling, filters::ResamplingScheme::kSystematic);
  EXPECT_TRUE(scenario.scene.occluders.empty());
  ASSERT_EQ(scenario.scene.sensors.size(), 2u);
  EXPECT_EQ(scenario.scene.sensors[0].heading, 0.0);
  EXPECT_EQ(scenario.scene.sensors[0].field_of_view, kTwoPi);
}

TEST(DemoScenarioTest, RandomWalkAndBoxAndInfiniteThreshold) {
  const DemoScenario scenario = Parse(std::string(kBase) +
                                      "region: {min: [-10, 0], max: [20, 8]}\n"
                                      "motion: {model: random-walk, step_sigma: 0.75}\n"
                                      "threshold: .inf\n"
                                      "seed: 0\n");
  EXPECT_EQ(scenario.motion.region.shape, Region::Shape::kBox);
  EXPECT_EQ(scenario.motion.region.min, Vec2(-10, 0));
  EXPECT_EQ(scenario.motion.region.max, Vec2(20, 8));
  EXPECT_EQ(scenario.motion.motion, TruthMotion::kRandomWalk);
  EXPECT_EQ(scenario.motion.step_sigma, 0.75);
  EXPECT_EQ(scenario.threshold, kInf);
  EXPECT_EQ(scenario.seed, 0u);
}

TEST(DemoScenarioTest, EveryResamplingSchemeIsNamed) {
  const std::pair<const char*, filters::ResamplingScheme> schemes[] = {
      {"systematic", filters::ResamplingScheme::kSystematic},
      {"stratified", filters::ResamplingScheme::kStratified},
      {"residual", filters::ResamplingScheme::kResidual},
      {"multinomial", filters::ResamplingScheme::kMultinomial}};
  for (const auto& [name, scheme] : schemes) {
    const DemoScenario scenario =
        Parse(std::string(kBase) + "filter: {resampling: " + name + "}\n");
    EXPECT_EQ(scenario.resampling, scheme) << name;
  }
}

// ---------------------------------------------------------------------------
// Errors: each at its line and path. `where` is the exact start of what();
// `what` is the whole rest when `exact`, else a part of it.

struct ErrorCase {
  const char* name;
  std::string text;
  const char* where;
  const char* what;
  bool exact = false;
};

class DemoScenarioErrorTest : public testing::TestWithParam<ErrorCase> {};

TEST_P(DemoScenarioErrorTest, NamesLineAndPath) {
  const ErrorCase& c = GetParam();
  const std::string error = ErrorOf(c.text);
  ASSERT_EQ(error.substr(0, std::string(c.where).size()), c.where) << error;
  const std::string rest = error.substr(std::string(c.where).size());
  if (c.exact) {
    EXPECT_EQ(rest, c.what);
  } else {
    EXPECT_NE(rest.find(c.what), std::string::npos) << error;
  }
}

std::string WithBase(const char* tail) { return std::string(kBase) + tail; }

const ErrorCase kErrorCases[] = {
    // Syntax: a second ':' on line 6.
    {"syntax", WithBase("name: a: b\n"), "test.yaml:6: not valid YAML: ", "illegal map value"},
    // An alias stands for the whole value it names: 100,000 aliases of one
    // polygon of 20,000 vertices, 2 MB of text, were read as 2 x 10^9
    // vertices (the demo did not end). Every alias is refused at its line.
    {"alias",
     WithBase("occluders:\n  - {polygon: &p [[0, 0], [1, 0], [0, 1]]}\n  - {polygon: *p}\n"),
     "test.yaml:8: ", "aliases (*name) are not allowed in a scenario: write the value out",
     true},
    {"empty", "", "test.yaml: ", "empty scenario", true},
    {"only_a_comment", "# nothing\n", "test.yaml: ", "empty scenario", true},
    {"root_not_a_map", "- 1\n", "test.yaml:1: ", "must be a map of fields", true},
    // Unknown keys, at every level, on the key's own line.
    {"unknown_root_key", WithBase("step: 3\n"), "test.yaml:6: /step: ", "unknown field 'step'"},
    {"unknown_camera_key",
     "cameras:\n  - {position: [0, 0]}\n  - {position: [10, 0], fov: 90}\n"
     "targets:\n  - {position: [5, 5]}\n",
     "test.yaml:3: /cameras/1/fov: ", "unknown field 'fov'"},
    {"range_sensor_has_no_fov",
     "cameras:\n  - {position: [0, 0]}\n  - {kind: range, position: [10, 0], fov_deg: 90}\n"
     "targets:\n  - {position: [5, 5]}\n",
     "test.yaml:3: /cameras/1/fov_deg: ", "unknown field 'fov_deg'"},
    {"unknown_filter_key", WithBase("filter: {particles: 10, resample: residual}\n"),
     "test.yaml:6: /filter/resample: ", "unknown field 'resample'"},
    {"constant_velocity_has_no_step_sigma",
     WithBase("motion: {model: constant-velocity, step_sigma: 1}\n"),
     "test.yaml:6: /motion/step_sigma: ", "unknown field 'step_sigma'"},
    {"unknown_scatter_key", WithBase("scatter_targets: {count: 2, velocity: 1}\n"),
     "test.yaml:6: /scatter_targets/velocity: ", "unknown field 'velocity'"},
    {"disc_region_has_no_max", WithBase("region: {center: [5, 5], max: [9, 9]}\n"),
     "test.yaml:6: /region/max: ", "unknown field 'max'"},
    {"unknown_occluder", WithBase("occluders:\n  - {circle: {center: [1, 1], radius: 1}}\n"),
     "test.yaml:7: /occluders/0/circle: ", "unknown field 'circle'"},
    // Missing fields: at the map that lacks them.
    {"camera_without_position",
     "cameras:\n  - {position: [0, 0]}\n  - {heading_deg: 90}\n"
     "targets:\n  - {position: [5, 5]}\n",
     "test.yaml:3: /cameras/1: ", "missing field 'position'", true},
    {"target_without_position", WithBase("  - {velocity: [1, 0]}\n"),
     "test.yaml:6: /targets/1: ", "missing field 'position'", true},
    {"scatter_without_count", WithBase("scatter_cameras: {fov_deg: 90}\n"),
     "test.yaml:6: /scatter_cameras: ", "missing field 'count'", true},
    {"disc_without_radius", WithBase("occluders:\n  - {disc: {center: [1, 1]}}\n"),
     "test.yaml:7: /occluders/0/disc: ", "missing field 'radius'", true},
    // Wrong types.
    {"steps_not_a_number", WithBase("steps: many\n"),
     "test.yaml:6: /steps: ", "must be an integer"},
    {"steps_not_an_integer", WithBase("steps: 2.5\n"),
     "test.yaml:6: /steps: ", "must be an integer"},
    {"position_not_a_point", "cameras:\n  - {position: 3}\n",
     "test.yaml:2: /cameras/0/position: ", "must be a point"},
    {"cameras_not_a_list", "cameras: {position: [0, 0]}\n",
     "test.yaml:1: /cameras: ", "must be a list"},
    {"strategies_not_a_list", WithBase("strategies: greedy\n"),
     "test.yaml:6: /strategies: ", "must be a list"},
    {"metric_not_a_string", WithBase("metric: [a, b]\n"),
     "test.yaml:6: /metric: ", "must be a string"},
    {"seed_not_an_integer", WithBase("seed: 1.5\n"),
     "test.yaml:6: /seed: ", "must be an integer in [0, 18446744073709551615], got '1.5'", true},
    // Out of range.
    {"fov_above_360",
     "cameras:\n  - {position: [0, 0]}\n  - {position: [10, 0], fov_deg: 400}\n"
     "targets:\n  - {position: [5, 5]}\n",
     "test.yaml:3: /cameras/1/fov_deg: ", "must be in (0, 360], got 400", true},
    {"fov_zero", "cameras:\n  - {position: [0, 0], fov_deg: 0}\n",
     "test.yaml:2: /cameras/0/fov_deg: ", "must be in (0, 360], got 0", true},
    {"sigma_deg_zero", "cameras:\n  - {position: [0, 0], sigma_deg: 0}\n",
     "test.yaml:2: /cameras/0/sigma_deg: ", "must be a finite number > 0"},
    {"range_negative", "cameras:\n  - {position: [0, 0], range: -1}\n",
     "test.yaml:2: /cameras/0/range: ", "must be a finite number > 0"},
    {"range_sensor_sigma_zero", "cameras:\n  - {kind: range, position: [0, 0], sigma: 0}\n",
     "test.yaml:2: /cameras/0/sigma: ", "must be a finite number > 0"},
    {"unknown_kind", "cameras:\n  - {kind: sonar, position: [0, 0]}\n",
     "test.yaml:2: /cameras/0/kind: ", "must be one of bearing, range"},
    // An infinite heading passes the number check; Sensor::IsValid reports
    // it at the camera.
    {"heading_infinite", "cameras:\n  - {position: [0, 0], heading_deg: .inf}\n",
     "test.yaml:2: /cameras/0: ", "heading: must be finite", true},
    {"steps_zero", WithBase("steps: 0\n"), "test.yaml:6: /steps: ", "must be in [1, 100000000]"},
    {"steps_too_many", WithBase("steps: 100000001\n"),
     "test.yaml:6: /steps: ", "must be in [1, 100000000]"},
    {"particles_too_many", WithBase("filter: {particles: 10000001}\n"),
     "test.yaml:6: /filter/particles: ", "must be in [1, 10000000]"},
    {"initial_sigma_zero", WithBase("filter: {initial_sigma: 0}\n"),
     "test.yaml:6: /filter/initial_sigma: ", "must be a finite number > 0"},
    {"unknown_resampling", WithBase("filter: {resampling: best}\n"),
     "test.yaml:6: /filter/resampling: ",
     "must be one of systematic, stratified, residual, multinomial, got 'best'", true},
    {"seed_negative", WithBase("seed: -1\n"),
     "test.yaml:6: /seed: ", "must be an integer in [0, 18446744073709551615], got '-1'", true},
    {"seed_above_2_to_the_64", WithBase("seed: 18446744073709551616\n"), "test.yaml:6: /seed: ",
     "must be an integer in [0, 18446744073709551615], got '18446744073709551616'", true},
    {"threshold_negative", WithBase("threshold: -0.5\n"),
     "test.yaml:6: /threshold: ", "must be a number >= 0 or .inf, got -0.5", true},
    {"dt_zero", WithBase("dt: 0\n"), "test.yaml:6: /dt: ", "must be in [1e-09, 1e+09], got 0"},
    {"step_sigma_negative", WithBase("motion: {step_sigma: -1}\n"),
     "test.yaml:6: /motion/step_sigma: ", "must be a finite number >= 0, got -1", true},
    {"acceleration_noise_negative",
     WithBase("motion: {model: constant-velocity, acceleration_noise: -0.1}\n"),
     "test.yaml:6: /motion/acceleration_noise: ", "must be a finite number >= 0, got -0.1", true},
    {"max_speed_zero", WithBase("motion: {model: constant-velocity, max_speed: 0}\n"),
     "test.yaml:6: /motion/max_speed: ", "must be a finite number > 0"},
    {"unknown_model", WithBase("motion: {model: brownian}\n"), "test.yaml:6: /motion/model: ",
     "must be one of random-walk, constant-velocity, got 'brownian'", true},
    {"jitter_above_half", WithBase("scatter_cameras: {count: 3, jitter: 0.6}\n"),
     "test.yaml:6: /scatter_cameras/jitter: ", "must be in [0, 0.5]"},
    {"scatter_count_zero", WithBase("scatter_targets: {count: 0}\n"),
     "test.yaml:6: /scatter_targets/count: ", "must be in [1, 1000000]"},
    {"scatter_speed_negative", WithBase("scatter_targets: {count: 1, speed: -2}\n"),
     "test.yaml:6: /scatter_targets/speed: ", "must be a finite number >= 0, got -2", true},
    {"box_region_flat", std::string("region: {min: [0, 0], max: [100, 0]}\n") + kBase,
     "test.yaml:1: /region: ", "min must be below max on both axes", true},
    {"disc_region_radius_zero", WithBase("region: {center: [5, 5], radius: 0}\n"),
     "test.yaml:6: /region/radius: ", "must be a finite number > 0"},
    // Targets inside the region.
    {"target_outside_box", WithBase("  - {position: [150, 5]}\n"),
     "test.yaml:6: /targets/1/position: ",
     "[150, 5] is outside the region (box from [0, 0] to [100, 100])", true},
    // 8^2 + 7^2 = 113 > 10^2.
    {"target_outside_disc",
     std::string("region: {center: [0, 0], radius: 10}\n") +
         "cameras:\n  - {position: [0, 0]}\n  - {position: [1, 0]}\n"
         "targets:\n  - {position: [8, 7]}\n",
     "test.yaml:6: /targets/0/position: ",
     "[8, 7] is outside the region (disc of centre [0, 0] and radius 10)", true},
    // Totals, at the root (whose line is that of its first key).
    {"one_camera", "cameras:\n  - {position: [0, 0]}\ntargets:\n  - {position: [5, 5]}\n",
     "test.yaml:1: ", "needs at least 2 cameras in cameras and scatter_cameras together, got 1",
     true},
    {"no_cameras", "targets:\n  - {position: [5, 5]}\n", "test.yaml:1: ",
     "needs at least 2 cameras in cameras and scatter_cameras together, got 0", true},
    {"no_targets", "cameras:\n  - {position: [0, 0]}\n  - {position: [10, 0]}\n", "test.yaml:1: ",
     "needs at least 1 target in targets and scatter_targets together, got 0", true},
    // Occluders, checked by foa::IsValid at the shape's path.
    {"polygon_with_two_vertices", WithBase("occluders:\n  - {polygon: [[0, 0], [1, 1]]}\n"),
     "test.yaml:7: /occluders/0/polygon: ", "polygon: needs at least 3 vertices", true},
    {"disc_negative_radius",
     WithBase("occluders:\n  - {segment: [[0, 0], [1, 1]]}\n"
              "  - {disc: {center: [1, 1], radius: -2}}\n"),
     "test.yaml:8: /occluders/1/disc: ", "disc: radius must be finite and >= 0", true},
    {"segment_with_three_points", WithBase("occluders:\n  - {segment: [[0, 0], [1, 1], [2, 0]]}\n"),
     "test.yaml:7: /occluders/0/segment: ", "must be two points [[x, y], [x, y]]", true},
    {"occluder_with_two_shapes",
     WithBase("occluders:\n  - {disc: {center: [1, 1], radius: 1}, segment: [[0, 0], [1, 1]]}\n"),
     "test.yaml:7: /occluders/0: ", "must have exactly one of disc, polygon, segment", true},
    {"occluder_with_no_shape", WithBase("occluders:\n  - {}\n"),
     "test.yaml:7: /occluders/0: ", "must have exactly one of disc, polygon, segment", true},
    {"polygon_vertex_not_a_point", WithBase("occluders:\n  - {polygon: [[0, 0], [1], [2, 2]]}\n"),
     "test.yaml:7: /occluders/0/polygon/1: ", "must be a point"},
    // Strategies and metric.
    {"duplicate_strategy", WithBase("strategies:\n  - greedy\n  - 2-local\n  - greedy\n"),
     "test.yaml:9: /strategies/2: ", "duplicate strategy 'greedy' (also /strategies/0)", true},
    {"no_strategies", WithBase("strategies: []\n"),
     "test.yaml:6: /strategies: ", "must list at least one strategy", true},
    {"empty_strategy", WithBase("strategies: [greedy, \"\"]\n"),
     "test.yaml:6: /strategies/1: ", "must be a non-empty string", true},
    {"empty_metric", WithBase("metric: \"\"\n"),
     "test.yaml:6: /metric: ", "must be a non-empty string", true},
    {"empty_name", WithBase("name: \"\"\n"), "test.yaml:6: /name: ", "must be a non-empty string",
     true},
    // Numbers whose derived quantities would overflow (docs/reliability.md):
    // every coordinate, length, speed and noise level is at most 1e9. A box
    // of +-1e308 is 2e308 wide, an infinite size (and scatter_targets would
    // never draw a point inside it, nor scatter_cameras a finite camera).
    {"box_region_size_overflows",
     std::string("region: {min: [-1e308, -1e308], max: [1e308, 1e308]}\n") + kBase,
     "test.yaml:1: /region/min: ",
     "must be a point of finite coordinates in [-1e+09, 1e+09], got [-1e+308, -1e+308]", true},
    {"box_region_size_overflows_with_scattered_cameras",
     "region: {min: [-1e308, -1e308], max: [1e308, 1e308]}\nscatter_cameras: {count: 6}\n"
     "targets: [{position: [1, 0]}]\n",
     "test.yaml:1: /region/min: ", "must be a point of finite coordinates"},
    {"disc_region_radius_overflows", WithBase("region: {center: [0, 0], radius: 1e308}\n"),
     "test.yaml:6: /region/radius: ", "must be at most 1e+09, got 1e+308", true},
    // A target at [50, 1e200] in such a region: its squared error overflows.
    {"region_whose_squared_errors_overflow",
     "region: {min: [0, 0], max: [1e300, 1e300]}\ncameras: [{position: [0, 0]}, {position: [10, "
     "0]}]\ntargets: [{position: [50, 1e200]}]\n",
     "test.yaml:1: /region/max: ", "got [1e+300, 1e+300]"},
    {"target_far_outside_the_cameras", WithBase("  - {position: [50, 1e200]}\n"),
     "test.yaml:6: /targets/1/position: ", "got [50, 1e+200]"},
    {"initial_sigma_squared_overflows", WithBase("filter: {initial_sigma: 1e200}\n"),
     "test.yaml:6: /filter/initial_sigma: ", "must be at most 1e+09, got 1e+200", true},
    {"step_sigma_squared_overflows", WithBase("motion: {step_sigma: 1e200}\n"),
     "test.yaml:6: /motion/step_sigma: ", "must be at most 1e+09, got 1e+200", true},
    {"dt_so_short_the_diffusion_overflows", WithBase("dt: 1e-300\n"),
     "test.yaml:6: /dt: ", "must be in [1e-09, 1e+09], got 1e-300", true},
    {"camera_far_outside_the_region",
     "cameras:\n  - {position: [0, 0]}\n  - {position: [1.79e308, 0]}\n",
     "test.yaml:3: /cameras/1/position: ", "got [1.79e+308, 0]"},
    {"occluder_larger_than_the_scene",
     WithBase("occluders:\n  - {disc: {center: [50, 50], radius: 1e300}}\n"),
     "test.yaml:7: /occluders/0/disc/radius: ", "must be at most 1e+09, got 1e+300", true},
    {"speed_overflows", WithBase("scatter_targets: {count: 1, speed: 1e300}\n"),
     "test.yaml:6: /scatter_targets/speed: ", "must be at most 1e+09, got 1e+300", true},
};

INSTANTIATE_TEST_SUITE_P(Cases, DemoScenarioErrorTest, testing::ValuesIn(kErrorCases),
                         [](const testing::TestParamInfo<ErrorCase>& info) {
                           return std::string(info.param.name);
                         });

// ---------------------------------------------------------------------------
// Scattered cameras.

std::vector<Vec2> Positions(const std::vector<Sensor>& sensors) {
  std::vector<Vec2> positions;
  for (const Sensor& sensor : sensors) positions.push_back(sensor.position);
  return positions;
}

// A 60 x 40 box and 5 cameras: the candidate grids (fewest rows for each
// column count) and their cells' long/short side ratio are
//   1 x 5 rows: 60 x 8     -> 7.5
//   2 x 3 rows: 30 x 13.3  -> 2.25
//   3 x 2 rows: 20 x 20    -> 1      (the squarest)
//   4 x 2 rows: 15 x 20    -> 1.33
//   5 x 1 row:  12 x 40    -> 3.33
// so 3 columns and 2 rows of 20 m cells, filled row-major from the lower
// left: centres x = 10, 30, 50 and y = 10, 30, the top row holding two.
TEST(DemoScenarioScatterTest, JitterZeroPutsCamerasAtCellCentres) {
  const DemoScenario scenario = Parse(
      "region: {min: [0, 0], max: [60, 40]}\n"
      "scatter_cameras: {count: 5, jitter: 0}\n"
      "targets: [{position: [1, 1]}]\n");
  EXPECT_EQ(Positions(scenario.scene.sensors),
            (std::vector<Vec2>{{10, 10}, {30, 10}, {50, 10}, {10, 30}, {30, 30}}));
}

// A disc of radius 10 about the origin: its bounding box is 20 x 20, and 4
// cameras make 2 x 2 cells of 10 m (ratio 1, against 4 for 1 x 4 or 4 x 1
// and 1.5 for 3 x 2), centred at -10 + 5 = -5 and -10 + 15 = 5: all four
// 7.07 m from the centre, in the disc, so the grid is not grown.
TEST(DemoScenarioScatterTest, DiscRegionLaysItsGridOverItsBoundingBox) {
  const DemoScenario scenario = Parse(
      "region: {center: [0, 0], radius: 10}\n"
      "scatter_cameras: {count: 4, jitter: 0}\n"
      "targets: [{position: [1, 1]}]\n");
  EXPECT_EQ(Positions(scenario.scene.sensors),
            (std::vector<Vec2>{{-5, -5}, {5, -5}, {-5, 5}, {5, 5}}));
}

// A 10 x 90 strip and 3 cameras: 1 column of 10 x 30 cells (ratio 3)
// beats 2 x 2 (5 x 45, ratio 9) and 3 x 1 (3.3 x 90, ratio 27).
TEST(DemoScenarioScatterTest, TallRegionGetsOneColumn) {
  const DemoScenario scenario = Parse(
      "region: {min: [0, 0], max: [10, 90]}\n"
      "scatter_cameras: {count: 3, jitter: 0}\n"
      "targets: [{position: [1, 1]}]\n");
  EXPECT_EQ(Positions(scenario.scene.sensors), (std::vector<Vec2>{{5, 15}, {5, 45}, {5, 75}}));
}

// A box 1e9 wide and 1e-305 high: every cell's width / height overflows to
// inf, which once left the 1 x 1 grid chosen and 5 of 6 cameras above it.
// Compared as logs, 6 columns of one row win, and every camera is inside.
TEST(DemoScenarioScatterTest, CamerasStayInsideARegionTooFlatForTheCellRatio) {
  const DemoScenario scenario = Parse(
      "region: {min: [0, 0], max: [1e9, 1e-305]}\n"
      "scatter_cameras: {count: 6}\n"
      "targets: [{position: [1, 0]}]\n");
  ASSERT_EQ(scenario.scene.sensors.size(), 6u);
  for (const Sensor& camera : scenario.scene.sensors) {
    EXPECT_TRUE(scenario.motion.region.Contains(camera.position)) << camera.position.transpose();
  }
  EXPECT_LT(scenario.scene.sensors[0].position.x(), 1e9 / 6);
  EXPECT_GT(scenario.scene.sensors[5].position.x(), 5e9 / 6);
}

// A disc of radius 10 and 25 cameras. The 5 x 5 grid over its square (4 m
// cells) has 21 centres inside: its corners (+-8, +-8) are 11.3 m out. The
// grid grows by (25 - 21) * 4 / 3 = 5 cells to 30, laid 5 columns x 6 rows
// (4 x 10/3 m): rows y = +-25/3 keep x in {-4, 0, 4} (16 + 69.4 <= 100),
// the others all 5, so 26 centres are inside and the first 25 are taken:
// camera 0 at (-4, -25/3), camera 24 at (0, 25/3). With jitter every camera
// stays inside too, over many seeds.
TEST(DemoScenarioScatterTest, CamerasOfADiscRegionAreInsideTheDisc) {
  for (const char* jitter : {"0", "0.5"}) {
    for (int seed = 1; seed <= 20; ++seed) {
      const DemoScenario scenario = Parse(
          "seed: " + std::to_string(seed) +
          "\nregion: {center: [0, 0], radius: 10}\n"
          "scatter_cameras: {count: 25, jitter: " +
          jitter +
          "}\n"
          "targets: [{position: [1, 1]}]\n");
      ASSERT_EQ(scenario.scene.sensors.size(), 25u);
      for (const Sensor& camera : scenario.scene.sensors) {
        EXPECT_LE(camera.position.norm(), 10.0) << camera.position.transpose() << ", jitter "
                                                << jitter << ", seed " << seed;
      }
    }
  }
  const DemoScenario laid = Parse(
      "region: {center: [0, 0], radius: 10}\n"
      "scatter_cameras: {count: 25, jitter: 0}\n"
      "targets: [{position: [1, 1]}]\n");
  const std::vector<Vec2> positions = Positions(laid.scene.sensors);
  EXPECT_NEAR(positions[0].x(), -4.0, 1e-12);
  EXPECT_NEAR(positions[0].y(), -25.0 / 3, 1e-12);
  EXPECT_NEAR(positions[24].x(), 0.0, 1e-12);
  EXPECT_NEAR(positions[24].y(), 25.0 / 3, 1e-12);
}

// A 100 x 100 box and 20 cameras: 4 columns x 5 rows (25 x 20 cells) and 5 x 4
// (20 x 25) tie at ratio 1.25; the fewer columns win. Camera 4 opens row 1
// (x = 12.5, y = 30); camera 19 is row 4, column 3 (x = 87.5, y = 90).
TEST(DemoScenarioScatterTest, TieGoesToFewerColumns) {
  const DemoScenario scenario = Parse(
      "scatter_cameras: {count: 20, jitter: 0}\n"
      "targets: [{position: [1, 1]}]\n");
  const std::vector<Vec2> positions = Positions(scenario.scene.sensors);
  ASSERT_EQ(positions.size(), 20u);
  EXPECT_EQ(positions[0], Vec2(12.5, 10));
  EXPECT_EQ(positions[3], Vec2(87.5, 10));
  EXPECT_EQ(positions[4], Vec2(12.5, 30));
  EXPECT_EQ(positions[19], Vec2(87.5, 90));
}

// With jitter 0.3 each camera stays within 0.3 * 20 = 6 m of its centre
// (the grid of JitterZeroPutsCamerasAtCellCentres) on each axis, and takes
// the block's optics.
TEST(DemoScenarioScatterTest, JitteredCamerasStayNearTheirCentres) {
  const DemoScenario scenario = Parse(
      "seed: 11\n"
      "region: {min: [0, 0], max: [60, 40]}\n"
      "scatter_cameras: {count: 5, fov_deg: 90, range: 60, sigma_deg: 2}\n"
      "targets: [{position: [1, 1]}]\n");
  const std::vector<Vec2> centres = {{10, 10}, {30, 10}, {50, 10}, {10, 30}, {30, 30}};
  ASSERT_EQ(scenario.scene.sensors.size(), centres.size());
  bool moved = false;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Sensor& camera = scenario.scene.sensors[i];
    EXPECT_LE(std::abs(camera.position.x() - centres[i].x()), 6.0) << i;
    EXPECT_LE(std::abs(camera.position.y() - centres[i].y()), 6.0) << i;
    moved = moved || camera.position != centres[i];
    EXPECT_GE(camera.heading, 0.0);
    EXPECT_LT(camera.heading, kTwoPi);
    EXPECT_EQ(camera.kind, SensorKind::kBearing);
    EXPECT_DOUBLE_EQ(camera.field_of_view, kPi / 2);
    EXPECT_EQ(camera.max_range, 60.0);
    EXPECT_DOUBLE_EQ(camera.sigma, kPi / 90);
  }
  EXPECT_TRUE(moved);  // the default jitter is 0.3, not 0
}

std::string ScatterText(std::uint64_t seed, int scatter_targets) {
  return "seed: " + std::to_string(seed) +
         "\n"
         "region: {min: [-20, 5], max: [30, 17]}\n"
         "cameras:\n"
         "  - {position: [100, 100], heading_deg: 30}\n"
         "  - {position: [-100, 0]}\n"
         "scatter_cameras: {count: 37, jitter: 0.5, fov_deg: 120}\n"
         "targets:\n"
         "  - {position: [0, 10]}\n"
         "scatter_targets: {count: " +
         std::to_string(scatter_targets) + ", speed: 1.5}\n";
}

TEST(DemoScenarioScatterTest, DeterministicForASeedAndExplicitCamerasFirst) {
  const DemoScenario a = Parse(ScatterText(7, 5));
  const DemoScenario b = Parse(ScatterText(7, 5));
  ExpectSameScenario(a, b);
  ASSERT_EQ(a.scene.sensors.size(), 2u + 37u);
  EXPECT_EQ(a.scene.sensors[0].position, Vec2(100, 100));
  EXPECT_DOUBLE_EQ(a.scene.sensors[0].heading, kPi / 6);
  EXPECT_EQ(a.scene.sensors[1].position, Vec2(-100, 0));
  ASSERT_EQ(a.targets.size(), 1u + 5u);
  EXPECT_EQ(a.targets[0].position, Vec2(0, 10));
}

TEST(DemoScenarioScatterTest, AnotherSeedMovesEveryScatteredCameraAndTarget) {
  const DemoScenario a = Parse(ScatterText(7, 5));
  const DemoScenario b = Parse(ScatterText(8, 5));
  for (std::size_t i = 2; i < a.scene.sensors.size(); ++i) {
    EXPECT_NE(a.scene.sensors[i].position, b.scene.sensors[i].position) << i;
    EXPECT_NE(a.scene.sensors[i].heading, b.scene.sensors[i].heading) << i;
  }
  for (std::size_t i = 1; i < a.targets.size(); ++i) {
    EXPECT_NE(a.targets[i].position, b.targets[i].position) << i;
  }
}

// Cameras and targets draw from separate streams, and target k's draws
// depend on k only: more scattered targets change neither the cameras nor
// the earlier targets.
TEST(DemoScenarioScatterTest, MoreTargetsChangeNeitherCamerasNorEarlierTargets) {
  const DemoScenario few = Parse(ScatterText(3, 4));
  const DemoScenario many = Parse(ScatterText(3, 9));
  ASSERT_EQ(few.scene.sensors.size(), many.scene.sensors.size());
  for (std::size_t i = 0; i < few.scene.sensors.size(); ++i) {
    ExpectSameSensor(few.scene.sensors[i], many.scene.sensors[i]);
  }
  ASSERT_EQ(many.targets.size(), 10u);
  for (std::size_t i = 0; i < few.targets.size(); ++i) {
    EXPECT_EQ(few.targets[i].position, many.targets[i].position) << i;
    EXPECT_EQ(few.targets[i].velocity, many.targets[i].velocity) << i;
  }
}

TEST(DemoScenarioScatterTest, CamerasStayInTheRegionsBoundingBox) {
  for (const std::string region :
       {"{min: [-20, 5], max: [30, 17]}", "{center: [3, -4], radius: 12}"}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const DemoScenario scenario = Parse("seed: " + std::to_string(seed) + "\nregion: " + region +
                                          "\n"
                                          "scatter_cameras: {count: 50, jitter: 0.5}\n"
                                          "scatter_targets: {count: 1}\n");
      ASSERT_EQ(scenario.scene.num_sensors(), 50);
      const Region& box = scenario.motion.region;
      for (const Sensor& camera : scenario.scene.sensors) {
        EXPECT_TRUE((camera.position.array() >= box.min.array()).all() &&
                    (camera.position.array() <= box.max.array()).all())
            << region << " seed " << seed << ": " << camera.position.transpose();
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Scattered targets.

TEST(DemoScenarioScatterTest, TargetsAreInsideTheRegionAtTheGivenSpeed) {
  for (const std::string region :
       {"{min: [-20, 5], max: [30, 17]}", "{center: [3, -4], radius: 12}"}) {
    const DemoScenario scenario = Parse("region: " + region + "\n" +
                                        "scatter_cameras: {count: 2}\n"
                                        "scatter_targets: {count: 300, speed: 1.5}\n");
    ASSERT_EQ(scenario.targets.size(), 300u);
    for (const TargetStart& target : scenario.targets) {
      EXPECT_TRUE(scenario.motion.region.Contains(target.position))
          << region << ": " << target.position.transpose();
      EXPECT_NEAR(target.velocity.norm(), 1.5, 1e-12);
    }
  }
}

// Speed 0 keeps every target still, at the places speed 2 would start them.
TEST(DemoScenarioScatterTest, SpeedZeroGivesStillTargetsAtTheSamePlaces) {
  const std::string head = "scatter_cameras: {count: 2}\nscatter_targets: {count: 20, speed: ";
  const DemoScenario still = Parse(head + "0}\n");
  const DemoScenario moving = Parse(head + "2}\n");
  ASSERT_EQ(still.targets.size(), 20u);
  for (std::size_t i = 0; i < still.targets.size(); ++i) {
    EXPECT_EQ(still.targets[i].velocity, Vec2(0, 0));
    EXPECT_EQ(still.targets[i].position, moving.targets[i].position);
  }
}

// Uniform in a disc: the inner disc of radius r / sqrt(2) has half the area,
// so it holds about half of 4000 targets (binomial sd sqrt(4000 / 4) = 32,
// i.e. 0.008 of the fraction; the bound 0.04 is 5 sd). Uniform radii, the
// usual mistake, would put 1 / sqrt(2) = 0.71 there. Each half-plane through
// the centre holds half too.
TEST(DemoScenarioScatterTest, DiscTargetsAreUniform) {
  const DemoScenario scenario = Parse(
      "seed: 5\n"
      "region: {center: [10, -5], radius: 8}\n"
      "scatter_cameras: {count: 2}\n"
      "scatter_targets: {count: 4000}\n");
  const Vec2 centre(10, -5);
  int inner = 0;
  int right = 0;
  for (const TargetStart& target : scenario.targets) {
    inner += (target.position - centre).norm() <= 8 / std::sqrt(2.0);
    right += target.position.x() > centre.x();
  }
  EXPECT_NEAR(inner / 4000.0, 0.5, 0.04);
  EXPECT_NEAR(right / 4000.0, 0.5, 0.04);
}

// ---------------------------------------------------------------------------
// Files.

TEST(DemoScenarioFileTest, LoadsAFileAndNamesItAsTheSource) {
  const std::string path = FOA_TEST_DATA_DIR "/scenarios/small.yaml";
  const DemoScenario scenario = LoadDemoScenario(path);
  EXPECT_EQ(scenario.source, path);
  EXPECT_EQ(scenario.name, "fixture-small");
  EXPECT_EQ(scenario.seed, 42u);
  ASSERT_EQ(scenario.scene.sensors.size(), 2u);
  EXPECT_DOUBLE_EQ(scenario.scene.sensors[1].heading, 3 * kPi / 4);  // 135 deg
  ASSERT_EQ(scenario.targets.size(), 1u);
  EXPECT_EQ(scenario.targets[0].position, Vec2(20, 15));
}

TEST(DemoScenarioFileTest, ErrorsNameTheFileAndLine) {
  const std::string path = FOA_TEST_DATA_DIR "/scenarios/bad_target_outside.yaml";
  try {
    LoadDemoScenario(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path +
                  ":9: /targets/1/position: [41, 15] is outside the region "
                  "(box from [0, 0] to [40, 30])");
  }
}

TEST(DemoScenarioFileTest, MissingFileIsAnInputErrorNamingIt) {
  const std::string path = FOA_TEST_DATA_DIR "/scenarios/no_such_file.yaml";
  try {
    LoadDemoScenario(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path);
  }
}

// Every shipped scenarios/demo*.yaml parses into a runnable demo.
TEST(DemoScenarioFileTest, ShippedScenariosAreValid) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FOA_SCENARIOS_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("demo", 0) != 0 || entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(name);
    const DemoScenario scenario = LoadDemoScenario(entry.path().string());
    EXPECT_GE(scenario.scene.num_sensors(), 2);
    EXPECT_GE(scenario.targets.size(), 1u);
    EXPECT_GE(scenario.steps, 1);
    EXPECT_GE(scenario.particles_per_target, 1);
    EXPECT_FALSE(scenario.strategies.empty());
    std::string why;
    EXPECT_TRUE(scenario.scene.IsValid(&why)) << why;
    EXPECT_TRUE(scenario.motion.IsValid(&why)) << why;
    for (const TargetStart& target : scenario.targets) {
      EXPECT_TRUE(scenario.motion.region.Contains(target.position)) << target.position.transpose();
    }
    ++checked;
  }
  EXPECT_GE(checked, 2) << "demo.yaml and demo-dense.yaml at least";
}

// The sizes the docs (scenarios/*.yaml, docs/experiments.md) promise.
TEST(DemoScenarioFileTest, ShippedScenariosHaveTheDocumentedSizes) {
  const DemoScenario fallback = LoadDemoScenario(FOA_SCENARIOS_DIR "/demo.yaml");
  EXPECT_EQ(fallback.scene.num_sensors(), 20);
  EXPECT_EQ(fallback.targets.size(), 10u);
  EXPECT_EQ(fallback.particles_per_target, 1000);
  EXPECT_EQ(fallback.threshold, 0.3);
  EXPECT_EQ(fallback.strategies, (std::vector<std::string>{"greedy", "2-local", "lagrangian"}));
  const DemoScenario dense = LoadDemoScenario(FOA_SCENARIOS_DIR "/demo-dense.yaml");
  EXPECT_EQ(dense.scene.num_sensors(), 200);
  EXPECT_EQ(dense.targets.size(), 100u);
  EXPECT_EQ(dense.particles_per_target, 1000);
  EXPECT_EQ(dense.threshold, 0.3);
}

TEST(DemoScenarioFileTest, DefaultIsTheShippedDemoYaml) {
  const std::string path = FOA_SCENARIOS_DIR "/demo.yaml";
  EXPECT_EQ(DefaultDemoScenarioText(), io::ReadTextFile(path));
  const DemoScenario embedded = DefaultDemoScenario();
  EXPECT_EQ(embedded.source, "embedded default");
  ExpectSameScenario(embedded, LoadDemoScenario(path));
}

}  // namespace
}  // namespace foa::simulation
