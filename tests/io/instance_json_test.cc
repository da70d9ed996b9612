#include "foa/io/instance_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "foa/input_error.h"
#include "heap_meter.h"

namespace foa::io {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Parses `text` expecting an InputError at `pointer` whose message holds
// `fragment`; the whole error must be one line naming the source first.
void ExpectError(const std::string& text, const std::string& pointer, const std::string& fragment) {
  SCOPED_TRACE(text.substr(0, 200));
  try {
    ParseInstance(text, "in.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "in.json");
    EXPECT_EQ(error.location(), pointer);
    EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
    EXPECT_EQ(std::string(error.what()).rfind("in.json: ", 0), 0u) << error.what();
  }
}

// An explicit instance of 3 sensors and 2 targets with `tracks` spliced in.
std::string Explicit(const std::string& tracks) {
  return R"({"num_sensors": 3, "num_targets": 2, "tracks": )" + tracks + "}";
}

// A scene with one sensor `sensor`, one target at (3, 4), and `rest`.
std::string Scene(const std::string& sensor, const std::string& rest = "") {
  return R"({"sensors": [)" + sensor + R"(], "targets": [{"position": [3, 4]}])" + rest + "}";
}

const ExplicitInstance& AsExplicit(const Instance& instance) {
  return std::get<ExplicitInstance>(instance.form);
}
const SceneInstance& AsScene(const Instance& instance) {
  return std::get<SceneInstance>(instance.form);
}

TEST(ExplicitInstanceTest, ReadsCountsAndTracksWithSensorsInOrder) {
  const Instance instance =
      ParseInstance(Explicit("[[0, 1, 0, 0.5], [2, 0, 1, 1.25], [1, 2, 1, 3.0]]"), "in.json");
  EXPECT_EQ(instance.source, "in.json");
  const ExplicitInstance& form = AsExplicit(instance);
  EXPECT_EQ(form.num_sensors, 3);
  EXPECT_EQ(form.num_targets, 2);
  ASSERT_EQ(form.tracks.size(), 3u);
  // [2, 0, 1, ...] is stored as (0, 2).
  EXPECT_EQ(form.tracks[1].sensor_a, 0);
  EXPECT_EQ(form.tracks[1].sensor_b, 2);
  EXPECT_EQ(form.tracks[1].target, 1);
  EXPECT_EQ(form.tracks[1].error, 1.25);
  EXPECT_EQ(form.tracks[2].error, 3.0);
}

TEST(ExplicitInstanceTest, AcceptsIntegralFloatsAndAnyMemberOrder) {
  const Instance instance = ParseInstance(
      R"({"tracks": [[0.0, 1e0, 0, 2]], "num_targets": 1, "num_sensors": 2, "description": "x"})",
      "in.json");
  ASSERT_EQ(AsExplicit(instance).tracks.size(), 1u);
  EXPECT_EQ(AsExplicit(instance).tracks[0].sensor_b, 1);
}

TEST(ExplicitInstanceTest, EmptyTracks) {
  EXPECT_TRUE(AsExplicit(ParseInstance(Explicit("[]"), "in.json")).tracks.empty());
}

TEST(InstanceErrorTest, NotJsonGivesTheByteOffset) {
  // The '@' is byte 7 (0-based) of "[1, 2, @]".
  ExpectError("[1, 2, @]", "/2", "not valid JSON at byte 7");
  ExpectError(R"({"num_sensors": 2, x})", "", "not valid JSON");
}

TEST(InstanceErrorTest, Truncated) {
  ExpectError(R"({"num_sensors": 3, "tracks": [[0, 1)", "/tracks/0/2", "truncated JSON");
  ExpectError("", "", "truncated JSON at byte 0");
}

TEST(InstanceErrorTest, TrailingGarbage) {
  ExpectError(Explicit("[]") + " []", "", "expected end of input");
  // A NUL byte would end nlohmann's input early, hiding what follows it.
  ExpectError(Explicit("[]") + std::string(1, '\0') + "garbage", "", "byte 50: a NUL character");
}

TEST(InstanceErrorTest, WrongTopLevelType) {
  ExpectError("[[0, 1, 0, 1.0]]", "", "must be a JSON object, got an array");
  ExpectError("42", "", "got a number");
}

TEST(InstanceErrorTest, NeitherOrBothForms) {
  ExpectError(R"({"num_sensors": 2})", "", "neither");
  ExpectError(R"({"tracks": [], "sensors": []})", "", "both");
}

TEST(InstanceErrorTest, MissingField) {
  ExpectError(R"({"num_sensors": 2, "tracks": []})", "/num_targets", "required field is missing");
}

TEST(InstanceErrorTest, WrongType) {
  ExpectError(R"({"num_sensors": "3", "num_targets": 2, "tracks": []})", "/num_sensors",
              "must be a number, got a string");
  ExpectError(Explicit(R"([[0, 1, 0, "0.5"]])"), "/tracks/0/3", "must be a number, got a string");
  ExpectError(Explicit(R"({"0": [0, 1, 0, 1]})"), "/tracks", "must be an array");
  ExpectError(Explicit("[[0, 1, 0, 1], 7]"), "/tracks/1", "must be a track [a, b, k, error]");
  ExpectError(Explicit("[[0, 1, 0]]"), "/tracks/0", "an array of 3 elements");
  ExpectError(Explicit("[[0, [1], 0, 1]]"), "/tracks/0/1", "must be a number, got an array");
}

TEST(InstanceErrorTest, FractionalIndex) {
  ExpectError(Explicit("[[0, 1.5, 0, 1]]"), "/tracks/0/1", "must be an integer, got the fraction");
  ExpectError(R"({"num_sensors": 2.5, "num_targets": 1, "tracks": []})", "/num_sensors",
              "fraction 2.5");
}

TEST(InstanceErrorTest, NegativeIndex) {
  ExpectError(Explicit("[[0, 1, 0, 1], [0, 1, -1, 1]]"), "/tracks/1/2",
              "must be a non-negative integer, got -1");
  ExpectError(R"({"num_sensors": -3, "num_targets": 1, "tracks": []})", "/num_sensors",
              "non-negative");
}

TEST(InstanceErrorTest, IndexOutOfRange) {
  ExpectError(Explicit("[[0, 1, 0, 1], [2, 3, 0, 1]]"), "/tracks/1/1",
              "sensor index 3 out of range [0, 3)");
  ExpectError(Explicit("[[0, 1, 2, 1]]"), "/tracks/0/2", "target index 2 out of range [0, 2)");
  // Far beyond any count, even beyond 2^64: still "out of range".
  ExpectError(Explicit("[[0, 1e30, 0, 1]]"), "/tracks/0/1", "out of range");
  ExpectError(Explicit("[[0, 18446744073709551616, 0, 1]]"), "/tracks/0/1", "out of range");
}

TEST(InstanceErrorTest, SameSensorTwice) {
  ExpectError(Explicit("[[2, 2, 0, 1]]"), "/tracks/0", "two different sensors");
}

TEST(InstanceErrorTest, NegativeError) {
  ExpectError(Explicit("[[0, 1, 0, -0.5]]"), "/tracks/0/3", "error must be >= 0, got -0.5");
}

TEST(InstanceErrorTest, NanErrorIsNotJson) {
  // JSON has no NaN literal.
  ExpectError(Explicit("[[0, 1, 0, NaN]]"), "/tracks/0/3", "not valid JSON");
}

TEST(InstanceErrorTest, OverflowingError) {
  // 1e999 is valid JSON syntax but beyond a double; it must not become +inf.
  // It starts at byte 58 (0-based) of
  // {"num_sensors": 3, "num_targets": 2, "tracks": [[0, 1, 0, 1e999]]}.
  ExpectError(Explicit("[[0, 1, 0, 1e999]]"), "/tracks/0/3",
              "number overflow parsing '1e999' at byte 58");
  ExpectError(Explicit("[[0, 1, 0, -1e999]]"), "/tracks/0/3", "beyond the range of a double");
  // Finite but above kMaxTrackError: two such tracks would sum to +inf.
  ExpectError(Explicit("[[0, 1, 0, 1.7e308]]"), "/tracks/0/3", "error must be <= 1e300");
  EXPECT_NO_THROW(ParseInstance(Explicit("[[0, 1, 0, 1e300]]"), "in.json"));
}

TEST(InstanceErrorTest, DuplicateTrack) {
  // Track 2 is track 0 with its sensors swapped.
  ExpectError(Explicit("[[0, 1, 0, 1], [1, 2, 0, 1], [1, 0, 0, 2], [0, 1, 0, 3]]"), "/tracks/2",
              "duplicates /tracks/0 (sensors 0 and 1, target 0)");
  // The same sensors for another target is no duplicate.
  EXPECT_NO_THROW(ParseInstance(Explicit("[[0, 1, 0, 1], [0, 1, 1, 1]]"), "in.json"));
}

TEST(InstanceErrorTest, UnknownField) {
  ExpectError(R"({"num_sensors": 2, "num_targets": 1, "tracks": [], "threshhold": 1})",
              "/threshhold", "unknown field in an explicit instance (known: num_sensors");
  ExpectError(Scene(R"({"kind": "range", "position": [0, 0], "sigmaa": 2})"), "/sensors/0/sigmaa",
              "unknown field in a sensor");
}

TEST(InstanceErrorTest, UnknownFieldNameIsEscapedInThePointer) {
  // RFC 6901: '/' is written ~1 and '~' is ~0; a newline is escaped so the
  // message stays on one line.
  ExpectError(R"({"num_sensors": 2, "num_targets": 1, "tracks": [], "a/b~\n": 1})", "/a~1b~0\\n",
              "unknown field");
}

TEST(InstanceErrorTest, DuplicateKey) {
  ExpectError(R"({"num_sensors": 2, "num_targets": 1, "num_sensors": 3, "tracks": []})",
              "/num_sensors", "duplicate key");
  ExpectError(R"({"num_sensors": 2, "num_targets": 1, "tracks": [], "tracks": []})", "/tracks",
              "duplicate key");
}

TEST(InstanceErrorTest, DeepNestingIsRejectedWithoutRecursion) {
  // A million brackets: rejected at level 65, long before any stack runs out.
  const std::string deep(1'000'000, '[');
  std::string pointer;
  for (int level = 0; level < 64; ++level) pointer += "/0";
  ExpectError(deep, pointer, "nesting deeper than 64 levels");
  ExpectError(R"({"description": )" + deep, "/description" + pointer.substr(2), "nesting deeper");
  // 64 levels are fine for the parser (here the document is simply not an
  // instance).
  ExpectError(std::string(64, '[') + std::string(64, ']'), "", "must be a JSON object");
}

TEST(InstanceErrorTest, AbsurdSizes) {
  ExpectError(R"({"num_sensors": 1000000000000000, "num_targets": 1, "tracks": []})",
              "/num_sensors", "1000000000000000 exceeds the limit of 10000000");
  ExpectError(R"({"num_sensors": 2, "num_targets": 1e300, "tracks": []})", "/num_targets",
              "exceeds the limit");
  ExpectError(R"({"num_sensors": 2, "num_targets": 99999999999999999999999, "tracks": []})",
              "/num_targets", "exceeds the limit");
  // The limit itself is allowed, and costs no allocation here.
  EXPECT_EQ(
      AsExplicit(ParseInstance(R"({"num_sensors": 10000000, "num_targets": 0, "tracks": []})", "x"))
          .num_sensors,
      kMaxCount);
}

// A scene's sensors are read as the parser streams them: a JSON tree of
// 100,000 sensor objects would take some 500 bytes each, ten times their
// text. Streamed, the peak is the sensors themselves, at most three vectors'
// worth while the last one regrows (old and new capacity, at most 3n).
TEST(SceneInstanceTest, ManySensorsAreReadWithoutATreeOfThem) {
  constexpr int kSensors = 100'000;
  std::string text = R"({"sensors": [)";
  for (int i = 0; i < kSensors; ++i) {
    text += (i > 0 ? ", " : "") + std::string(R"({"kind": "bearing", "position": [)") +
            std::to_string(i) + ", 0]}";
  }
  text += R"(], "targets": [{"position": [0.5, 1]}]})";
  const test_support::HeapMeter meter;
  const Instance instance = ParseInstance(text, "scene.json");
  EXPECT_EQ(AsScene(instance).scene.num_sensors(), kSensors);
  EXPECT_EQ(AsScene(instance).scene.sensors.back().position, Vec2(kSensors - 1, 0));
  EXPECT_LE(meter.PeakBytes(), 3 * kSensors * sizeof(Sensor) + (1 << 20)) << text.size();
}

TEST(SceneInstanceTest, ReadsEveryFieldAndTheDefaults) {
  const Instance instance = ParseInstance(R"({
    "sensors": [
      {"kind": "bearing", "position": [0, 1]},
      {"kind": "bearing", "position": [2, 0], "heading": 1.5, "fov": 0.5, "max_range": 20,
       "sigma": 0.01},
      {"kind": "range", "position": [-1, -2]},
      {"kind": "range", "position": [5, 5], "max_range": 7, "sigma": 0.25}
    ],
    "targets": [
      {"position": [3, 4]},
      {"position": [6, 7], "covariance": [[2, 0.5], [0.5, 1]]}
    ],
    "occluders": [
      {"segment": [[0, 0], [1, 0]]},
      {"polygon": [[0, 0], [1, 0], [0, 1]]},
      {"disc": {"center": [4, 4], "radius": 0.5}}
    ],
    "metric": "stereo-z-over-b",
    "threshold": 2.5
  })",
                                          "in.json");
  const SceneInstance& scene = AsScene(instance);
  ASSERT_EQ(scene.scene.sensors.size(), 4u);
  const Sensor& plain = scene.scene.sensors[0];
  EXPECT_EQ(plain.kind, SensorKind::kBearing);
  EXPECT_EQ(plain.position, Vec2(0, 1));
  EXPECT_EQ(plain.heading, 0.0);
  EXPECT_EQ(plain.field_of_view, kTwoPi);
  EXPECT_EQ(plain.max_range, kInfinity);
  EXPECT_EQ(plain.sigma, Sensor::kDefaultBearingSigma);
  const Sensor& full = scene.scene.sensors[1];
  EXPECT_EQ(full.heading, 1.5);
  EXPECT_EQ(full.field_of_view, 0.5);
  EXPECT_EQ(full.max_range, 20.0);
  EXPECT_EQ(full.sigma, 0.01);
  EXPECT_EQ(scene.scene.sensors[2].kind, SensorKind::kRange);
  EXPECT_EQ(scene.scene.sensors[2].sigma, Sensor::kDefaultRangeSigma);
  EXPECT_EQ(scene.scene.sensors[2].max_range, kInfinity);
  EXPECT_EQ(scene.scene.sensors[3].max_range, 7.0);
  EXPECT_EQ(scene.scene.sensors[3].sigma, 0.25);

