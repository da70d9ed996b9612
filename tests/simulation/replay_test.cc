// Tests of the replay recorder and its page (foa/simulation/replay_recorder.h,
// replay_page.h) on a hand-laid scene: the statuses of docs/replay.md, the
// quantisation, the candidates kept, the particle offsets, the step budget,
// the container's layout, and a page that holds its data and loads nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/simulation/replay_page.h"
#include "foa/simulation/replay_recorder.h"
#include "replay_reader.h"

namespace foa::simulation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Six omnidirectional cameras inside the region [0, 100]^2, so the scene's
// box B is the region widened by 5 m on each side, [-5, 105]^2, 110 m a
// side; the quantisation box Q is B widened by 110 m, [-115, 215]^2, and x
// is stored as round((x + 115) / 330 * 65534).
ReplaySetup SixCameras(int steps) {
  ReplaySetup setup;
  setup.title = "six cameras";
  for (const Vec2& p :
       {Vec2(10, 10), Vec2(90, 10), Vec2(10, 90), Vec2(90, 90), Vec2(50, 10), Vec2(50, 90)}) {
    setup.scene.sensors.push_back(Sensor::Bearing(p));
  }
  setup.region = Region::Box({0, 0}, {100, 100});
  setup.strategies = {"greedy"};
  setup.steps = steps;
  setup.num_targets = 5;
  setup.metric = "posterior-det";
  setup.threshold = 1.0;
  return setup;
}

// One step that shows every status:
//   target 0: tracked by (0, 1), error 0.5, candidates (0, 1) 0.5, (0, 4) 0.7,
//             (1, 4) 0.2;
//   target 1: assigned (2, 3) but not measured;
//   target 2: one candidate (0, 2), whose camera 0 is target 0's: taken;
//   target 3: no candidate;
//   target 4: candidate (4, 5), both cameras free, left out: not chosen.
struct EveryStatus {
  std::vector<CandidateTrack> tracks = {{0, 1, 0, 0.5}, {2, 3, 1, 0.25}};
  CandidateSet candidates{6,
                          5,
                          {{0, 1, 0, 0.5},
                           {0, 4, 0, 0.7},
                           {1, 4, 0, 0.2},
                           {2, 3, 1, 0.25},
                           {0, 2, 2, 0.1},
                           {4, 5, 4, 0.9}}};
  std::vector<Vec2> estimates = {{50, 50}, {-20, 200}, {kNaN, 0}, {10, 90}, {250, 250}};
  std::vector<Eigen::Matrix2Xd> particles = std::vector<Eigen::Matrix2Xd>(5);
  std::vector<std::uint8_t> measured = {1, 0, 0, 0, 0};

  EveryStatus() {
    // Five particles about target 0's estimate; every third is kept for 2
    // a target: offsets (1, 0) and (4, 2).
    particles[0].resize(2, 5);
    const double offsets[5][2] = {{1, 0}, {2, 0}, {0, -1}, {4, 2}, {-3, 0}};
    for (int p = 0; p < 5; ++p) {
      particles[0].col(p) = estimates[0] + Vec2(offsets[p][0], offsets[p][1]);
    }
  }

  ReplayStep Step(double rmse) const {
    return {.estimates = estimates,
            .particles = [this](int k) { return particles[k]; },
            .tracks = tracks,
            .candidates = &candidates,
            .measured = measured,
            .rmse = rmse};
  }
};

constexpr ReplayOptions kTwoOfEach{.particles_per_target = 2, .candidates_per_target = 2};

// Records `steps` steps of EveryStatus.
std::string RecordEveryStatus(int steps, ReplayOptions options = kTwoOfEach) {
  ReplayRecorder recorder(SixCameras(steps), options);
  const EveryStatus step;
  const std::vector<Vec2> truth = {{50, 50}, {20, 20}, {80, 80}, {30, 70}, {70, 30}};
  for (int i = 0; i < steps; ++i) {
    recorder.AddTruth(truth);
    recorder.AddStep(0, step.Step(1.5 + i));
  }
  return recorder.Encode();
}

