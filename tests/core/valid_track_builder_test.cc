#include "foa/valid_track_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/testing/random_instances.h"

namespace foa {
namespace {

using ::foa::testing::Uniform01;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A small metric of the test's own: the target's distance from the midpoint
// of the pair's baseline, in baselines. 0 when the target sits at the
// midpoint; +inf for coincident sensors (no baseline).
class MidpointMetric : public PairErrorMetric {
 public:
  double PairError(const Sensor& a, const Sensor& b, const TargetBelief& belief) const override {
    const double baseline = (a.position - b.position).norm();
    if (baseline == 0) return kInfiniteError;
    return (belief.mean - 0.5 * (a.position + b.position)).norm() / baseline;
  }
};

class ConstantMetric : public PairErrorMetric {
 public:
  explicit ConstantMetric(double value) : value_(value) {}
  double PairError(const Sensor&, const Sensor&, const TargetBelief&) const override {
    return value_;
  }

 private:
  double value_;
};

TargetBelief At(const Vec2& mean) {
  TargetBelief belief;
  belief.mean = mean;
  return belief;
}

CandidateSet Build(const Scene& scene, const std::vector<TargetBelief>& beliefs,
                   const ErrorMetric& metric, double threshold, int num_threads = 1) {
  ValidTrackBuilder::Options options;
  options.threshold = threshold;
  options.num_threads = num_threads;
  return ValidTrackBuilder(options).Build(scene, beliefs, metric);
}

struct OracleCounts {
  int kept = 0;
  int hidden = 0;     // a pair dropped because a sensor does not see the target
  int infinite = 0;   // both see it, the error is +inf
  int too_large = 0;  // finite, above the threshold
};

// Paper 3.5, by brute force: every target, every pair a < b; kept when both
// sensors see the target and the error is finite and at most the threshold.
std::vector<CandidateTrack> Oracle(const Scene& scene, const std::vector<TargetBelief>& beliefs,
                                   const PairErrorMetric& metric, double threshold,
                                   OracleCounts* counts) {
  std::vector<CandidateTrack> tracks;
  for (int k = 0; k < static_cast<int>(beliefs.size()); ++k) {
    for (int a = 0; a < scene.num_sensors(); ++a) {
      for (int b = a + 1; b < scene.num_sensors(); ++b) {
        if (!scene.Sees(a, beliefs[k].mean) || !scene.Sees(b, beliefs[k].mean)) {
          ++counts->hidden;
          continue;
        }
        const double error = metric.PairError(scene.sensors[a], scene.sensors[b], beliefs[k]);
        if (!std::isfinite(error)) {
          ++counts->infinite;
        } else if (error > threshold) {
          ++counts->too_large;
        } else {
          ++counts->kept;
          tracks.push_back({a, b, k, error});
        }
      }
    }
  }
  return tracks;
}

void ExpectSameTracks(const CandidateSet& actual, const std::vector<CandidateTrack>& expected,
                      const std::string& context) {
  ASSERT_EQ(actual.size(), static_cast<int>(expected.size())) << context;
  for (int i = 0; i < actual.size(); ++i) {
    const CandidateTrack& got = actual[i];
    const CandidateTrack& want = expected[i];
    ASSERT_TRUE(got.sensor_a == want.sensor_a && got.sensor_b == want.sensor_b &&
                got.target == want.target && got.error == want.error)
        << context << ", track " << i << ": got (" << got.sensor_a << ", " << got.sensor_b << ", "
        << got.target << ", " << got.error << "), want (" << want.sensor_a << ", " << want.sensor_b
        << ", " << want.target << ", " << want.error << ")";
  }
}

// Random sensors (bearing or range, random headings, fields of view and
// ranges, some coincident), random occluders and random targets (some at a
// sensor, some inside an occluder).
struct RandomInstance {
  Scene scene;
  std::vector<TargetBelief> beliefs;
  double threshold = kInf;
};

RandomInstance MakeRandomInstance(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  auto chance = [&](double p) { return Uniform01(rng) < p; };
  auto point = [&] { return Vec2(uniform(0, 10), uniform(0, 10)); };
  RandomInstance instance;
  Scene& scene = instance.scene;

  const int num_sensors = static_cast<int>(rng() % 13);
  for (int i = 0; i < num_sensors; ++i) {
    Vec2 position = point();
    if (i > 0 && chance(0.15)) position = scene.sensors[rng() % i].position;
    Sensor sensor = chance(0.7) ? Sensor::Bearing(position) : Sensor::Range(position);
    sensor.heading = uniform(-10, 10);
    sensor.field_of_view = chance(0.3) ? kTwoPi : uniform(0.2, kTwoPi + 0.5);
    sensor.max_range = chance(0.3) ? kInf : uniform(2, 14);
    scene.sensors.push_back(sensor);
  }
  const int num_occluders = static_cast<int>(rng() % 5);
  for (int i = 0; i < num_occluders; ++i) {
    switch (rng() % 3) {
      case 0:
        scene.occluders.push_back(Segment{point(), point()});
        break;
      case 1: {
        // Star-shaped about a centre, so simple; often concave.
        const Vec2 centre = point();
        std::vector<double> angles(3 + rng() % 5);
        for (double& a : angles) a = uniform(0, kTwoPi);
        std::sort(angles.begin(), angles.end());
        Polygon polygon;
        for (double a : angles) {
          polygon.vertices.push_back(centre + uniform(0.3, 2.0) * Vec2(std::cos(a), std::sin(a)));
        }
        scene.occluders.push_back(std::move(polygon));
        break;
      }
      default:
        scene.occluders.push_back(Disc{point(), uniform(0.2, 1.5)});
        break;
    }
  }
  const int num_targets = static_cast<int>(rng() % 9);
  for (int k = 0; k < num_targets; ++k) {
    Vec2 mean = point();
    if (num_sensors > 0 && chance(0.1)) mean = scene.sensors[rng() % num_sensors].position;
    instance.beliefs.push_back(At(mean));
  }
  const double thresholds[] = {0.0, 0.2, 0.5, 1.0, 3.0, kInf};
  instance.threshold = thresholds[rng() % 6];
  return instance;
}

TEST(ValidTrackBuilderTest, MatchesBruteForceOnRandomScenesForAnyThreadCount) {
  const MidpointMetric metric;
  OracleCounts counts;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RandomInstance instance = MakeRandomInstance(seed);
    std::string why;
    ASSERT_TRUE(instance.scene.IsValid(&why)) << why;
    const std::vector<CandidateTrack> expected =
        Oracle(instance.scene, instance.beliefs, metric, instance.threshold, &counts);
    for (int num_threads : {1, 2, 3, 8}) {
      const CandidateSet candidates =
          Build(instance.scene, instance.beliefs, metric, instance.threshold, num_threads);
      EXPECT_EQ(candidates.num_sensors(), instance.scene.num_sensors());
      EXPECT_EQ(candidates.num_targets(), static_cast<int>(instance.beliefs.size()));
      ExpectSameTracks(
          candidates, expected,
          "seed " + std::to_string(seed) + ", " + std::to_string(num_threads) + " threads");
    }
  }
  std::cout << "pairs kept " << counts.kept << ", hidden " << counts.hidden << ", infinite "
            << counts.infinite << ", above the threshold " << counts.too_large << "\n";
  // Every way of being dropped occurred, so the comparison tested each rule.
  EXPECT_GT(counts.kept, 500);
  EXPECT_GT(counts.hidden, 500);
  EXPECT_GT(counts.infinite, 10);
  EXPECT_GT(counts.too_large, 200);
}

// One candidate set and one workspace kept over 300 scenes of every size
// (none, few and many targets; thread counts changing between builds), as
// a tracker's planner keeps them: every build is the brute force's, with
// nothing left over from a larger scene before it.
TEST(ValidTrackBuilderTest, AKeptSetAndWorkspaceGiveEachScenesCandidates) {
  const MidpointMetric metric;
  CandidateSet candidates;
  ValidTrackBuilder::Workspace workspace;
  int largest = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const RandomInstance instance = MakeRandomInstance(seed);
    OracleCounts counts;
    const std::vector<CandidateTrack> expected =
        Oracle(instance.scene, instance.beliefs, metric, instance.threshold, &counts);
    ValidTrackBuilder::Options options;
    options.threshold = instance.threshold;
    options.num_threads = 1 + static_cast<int>(seed % 4);
    ValidTrackBuilder::Summary summary;
    ValidTrackBuilder(options).Build(instance.scene, instance.beliefs, metric, &candidates,
                                     &workspace, &summary);
    EXPECT_EQ(candidates.num_sensors(), instance.scene.num_sensors());
    EXPECT_EQ(candidates.num_targets(), static_cast<int>(instance.beliefs.size()));
    EXPECT_EQ(summary.candidates, candidates.size());
    ExpectSameTracks(candidates, expected, "seed " + std::to_string(seed));
    for (int k = 0; k < candidates.num_targets(); ++k) {
      for (int id : candidates.of_target(k)) ASSERT_EQ(candidates[id].target, k);
    }
    largest = std::max(largest, candidates.size());
  }
  EXPECT_GT(largest, 50);  // some scene was far larger than its successors
}