  ASSERT_EQ(scene.beliefs.size(), 2u);
  EXPECT_EQ(scene.beliefs[0].mean, Vec2(3, 4));
  EXPECT_FALSE(scene.beliefs[0].covariance.has_value());
  ASSERT_TRUE(scene.beliefs[1].covariance.has_value());
  EXPECT_EQ((*scene.beliefs[1].covariance)(0, 1), 0.5);
  EXPECT_EQ((*scene.beliefs[1].covariance)(1, 1), 1.0);

  ASSERT_EQ(scene.scene.occluders.size(), 3u);
  EXPECT_EQ(std::get<Segment>(scene.scene.occluders[0]).to, Vec2(1, 0));
  EXPECT_EQ(std::get<Polygon>(scene.scene.occluders[1]).vertices.size(), 3u);
  EXPECT_EQ(std::get<Disc>(scene.scene.occluders[2]).center, Vec2(4, 4));
  EXPECT_EQ(std::get<Disc>(scene.scene.occluders[2]).radius, 0.5);
  EXPECT_EQ(scene.metric, "stereo-z-over-b");
  EXPECT_EQ(scene.threshold, 2.5);
}

TEST(SceneInstanceTest, MetricAndThresholdDefaultToAbsent) {
  const Instance instance =
      ParseInstance(Scene(R"({"kind": "bearing", "position": [0, 0]})"), "in.json");
  const SceneInstance& scene = AsScene(instance);
  EXPECT_FALSE(scene.metric.has_value());
  EXPECT_EQ(scene.threshold, kInfinity);
  EXPECT_TRUE(scene.scene.occluders.empty());
}