TEST(ReplayRecorder, StatusesSayWhyATargetIsUntracked) {
  const std::string bytes = RecordEveryStatus(1);
  const ReplayReader replay(bytes);
  // tracked, not measured, sensors taken, no candidate, not chosen.
  EXPECT_EQ(replay.Values("status"), (std::vector<double>{0, 4, 2, 1, 3}));
  EXPECT_EQ(replay.Values("pair_a"), (std::vector<double>{0, 2, 255, 255, 255}));
  EXPECT_EQ(replay.Values("pair_b"), (std::vector<double>{1, 3, 255, 255, 255}));
  const std::vector<double> errors = replay.Values("pair_error");
  EXPECT_EQ(errors[0], 0.5);
  EXPECT_EQ(errors[1], 0.25);
  for (int t = 2; t < 5; ++t) EXPECT_TRUE(std::isnan(errors[t])) << t;
  EXPECT_EQ(replay.Values("rmse"), (std::vector<double>{1.5}));
}

TEST(ReplayRecorder, WithoutCandidatesAnUnpairedTargetIsUnassigned) {
  ReplaySetup setup = SixCameras(1);
  setup.kind = "line";
  setup.first_step = 0;
  setup.candidates = false;
  ReplayRecorder recorder(setup, {.particles_per_target = 0});
  const EveryStatus step;
  recorder.AddTruth(step.estimates);
  recorder.AddStep(
      0,
      {.estimates = step.estimates, .tracks = step.tracks, .measured = step.measured, .rmse = 2.0});
  const std::string bytes = recorder.Encode();
  const ReplayReader replay(bytes);
  EXPECT_EQ(replay.Values("status"), (std::vector<double>{0, 4, 5, 5, 5}));
  EXPECT_FALSE(replay.Has("candidate_count"));
  EXPECT_FALSE(replay.Has("particles"));
  EXPECT_EQ(replay.header["kind"], "line");
  EXPECT_EQ(replay.header["first_step"], 0);
  EXPECT_EQ(replay.header["candidates"], false);
  // A step that brings candidates the setup does not keep is a programming error.
  EXPECT_THROW(recorder.AddStep(0, step.Step(1.0)), InvariantError);
}

TEST(ReplayRecorder, PositionsAreQuantisedInTheSceneBox) {
  const std::string bytes = RecordEveryStatus(1);
  const ReplayReader replay(bytes);
  EXPECT_EQ(replay.header["scene_box"]["low"], (std::vector<double>{-5, -5}));
  EXPECT_EQ(replay.header["scene_box"]["high"], (std::vector<double>{105, 105}));
  EXPECT_EQ(replay.header["box"]["low"], (std::vector<double>{-115, -115}));
  EXPECT_EQ(replay.header["box"]["high"], (std::vector<double>{215, 215}));
  // 50 m: 165 / 330 of 65534, 32767; 10 m: round(125 / 330 * 65534) =
  // round(24823.48); 90 m: round(205 / 330 * 65534) = round(40710.52);
  // -20 m: round(95 / 330 * 65534) = round(18865.85); 200 m: round(315 / 330
  // * 65534) = round(62555.18); (250, 250) lies outside Q: clamped to its
  // edge; a NaN makes the point absent, 65535.
  EXPECT_EQ(replay.Values("estimate"), (std::vector<double>{32767, 32767, 18866, 62555, 65535,
                                                            65535, 24823, 40711, 65534, 65534}));
  // Camera 4 at (50, 10).
  EXPECT_EQ(replay.Values("sensor_x")[4], 32767);
  EXPECT_EQ(replay.Values("sensor_y")[4], 24823);
  EXPECT_EQ(replay.Values("truth")[0], 32767);
  EXPECT_EQ(replay.Values("sensor_kind"), std::vector<double>(6, 0));
  EXPECT_FLOAT_EQ(replay.Values("sensor_fov")[0], static_cast<float>(kTwoPi));
  EXPECT_TRUE(std::isinf(replay.Values("sensor_range")[0]));
}

TEST(ReplayRecorder, CandidatesAreTheLeastErrorOnesAndAllAreCounted) {
  const std::string bytes = RecordEveryStatus(1);
  const ReplayReader replay(bytes);
  EXPECT_EQ(replay.Values("candidate_count"), (std::vector<double>{3, 1, 1, 0, 1}));
  EXPECT_EQ(replay.Values("candidate_kept"), (std::vector<double>{2, 1, 1, 0, 1}));
  // Target 0's two of least error, (1, 4) 0.2 and (0, 1) 0.5; then targets
  // 1, 2 and 4's one each.
  EXPECT_EQ(replay.Values("candidate_a"), (std::vector<double>{1, 0, 2, 0, 4}));
  EXPECT_EQ(replay.Values("candidate_b"), (std::vector<double>{4, 1, 3, 2, 5}));
  const std::vector<double> errors = replay.Values("candidate_error");
  const std::vector<float> expected = {0.2f, 0.5f, 0.25f, 0.1f, 0.9f};
  ASSERT_EQ(errors.size(), expected.size());
  for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(errors[i], expected[i]) << i;
  EXPECT_EQ(replay.header["candidates_per_target"], 2);
}