// Many sensors of short range over a large square, so that the builder's
// spatial index (internal/visibility_index.h) has many cells: some sensors
// of unlimited range, occluders from small to larger than the scene, targets
// inside and outside the sensors' extent. `range_scale` shrinks every range,
// down to where the index must cap its cell count.
RandomInstance MakeSpreadInstance(std::uint64_t seed, double range_scale) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); };
  auto chance = [&](double p) { return Uniform01(rng) < p; };
  auto point = [&] { return Vec2(uniform(-5, 45), uniform(-5, 45)); };
  RandomInstance instance;
  Scene& scene = instance.scene;
  for (int i = 0; i < 300; ++i) {
    Sensor sensor = chance(0.7) ? Sensor::Bearing(point()) : Sensor::Range(point());
    sensor.heading = uniform(-4, 4);
    sensor.field_of_view = chance(0.3) ? kTwoPi : uniform(0.5, 3.0);
    sensor.max_range = chance(0.03) ? kInf : range_scale * uniform(1, 6);
    scene.sensors.push_back(sensor);
  }
  for (int i = 0; i < 60; ++i) {
    const Vec2 centre = point();
    const double size = chance(0.05) ? uniform(30, 80) : uniform(0.1, 2);
    switch (rng() % 3) {
      case 0:
        scene.occluders.push_back(
            Segment{centre, centre + size * Vec2(uniform(-1, 1), uniform(-1, 1))});
        break;
      case 1:
        scene.occluders.push_back(
            Polygon{{centre, centre + Vec2(size, 0.1), centre + Vec2(0.2, size)}});
        break;
      default:
        scene.occluders.push_back(Disc{centre, 0.3 * size});
        break;
    }
  }
  for (int k = 0; k < 80; ++k) instance.beliefs.push_back(At(point() * 1.2));
  instance.threshold = kInf;
  return instance;
}