TEST(SceneErrorTest, Position) {
  ExpectError(Scene(R"({"kind": "bearing"})"), "/sensors/0/position", "required field is missing");
  ExpectError(Scene(R"({"kind": "bearing", "position": [1, 2, 3]})"), "/sensors/0/position",
              "must be a point [x, y], got an array of 3 elements");
  ExpectError(Scene(R"({"kind": "bearing", "position": 4})"), "/sensors/0/position",
              "must be a point [x, y], got a number");
  ExpectError(Scene(R"({"kind": "bearing", "position": [1, null]})"), "/sensors/0/position/1",
              "must be a number, got null");
  ExpectError(R"({"sensors": [], "targets": [{"position": [1]}]})", "/targets/0/position",
              "point [x, y]");
}

TEST(SceneErrorTest, Kind) {
  ExpectError(Scene(R"({"kind": "camera", "position": [0, 0]})"), "/sensors/0/kind",
              "unknown sensor kind 'camera' (known: bearing, range)");
  ExpectError(Scene(R"({"position": [0, 0]})"), "/sensors/0/kind", "required field is missing");
}

TEST(SceneErrorTest, Sigma) {
  ExpectError(Scene(R"({"kind": "bearing", "position": [0, 0], "sigma": -0.1})"),
              "/sensors/0/sigma", "must be finite and > 0");
  ExpectError(Scene(R"({"kind": "range", "position": [0, 0], "sigma": 0})"), "/sensors/0/sigma",
              "> 0");
}