TEST(ReplayRecorder, ParticlesAreEveryKthAsOffsetsFromTheEstimate) {
  const std::string bytes = RecordEveryStatus(1);
  const ReplayReader replay(bytes);
  // Kept: offsets (1, 0) and (4, 2); the largest, 4 m, is 127 units of
  // 4 / 127 m: (round(31.75), 0) and (127, round(63.5)). The other targets
  // have no particles: scale 0, every slot -128.
  const std::vector<double> scale = replay.Values("particle_scale");
  EXPECT_FLOAT_EQ(scale[0], 4.0f / 127.0f);
  EXPECT_EQ(scale[1], 0.0);
  const std::vector<double> particles = replay.Values("particles");
  ASSERT_EQ(particles.size(), 5u * 2 * 2);
  EXPECT_EQ(std::vector<double>(particles.begin(), particles.begin() + 4),
            (std::vector<double>{32, 0, 127, 64}));
  for (std::size_t i = 4; i < particles.size(); ++i) EXPECT_EQ(particles[i], -128) << i;
  EXPECT_EQ(replay.header["particles_per_target"], 2);
}

TEST(ReplayRecorder, TheBudgetKeepsTheFirstSteps) {
  // Six cameras: u8 indices. A target-step: estimate 4, pairs 2, pair error
  // 4, status 1, particle scale 4 and 2 particles 4, candidate count 4 and
  // kept 1, two candidates of 6: 36 bytes; a step of 5 targets and one
  // strategy, 4 more for the rmse and 20 of truth: 204.
  EXPECT_EQ(ReplayRecorder::BytesPerStep(6, 5, 1, kTwoOfEach), 204);
  ReplayOptions options = kTwoOfEach;
  options.max_bytes = 3 * 204 + 100;
  ReplayRecorder recorder(SixCameras(10), options);
  EXPECT_EQ(recorder.recorded_steps(), 3);
  const EveryStatus step;
  for (int i = 0; i < 10; ++i) {
    recorder.AddTruth(step.estimates);
    recorder.AddStep(0, step.Step(i));
  }
  const std::string bytes = recorder.Encode();
  const ReplayReader replay(bytes);
  EXPECT_EQ(replay.header["steps"], 10);
  EXPECT_EQ(replay.header["recorded_steps"], 3);
  EXPECT_EQ(replay.Values("rmse"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(replay.Values("status").size(), 3u * 5);
  // A budget below one step is refused.
  options.max_bytes = 203;
  EXPECT_THROW(ReplayRecorder(SixCameras(10), options), InvariantError);
}

TEST(ReplayRecorder, SectionsAreAlignedAndFillTheData) {
  const std::string bytes = RecordEveryStatus(2);
  const ReplayReader replay(bytes);
  EXPECT_EQ(replay.header["format"], "foa-replay");
  EXPECT_EQ(replay.header["schema_version"], kReplaySchemaVersion);
  std::size_t end = 0;
  for (const nlohmann::json& section : replay.header["sections"]) {
    const std::size_t offset = section["offset"];
    EXPECT_EQ(offset % 8, 0u) << section["name"];
    EXPECT_EQ(offset, end) << section["name"] << " follows the one before";
    const std::string type = section["type"];
    const std::size_t width = type == "u8" || type == "i8" ? 1 : type == "u16" ? 2 : 4;
    std::size_t count = 1;
    for (const nlohmann::json& extent : section["shape"]) count *= extent.get<std::size_t>();
    EXPECT_EQ(section["length"], count) << section["name"];
    end = (offset + count * width + 7) / 8 * 8;
  }
  EXPECT_EQ(replay.data_start() % 8, 0u);
  EXPECT_EQ(bytes.size(), replay.data_start() + end);
  EXPECT_EQ(replay.header["sections"][7]["name"], "estimate");
  EXPECT_EQ(replay.header["sections"][7]["shape"], (std::vector<int>{1, 2, 5, 2}));
}

TEST(ReplayRecorder, IndicesTakeTheNarrowestType) {
  for (const auto& [sensors, type, none] :
       {std::tuple{254, "u8", 255.0}, std::tuple{255, "u16", 65535.0}}) {
    ReplaySetup setup = SixCameras(1);
    setup.scene.sensors.resize(sensors, Sensor::Bearing({1, 1}));
    setup.num_targets = 1;
    setup.candidates = false;
    ReplayRecorder recorder(setup, {.particles_per_target = 0});
    const std::vector<Vec2> at = {{5, 5}};
    recorder.AddTruth(at);
    recorder.AddStep(0, {.estimates = at});
    const std::string bytes = recorder.Encode();
    const ReplayReader replay(bytes);
    EXPECT_EQ(replay.header["sections"][8]["name"], "pair_a");
    EXPECT_EQ(replay.header["sections"][8]["type"], type) << sensors;
    EXPECT_EQ(replay.Values("pair_a"), std::vector<double>{none}) << sensors;
  }
}

TEST(ReplayRecorder, StepsOutOfShapeAreProgrammingErrors) {
  ReplayRecorder recorder(SixCameras(2), kTwoOfEach);
  const EveryStatus step;
  EXPECT_THROW(recorder.Encode(), InvariantError);  // nothing recorded yet
  EXPECT_THROW(recorder.AddTruth(std::vector<Vec2>(4)), InvariantError);
  EXPECT_THROW(recorder.AddStep(1, step.Step(0)), InvariantError);  // no strategy 1
  std::vector<CandidateTrack> twice = {{0, 1, 0, 0.5}, {2, 3, 0, 0.5}};
  ReplayStep bad = step.Step(0);
  bad.tracks = twice;
  EXPECT_THROW(recorder.AddStep(0, bad), InvariantError);
}

TEST(ReplayOptions, RangesAreChecked) {
  std::string why;
  EXPECT_TRUE(ReplayOptions{}.IsValid(&why));
  EXPECT_FALSE((ReplayOptions{.particles_per_target = -1}.IsValid(&why)));
  EXPECT_EQ(why, "particles_per_target: must be in [0, 100000], got -1");
  EXPECT_FALSE((ReplayOptions{.candidates_per_target = 256}.IsValid(&why)));
  EXPECT_EQ(why, "candidates_per_target: must be in [0, 255], got 256");
  EXPECT_FALSE((ReplayOptions{.max_bytes = 0}.IsValid(&why)));
}

// The base64 of `text`, decoded by hand (RFC 4648).
std::string FromBase64(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  std::uint32_t group = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    group = group << 6 | static_cast<std::uint32_t>(digits.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<char>((group >> bits) & 0xff));
    }
  }
  return bytes;
}