// The oracle: every sensor scanned with Scene::Sees. Checks the builder's
// candidates (found through its spatial index) against it for 1 and 2
// threads; returns the oracle's candidates and adds to *occluded the
// (sensor, target) pairs in view but hidden.
std::vector<CandidateTrack> ExpectTheScansCandidates(const RandomInstance& instance,
                                                     const std::string& label, int* occluded) {
  const MidpointMetric metric;
  const Scene& scene = instance.scene;
  std::string why;
  EXPECT_TRUE(scene.IsValid(&why)) << why;
  std::vector<CandidateTrack> expected;
  for (int k = 0; k < static_cast<int>(instance.beliefs.size()); ++k) {
    const TargetBelief& belief = instance.beliefs[k];
    std::vector<int> seen;
    for (int s = 0; s < scene.num_sensors(); ++s) {
      if (scene.Sees(s, belief.mean)) {
        seen.push_back(s);
      } else if (scene.InView(s, belief.mean)) {
        ++*occluded;
      }
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      for (std::size_t j = i + 1; j < seen.size(); ++j) {
        const double error =
            metric.PairError(scene.sensors[seen[i]], scene.sensors[seen[j]], belief);
        if (std::isfinite(error)) expected.push_back({seen[i], seen[j], k, error});
      }
    }
  }
  for (int num_threads : {1, 2}) {
    ExpectSameTracks(Build(scene, instance.beliefs, metric, instance.threshold, num_threads),
                     expected, label + ", " + std::to_string(num_threads) + " threads");
  }
  return expected;
}