TEST(SceneErrorTest, OtherSensorFields) {
  ExpectError(Scene(R"({"kind": "bearing", "position": [0, 0], "fov": 0})"), "/sensors/0/fov",
              "> 0");
  ExpectError(Scene(R"({"kind": "bearing", "position": [0, 0], "max_range": -1})"),
              "/sensors/0/max_range", "must be > 0");
  ExpectError(Scene(R"({"kind": "range", "position": [0, 0], "heading": 1})"), "/sensors/0/heading",
              "applies to bearing sensors only");
  ExpectError(Scene(R"([])"), "/sensors/0", "must be an object (a sensor), got an array");
  ExpectError(R"({"sensors": {}, "targets": []})", "/sensors", "must be an array");
}

TEST(SceneErrorTest, Occluders) {
  const std::string sensor = R"({"kind": "bearing", "position": [0, 0]})";
  ExpectError(Scene(sensor, R"(, "occluders": [{"polygon": [[0, 0], [1, 1]]}])"),
              "/occluders/0/polygon", "needs at least 3 vertices");
  ExpectError(Scene(sensor, R"(, "occluders": [{"disc": {"center": [0, 0], "radius": -1}}])"),
              "/occluders/0/disc/radius", "must be >= 0, got -1");
  ExpectError(Scene(sensor, R"(, "occluders": [{"disc": {"radius": 1}}])"),
              "/occluders/0/disc/center", "required field is missing");
  ExpectError(Scene(sensor, R"(, "occluders": [{"segment": [[0, 0], [1, 1], [2, 2]]}])"),
              "/occluders/0/segment", "must be a segment [[x, y], [x, y]], got 3 points");
  ExpectError(Scene(sensor, R"(, "occluders": [{}])"), "/occluders/0", "needs a shape");
  ExpectError(Scene(sensor, R"(, "occluders": [{"disc": {"center": [0, 0], "radius": 1},
                                              "segment": [[0, 0], [1, 1]]}])"),
              "/occluders/0", "more than one shape");
  ExpectError(Scene(sensor, R"(, "occluders": [{"wall": 1}])"), "/occluders/0/wall",
              "unknown field in an occluder");
}