TEST(ReplayPage, HoldsItsDataAndLoadsNothing) {
  for (int steps : {1, 2, 3}) {  // three lengths: every base64 padding
    const std::string bytes = RecordEveryStatus(steps);
    const std::string page = ReplayHtml(bytes);
    const std::string open = "<script type=\"application/octet-stream\" id=\"foa-replay-data\">";
    const std::size_t begin = page.find(open);
    ASSERT_NE(begin, std::string::npos);
    const std::size_t data = begin + open.size();
    const std::size_t end = page.find("</script>", data);
    EXPECT_EQ(FromBase64(page.substr(data, end - data)), bytes) << steps;
  }
  const std::string page = ReplayHtml(RecordEveryStatus(1));
  // Every marker filled, every source in, nothing fetched from elsewhere.
  EXPECT_EQ(page.find("@foa:"), std::string::npos);
  for (const char* name : {"replay.css", "replay_data.js", "replay.js"}) {
    ASSERT_FALSE(ReplayPageSource(name).empty()) << name;
    EXPECT_NE(page.find(ReplayPageSource(name)), std::string::npos) << name;
  }
  EXPECT_TRUE(ReplayPageSource("other.js").empty());
  for (const char* fetch : {"http:", "https:", "src=", "@import", "url(", "fetch(", "XMLHttp"}) {
    EXPECT_EQ(page.find(fetch), std::string::npos) << fetch;
  }
  EXPECT_NE(page.find("Content-Security-Policy\"\n      content=\"default-src 'none'"),
            std::string::npos);
}

}  // namespace
}  // namespace foa::simulation