TEST(ValidTrackBuilderTest, TheSpatialIndexGivesTheScansCandidates) {
  // The builder finds each target's sensors through a grid of sensors and
  // one of occluders; the oracle scans every sensor with Scene::Sees. Same
  // candidates, in the same order, at every scale of range (1e-4: cells far
  // smaller than the scene, which the index caps).
  for (double range_scale : {1.0, 0.1, 1e-4}) {
    int occluded = 0;
    std::size_t kept = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      kept += ExpectTheScansCandidates(
                  MakeSpreadInstance(seed, range_scale),
                  "range scale " + std::to_string(range_scale) + ", seed " + std::to_string(seed),
                  &occluded)
                  .size();
    }
    // Pairs were kept, and occluders hid sensors that had the target in view.
    EXPECT_GT(kept, 100u) << "range scale " << range_scale;
    EXPECT_GT(occluded, 50) << "range scale " << range_scale;
  }
}

TEST(ValidTrackBuilderTest, TargetsOnTheEdgesOfTheFieldsOfViewAreDecidedAsTheScanDoes) {
  // The index tests a camera's field of view by a cosine, and leaves points
  // within rounding of the edge to Scene::InView. Targets on each edge ray of
  // every camera, and 1e-15, 1e-13, 1e-11 and 1e-6 rad inside and outside
  // it, some at exactly the range: the scan's candidates exactly, with both
  // sides of the edge represented.
  std::mt19937_64 rng(12);
  RandomInstance instance;
  for (int i = 0; i < 40; ++i) {
    Sensor camera = Sensor::Bearing(Vec2(20 * Uniform01(rng), 20 * Uniform01(rng)));
    camera.heading = 8 * Uniform01(rng) - 4;
    camera.field_of_view = i % 10 == 0 ? kPi : 0.2 + 6 * Uniform01(rng);  // some over pi
    camera.max_range = 3 + 5 * Uniform01(rng);
    instance.scene.sensors.push_back(camera);
  }
  for (const Sensor& camera : instance.scene.sensors) {
    for (double side : {-1.0, 1.0}) {
      for (double nudge : {0.0, 1e-15, -1e-15, 1e-13, -1e-13, 1e-11, -1e-11, 1e-6, -1e-6}) {
        const double angle = camera.heading + side * (0.5 * camera.field_of_view + nudge);
        const double distance = nudge == 0.0 ? camera.max_range : 0.9 * camera.max_range;
        instance.beliefs.push_back(
            At(camera.position + distance * Vec2(std::cos(angle), std::sin(angle))));
      }
    }
  }
  instance.threshold = kInf;
  int occluded = 0;
  ExpectTheScansCandidates(instance, "edges", &occluded);
  // Both outcomes occur on the nudged points: some are in view of their
  // camera and some are not.
  int in_view = 0, out_of_view = 0;
  for (int s = 0; s < instance.scene.num_sensors(); ++s) {
    for (int k = 18 * s; k < 18 * (s + 1); ++k) {
      (instance.scene.InView(s, instance.beliefs[k].mean) ? in_view : out_of_view) += 1;
    }
  }
  EXPECT_GT(in_view, 200);
  EXPECT_GT(out_of_view, 200);
}