TEST(SceneErrorTest, Covariance) {
  auto with_covariance = [](const std::string& matrix) {
    return R"({"sensors": [], "targets": [{"position": [0, 0]}, {"position": [1, 1],
              "covariance": )" +
           matrix + "}]}";
  };
  // Eigenvalues 1 and -1.
  ExpectError(with_covariance("[[1, 0], [0, -1]]"), "/targets/1/covariance",
              "must be positive semi-definite");
  ExpectError(with_covariance("[[1, 0.5], [0, 1]]"), "/targets/1/covariance", "must be symmetric");
  ExpectError(with_covariance("[[1, 0], [0, 1], [0, 0]]"), "/targets/1/covariance", "2 x 2 matrix");
  ExpectError(with_covariance("[[1, 0], [0]]"), "/targets/1/covariance/1", "matrix row");
  // Singular PSD is fine: a belief certain along one axis.
  EXPECT_NO_THROW(ParseInstance(with_covariance("[[1, 0], [0, 0]]"), "in.json"));
}

TEST(SceneErrorTest, MetricAndThreshold) {
  const std::string sensor = R"({"kind": "bearing", "position": [0, 0]})";
  ExpectError(Scene(sensor, R"(, "threshold": -1)"), "/threshold", "must be >= 0");
  ExpectError(Scene(sensor, R"(, "metric": 3)"), "/metric", "must be a string");
  ExpectError(Scene(sensor, R"(, "tracks": [])"), "", "both");
}

TEST(ReadInstanceTest, UnreadablePathNamesThePath) {
  try {
    ReadInstance("no/such/instance.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "no/such/instance.json");
    EXPECT_EQ(error.location(), "");
    EXPECT_NE(error.message().find("cannot open"), std::string::npos) << error.message();
  }
}

TEST(ReadInstanceTest, ReadsAFixture) {
  const Instance instance = ReadInstance(FOA_TEST_DATA_DIR "/explicit_small.json");
  EXPECT_EQ(instance.source, FOA_TEST_DATA_DIR "/explicit_small.json");
  EXPECT_EQ(AsExplicit(instance).tracks.size(), 5u);
}

}  // namespace
}  // namespace foa::io