// The metric sees exactly the sensors that see the target, ascending, with
// room for NumPairs(m) errors; records what it was given.
class RecordingMetric : public ErrorMetric {
 public:
  void EvaluatePairs(const Scene&, const TargetBelief& belief, std::span<const int> sensors,
                     std::span<double> errors) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(static_cast<long long>(errors.size()), NumPairs(sensors.size()));
    seen_[{belief.mean.x(), belief.mean.y()}].assign(sensors.begin(), sensors.end());
    std::fill(errors.begin(), errors.end(), 1.0);
  }
  // The sensors given for the target at `mean`; empty when it was not
  // given (a target seen by fewer than two sensors has no pairs to rate).
  std::vector<int> SensorsFor(const Vec2& mean) const {
    const auto found = seen_.find({mean.x(), mean.y()});
    return found == seen_.end() ? std::vector<int>() : found->second;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::map<std::pair<double, double>, std::vector<int>> seen_;
};

TEST(ValidTrackBuilderTest, MetricReceivesTheVisibleSensorsInOrder) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const RandomInstance instance = MakeRandomInstance(seed);
    const RecordingMetric metric;
    Build(instance.scene, instance.beliefs, metric, kInf, 3);
    for (const TargetBelief& belief : instance.beliefs) {
      std::vector<int> visible;
      for (int s = 0; s < instance.scene.num_sensors(); ++s) {
        if (instance.scene.Sees(s, belief.mean)) visible.push_back(s);
      }
      if (visible.size() < 2) visible.clear();
      EXPECT_EQ(metric.SensorsFor(belief.mean), visible) << "seed " << seed;
    }
  }
}

// MidpointMetric with a batched path of its own: one flat loop over every
// pair of the batch, indexed from the batch's offsets alone. Checks the
// batch's layout and records each call's targets.
class BatchedMidpointMetric : public MidpointMetric {
 public:
  void EvaluateBatch(const Scene& scene, const PairBatch& batch) const override {
    ASSERT_EQ(batch.sensor_begin.size(), batch.targets.size() + 1);
    ASSERT_EQ(batch.pair_begin.size(), batch.targets.size() + 1);
    ASSERT_EQ(batch.sensor_begin.back(), static_cast<std::int64_t>(batch.sensors.size()));
    ASSERT_EQ(batch.pair_begin.back(), static_cast<std::int64_t>(batch.errors.size()));
    for (int t = 0; t < batch.size(); ++t) {
      const std::span<const int> sensors = batch.sensors_of(t);
      ASSERT_EQ(batch.pair_begin[t + 1] - batch.pair_begin[t], NumPairs(sensors.size()));
      ASSERT_TRUE(std::is_sorted(sensors.begin(), sensors.end()));
      std::size_t next = static_cast<std::size_t>(batch.pair_begin[t]);
      for (std::size_t i = 0; i < sensors.size(); ++i) {
        for (std::size_t j = i + 1; j < sensors.size(); ++j) {
          batch.errors[next++] =
              PairError(scene.sensors[sensors[i]], scene.sensors[sensors[j]], batch.belief(t));
        }
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    calls_.emplace_back(batch.targets.begin(), batch.targets.end());
  }
  std::vector<std::vector<int>> calls() const { return calls_; }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::vector<int>> calls_;
};

// The batched path gives the candidates of the per-target path (the default
// EvaluateBatch, one EvaluatePairs per target), bitwise, for every thread
// count; one thread makes one call, two threads a few (four chunks a
// thread), and every target seen by two sensors is in exactly one call.
TEST(ValidTrackBuilderTest, BatchedMetricGivesThePerTargetCandidates) {
  int batched_targets = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RandomInstance instance = MakeRandomInstance(seed);
    const std::vector<CandidateTrack> expected = [&] {
      const CandidateSet per_target =
          Build(instance.scene, instance.beliefs, MidpointMetric(), instance.threshold);
      return std::vector<CandidateTrack>(per_target.tracks().begin(), per_target.tracks().end());
    }();
    std::vector<int> seen_by_two;
    for (int k = 0; k < static_cast<int>(instance.beliefs.size()); ++k) {
      int seeing = 0;
      for (int s = 0; s < instance.scene.num_sensors(); ++s) {
        seeing += instance.scene.Sees(s, instance.beliefs[k].mean);
      }
      if (seeing >= 2) seen_by_two.push_back(k);
    }
    for (int num_threads : {1, 2}) {
      const std::string context =
          "seed " + std::to_string(seed) + ", " + std::to_string(num_threads) + " threads";
      const BatchedMidpointMetric metric;
      ExpectSameTracks(
          Build(instance.scene, instance.beliefs, metric, instance.threshold, num_threads),
          expected, context);
      const std::vector<std::vector<int>> calls = metric.calls();
      std::vector<int> targets;
      for (const std::vector<int>& call : calls)
        targets.insert(targets.end(), call.begin(), call.end());
      std::sort(targets.begin(), targets.end());
      EXPECT_EQ(targets, seen_by_two) << context;
      const std::size_t most_calls = num_threads == 1 ? 1 : 8;
      EXPECT_LE(calls.size(), seen_by_two.empty() ? 0 : most_calls) << context;
      if (num_threads == 1) batched_targets += static_cast<int>(targets.size());
    }
  }
  EXPECT_GT(batched_targets, 200);  // the batches were not trivially empty
}

TEST(ValidTrackBuilderTest, OcclusionIsDecidedPerSensorAndTarget) {
  // A pillar at (2, 0.5) sits on the line from sensor 0 at the origin to
  // target 0 at (4, 1), and on no other line of sight. Paper 3.5: delete the
  // triples holding both sensor 0 and target 0, and only those.
  Scene scene;
  scene.sensors = {Sensor::Bearing({0, 0}), Sensor::Bearing({8, 0}), Sensor::Bearing({0, 8}),
                   Sensor::Bearing({8, 8})};
  scene.occluders = {Disc{{2, 0.5}, 0.3}};
  const std::vector<TargetBelief> beliefs = {At({4, 1}), At({4, 7})};
  ASSERT_FALSE(scene.Sees(0, beliefs[0].mean));
  const MidpointMetric metric;
  const CandidateSet candidates = Build(scene, beliefs, metric, kInf);

  for (int id : candidates.of_target(0)) {
    EXPECT_NE(candidates[id].sensor_a, 0);
    EXPECT_NE(candidates[id].sensor_b, 0);
  }
  EXPECT_EQ(candidates.of_target(0).size(), 3u);  // the pairs of {1, 2, 3}
  EXPECT_EQ(candidates.of_target(1).size(), 6u);  // all pairs of {0, 1, 2, 3}
  EXPECT_EQ(candidates.of_sensor(0).size(), 3u);  // (0, 1), (0, 2), (0, 3) on target 1
  const int expected[][3] = {{1, 2, 0}, {1, 3, 0}, {2, 3, 0}, {0, 1, 1}, {0, 2, 1},
                             {0, 3, 1}, {1, 2, 1}, {1, 3, 1}, {2, 3, 1}};
  ASSERT_EQ(candidates.size(), 9);
  for (int i = 0; i < 9; ++i) {
    const CandidateTrack& track = candidates[i];
    EXPECT_EQ(track.sensor_a, expected[i][0]);
    EXPECT_EQ(track.sensor_b, expected[i][1]);
    EXPECT_EQ(track.target, expected[i][2]);
    EXPECT_EQ(track.error,
              PairError(metric, scene, beliefs[track.target], track.sensor_a, track.sensor_b));
  }
}

// Sensors at (0, 0), (2, 0), (1, 1), (1, -1) around a target at (1, 0):
// pairs (0, 1) and (2, 3) have their midpoint on the target, error 0; the
// other four have midpoints at distance sqrt(1/2) and baseline sqrt(2),
// error sqrt(1/2) / sqrt(2) = 1/2 (exact in doubles: sqrt(0.5) is sqrt(2)/2).
Scene Diamond() {
  Scene scene;
  scene.sensors = {Sensor::Bearing({0, 0}), Sensor::Bearing({2, 0}), Sensor::Bearing({1, 1}),
                   Sensor::Bearing({1, -1})};
  return scene;
}

TEST(ValidTrackBuilderTest, ThresholdZeroKeepsOnlyZeroErrors) {
  const CandidateSet candidates = Build(Diamond(), {At({1, 0})}, MidpointMetric(), 0.0);
  ExpectSameTracks(candidates, {{0, 1, 0, 0.0}, {2, 3, 0, 0.0}}, "threshold 0");
}

TEST(ValidTrackBuilderTest, ThresholdIsInclusive) {
  const MidpointMetric metric;
  ExpectSameTracks(Build(Diamond(), {At({1, 0})}, metric, 0.49), {{0, 1, 0, 0.0}, {2, 3, 0, 0.0}},
                   "threshold 0.49");
  ExpectSameTracks(Build(Diamond(), {At({1, 0})}, metric, 0.5),
                   {{0, 1, 0, 0.0},
                    {0, 2, 0, 0.5},
                    {0, 3, 0, 0.5},
                    {1, 2, 0, 0.5},
                    {1, 3, 0, 0.5},
                    {2, 3, 0, 0.0}},
                   "threshold 0.5");
}

TEST(ValidTrackBuilderTest, InfiniteThresholdKeepsEveryFinitePair) {
  // Eight sensors on a circle, all see the target at the centre; every pair
  // has a baseline, so all 28 pairs are candidates.
  Scene scene;
  for (int i = 0; i < 8; ++i) {
    scene.sensors.push_back(
        Sensor::Bearing({5 * std::cos(i * kPi / 4), 5 * std::sin(i * kPi / 4)}));
  }
  const CandidateSet candidates = Build(scene, {At({0, 0})}, MidpointMetric(), kInf);
  EXPECT_EQ(candidates.size(), 28);
  // A huge but finite error is kept too.
  const CandidateSet huge = Build(scene, {At({0, 0})}, ConstantMetric(1e300), kInf);
  EXPECT_EQ(huge.size(), 28);
  // Above kMaxTrackError an error counts as infinite.
  EXPECT_TRUE(Build(scene, {At({0, 0})}, ConstantMetric(1e301), kInf).empty());
}

TEST(ValidTrackBuilderTest, SizeLimitsAreInputErrorsNamingTheTarget) {
  // Eight sensors on a circle all see both targets at the centre: 28 pairs
  // and 28 candidates per target.
  Scene scene;
  for (int i = 0; i < 8; ++i) {
    scene.sensors.push_back(
        Sensor::Bearing({5 * std::cos(i * kPi / 4), 5 * std::sin(i * kPi / 4)}));
  }
  const std::vector<TargetBelief> beliefs = {At({0, 0}), At({0.5, 0})};
  ValidTrackBuilder::Options options;
  options.max_pairs_per_target = 28;
  options.max_candidates = 56;
  EXPECT_EQ(ValidTrackBuilder(options).Build(scene, beliefs, MidpointMetric()).size(), 56);

  options.max_pairs_per_target = 27;
  try {
    ValidTrackBuilder(options).Build(scene, beliefs, MidpointMetric());
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.location(), "/targets/0");
    EXPECT_NE(error.message().find("seen by 8 sensors, whose 28 pairs exceed the limit of 27"),
              std::string::npos)
        << error.what();
  }
  options.max_pairs_per_target = 28;
  options.max_candidates = 55;
  for (int num_threads : {1, 2}) {
    options.num_threads = num_threads;
    EXPECT_THROW(ValidTrackBuilder(options).Build(scene, beliefs, MidpointMetric()), InputError);
  }
}

TEST(ValidTrackBuilderTest, InfiniteErrorsAreNeverKept) {
  // Sensors 0 and 1 coincide: no baseline, error +inf. The other pairs have
  // midpoint (1, 0), distance 1 from the target, baseline 2: error 1/2.
  Scene scene;
  scene.sensors = {Sensor::Bearing({0, 0}), Sensor::Bearing({0, 0}), Sensor::Bearing({2, 0})};
  const std::vector<TargetBelief> beliefs = {At({1, 1})};
  ExpectSameTracks(Build(scene, beliefs, MidpointMetric(), kInf), {{0, 2, 0, 0.5}, {1, 2, 0, 0.5}},
                   "coincident sensors");
  EXPECT_TRUE(Build(scene, beliefs, ConstantMetric(kInf), kInf).empty());
}

TEST(ValidTrackBuilderTest, NoTargetsNoSensorsOneSensor) {
  const MidpointMetric metric;
  const CandidateSet no_targets = Build(Diamond(), {}, metric, kInf, 4);
  EXPECT_TRUE(no_targets.empty());
  EXPECT_EQ(no_targets.num_sensors(), 4);
  EXPECT_EQ(no_targets.num_targets(), 0);

  const CandidateSet no_sensors = Build(Scene{}, {At({0, 0}), At({1, 1})}, metric, kInf, 2);
  EXPECT_TRUE(no_sensors.empty());
  EXPECT_EQ(no_sensors.num_sensors(), 0);
  EXPECT_EQ(no_sensors.num_targets(), 2);

  Scene one;
  one.sensors = {Sensor::Range({0, 0})};
  const CandidateSet one_sensor = Build(one, {At({1, 1}), At({2, 2})}, metric, kInf, 8);
  EXPECT_TRUE(one_sensor.empty());
  EXPECT_EQ(one_sensor.num_sensors(), 1);
  EXPECT_EQ(one_sensor.num_targets(), 2);
  EXPECT_TRUE(one_sensor.of_target(1).empty());
}

TEST(ValidTrackBuilderTest, NanOrNegativeErrorIsABrokenInvariant) {
  std::vector<TargetBelief> beliefs;
  for (int k = 0; k < 20; ++k) beliefs.push_back(At({0.1 * k, 1.0}));
  for (int num_threads : {1, 3, 8}) {
    EXPECT_THROW(Build(Diamond(), beliefs, ConstantMetric(std::nan("")), kInf, num_threads),
                 InvariantError)
        << num_threads;
    EXPECT_THROW(Build(Diamond(), beliefs, ConstantMetric(-1.0), kInf, num_threads), InvariantError)
        << num_threads;
  }
  // Even when the threshold would have dropped it.
  EXPECT_THROW(Build(Diamond(), beliefs, ConstantMetric(std::nan("")), 0.0), InvariantError);
}

TEST(ValidTrackBuilderTest, OptionsAreValidated) {
  ValidTrackBuilder::Options options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  EXPECT_EQ(options.threshold, kInf);
  EXPECT_EQ(options.num_threads, 1);

  options.threshold = -1e-9;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "threshold: must be >= 0");
  EXPECT_THROW(ValidTrackBuilder{options}, InvariantError);
  options.threshold = std::nan("");
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_THROW(ValidTrackBuilder{options}, InvariantError);

  options.threshold = 0.0;
  options.num_threads = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "num_threads: must be >= 1");
  EXPECT_THROW(ValidTrackBuilder{options}, InvariantError);
  EXPECT_FALSE(options.IsValid(nullptr));
}

// A batch ends before its pairs would pass max_pairs_per_target: 6 targets
// each seen by the diamond's 4 sensors (6 pairs), a limit of 13 pairs, so
// batches of two targets.
TEST(ValidTrackBuilderTest, BatchesStayWithinThePairLimit) {
  ValidTrackBuilder::Options options;
  options.max_pairs_per_target = 13;
  const std::vector<TargetBelief> beliefs(6, At({1, 0}));
  const BatchedMidpointMetric metric;
  const CandidateSet candidates = ValidTrackBuilder(options).Build(Diamond(), beliefs, metric);
  EXPECT_EQ(candidates.size(), 36);
  const std::vector<std::vector<int>> expected = {{0, 1}, {2, 3}, {4, 5}};
  EXPECT_EQ(metric.calls(), expected);
}

}  // namespace
}  // namespace foa
