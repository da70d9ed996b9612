// Test helpers for the geometric assigners (line-2approx, line-greedy,
// match-assign, line-ptas, circle-1.42): scenes of cameras on a line or
// range sensors on a circle, their candidates under the paper's metrics, and
// the oracles the assigners are held to — the exact optimum of the total
// error (ExactAssigner, CBC) and, by brute force, the least largest error.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <random>
#include <span>
#include <vector>

#include "foa/assigner.h"
#include "foa/candidate_set.h"
#include "foa/geometry.h"
#include "foa/plugins/exact/exact_assigner.h"
#include "foa/plugins/metrics/range_gdop_metric.h"
#include "foa/plugins/metrics/stereo_metric.h"
#include "foa/scene.h"
#include "foa/target_belief.h"
#include "foa/testing/assigner_conformance.h"
#include "foa/testing/random_instances.h"
#include "foa/valid_track_builder.h"

namespace foa::plugins::testing {

using ::foa::testing::Uniform01;

// A scene, its targets and their candidates, held together.
struct GeometricInstance {
  Scene scene;
  std::vector<TargetBelief> beliefs;
  CandidateSet candidates;

  AssignmentProblem Problem() const {
    return {.candidates = candidates,
            .objective = Objective::kMinError,
            .scene = &scene,
            .beliefs = beliefs};
  }
};

// A line through `origin` at `angle` (rad): the point `along` metres along
// it and `depth` metres to its left.
struct Line {
  Vec2 origin = Vec2::Zero();
  double angle = 0.0;

  Vec2 At(double along, double depth = 0.0) const {
    const Vec2 direction(std::cos(angle), std::sin(angle));
    const Vec2 normal(-direction.y(), direction.x());
    return origin + along * direction + depth * normal;
  }
};

inline std::vector<TargetBelief> BeliefsAt(std::span<const Vec2> points) {
  std::vector<TargetBelief> beliefs(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) beliefs[i].mean = points[i];
  return beliefs;
}

// Cameras at `positions` along `line`, targets at signed `depths` (to the
// left of the line when positive; `along` gives each target's position along
// it, by default the middle of the cameras), candidates by Z / b, no
// threshold.
inline GeometricInstance CamerasOnLine(std::span<const double> positions,
                                       std::span<const double> depths, const Line& line = {},
                                       std::span<const double> along = {}) {
  GeometricInstance instance;
  double middle = 0.0;
  for (double x : positions) middle += x / static_cast<double>(positions.size());
  for (double x : positions) instance.scene.sensors.push_back(Sensor::Bearing(line.At(x)));
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    points.push_back(line.At(along.empty() ? middle : along[k], depths[k]));
  }
  instance.beliefs = BeliefsAt(points);
  instance.candidates =
      ValidTrackBuilder().Build(instance.scene, instance.beliefs, StereoMetric(1));
  return instance;
}

// `cameras` cameras at uniform positions in [0, 10) m along a random line,
// `targets` targets at depths in [0.5, 10) m on either side and positions
// in [-2, 12) m along it.
inline GeometricInstance RandomLineInstance(int cameras, int targets, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Line line{{20 * Uniform01(rng) - 10, 20 * Uniform01(rng) - 10}, kTwoPi * Uniform01(rng)};
  std::vector<double> positions(cameras);
  for (double& x : positions) x = 10 * Uniform01(rng);
  std::vector<double> depths(targets);
  std::vector<double> along(targets);
  for (int k = 0; k < targets; ++k) {
    const double side = Uniform01(rng) < 0.5 ? -1.0 : 1.0;
    depths[k] = side * (0.5 + 9.5 * Uniform01(rng));
    along[k] = 14 * Uniform01(rng) - 2;
  }
  return CamerasOnLine(positions, depths, line, along);
}

// Equidistant cameras 1 m apart along a random line; targets at depths in
// [0.5, 20.5) m, most of them shallow, along the cameras.
inline GeometricInstance RandomEquidistantInstance(int cameras, int targets, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Line line{{5 * Uniform01(rng), 5 * Uniform01(rng)}, kTwoPi * Uniform01(rng)};
  std::vector<double> positions(cameras);
  for (int i = 0; i < cameras; ++i) positions[i] = i;
  std::vector<double> depths(targets);
  std::vector<double> along(targets);
  for (int k = 0; k < targets; ++k) {
    depths[k] = 0.5 + 20 * Uniform01(rng) * Uniform01(rng);  // many shallow, a few deep
    along[k] = (cameras - 1) * Uniform01(rng);
  }
  return CamerasOnLine(positions, depths, line, along);
}

// 4n range sensors equally spaced on a circle (radius `radius` about
// `centre`, from angle `start`), listed in the order `order` of their slots
// (identity when empty); targets at `points`; candidates by 1 / sin.
inline GeometricInstance SensorsOnCircle(int num_sensors, std::span<const Vec2> points,
                                         double radius = 1.0, const Vec2& centre = Vec2::Zero(),
                                         double start = 0.0, std::span<const int> order = {}) {
  GeometricInstance instance;
  for (int s = 0; s < num_sensors; ++s) {
    const int slot = order.empty() ? s : order[s];
    const double angle = start + kTwoPi * slot / num_sensors;
    instance.scene.sensors.push_back(
        Sensor::Range(centre + radius * Vec2(std::cos(angle), std::sin(angle))));
  }
  instance.beliefs = BeliefsAt(points);
  instance.candidates =
      ValidTrackBuilder().Build(instance.scene, instance.beliefs, RangeGdopMetric());
  return instance;
}

// `num_targets` targets uniform in the disc of radius `radius` about `centre`.
inline std::vector<Vec2> RandomPointsInDisc(int num_targets, double radius, const Vec2& centre,
                                            std::mt19937_64& rng) {
  std::vector<Vec2> points(num_targets);
  for (Vec2& p : points) {
    const double r = radius * std::sqrt(Uniform01(rng));
    const double angle = kTwoPi * Uniform01(rng);
    p = centre + r * Vec2(std::cos(angle), std::sin(angle));
  }
  return points;
}

// The exact optimum of the total error (min-error, most tracks first).
inline AssignmentResult ExactOptimum(const CandidateSet& candidates) {
  AssignmentResult exact =
      ExactAssigner().Solve({.candidates = candidates, .objective = Objective::kMinError});
  EXPECT_EQ(exact.status, SolveStatus::kSolved) << exact.message;
  EXPECT_TRUE(exact.stats.proven_optimal.value_or(false));
  return exact;
}

// The least largest error over the packings with the most tracks, by
// exhaustive search over the targets (each skipped or given any candidate
// whose sensors are free). Tiny instances only.
inline double MinMaxErrorByBruteForce(const CandidateSet& candidates) {
  int best_count = -1;
  double best_max = std::numeric_limits<double>::infinity();
  std::vector<bool> busy(candidates.num_sensors(), false);
  std::function<void(int, int, double)> search = [&](int target, int count, double max) {
    if (target == candidates.num_targets()) {
      if (count > best_count || (count == best_count && max < best_max)) {
        best_count = count;
        best_max = max;
      }
      return;
    }
    if (count + candidates.num_targets() - target < best_count) return;
    for (int id : candidates.of_target(target)) {
      const CandidateTrack& track = candidates[id];
      if (busy[track.sensor_a] || busy[track.sensor_b]) continue;
      if (count + candidates.num_targets() - target == best_count && track.error >= best_max) {
        continue;  // cannot beat the best at equal count
      }
      busy[track.sensor_a] = busy[track.sensor_b] = true;
      search(target + 1, count + 1, std::max(max, track.error));
      busy[track.sensor_a] = busy[track.sensor_b] = false;
    }
    search(target + 1, count, max);
  };
  search(0, 0, 0.0);
  return best_count > 0 ? best_max : 0.0;
}

// Solves the instance's min-error problem and checks the result's figures.
// The conformance kit on one instance, for its own objective (min-error)
// and for max-tracks, which the kit checks is refused when unsupported.
inline void ExpectConformanceForBothObjectives(const Assigner& assigner,
                                               const GeometricInstance& instance) {
  AssignmentProblem problem = instance.Problem();
  ::foa::testing::ExpectAssignerConformance(assigner, problem);
  problem.objective = Objective::kMaxTracks;
  ::foa::testing::ExpectAssignerConformance(assigner, problem);
}

// ExpectConformanceForBothObjectives() on eight random line scenes, seeds
// first_seed to first_seed + 7: 1 to 3 targets, 2n to 2n + 2 cameras.
inline void ExpectConformanceOnRandomLines(const Assigner& assigner, std::uint64_t first_seed) {
  for (std::uint64_t seed = first_seed; seed < first_seed + 8; ++seed) {
    const int targets = 1 + static_cast<int>(seed % 3);
    const int cameras = 2 * targets + static_cast<int>(seed % 3);
    ExpectConformanceForBothObjectives(assigner, RandomLineInstance(cameras, targets, seed));
  }
}

inline AssignmentResult SolveInstance(const Assigner& assigner, const GeometricInstance& instance) {
  const AssignmentProblem problem = instance.Problem();
  AssignmentResult result = assigner.Solve(problem);
  ::foa::testing::ExpectConsistentResult(problem, result);
  return result;
}

// The sensors and target of each of the result's tracks, by target.
struct Track {
  int sensor_a;
  int sensor_b;
  int target;
  double error;
  bool operator==(const Track&) const = default;
};

inline std::vector<Track> TracksOf(const CandidateSet& candidates, const AssignmentResult& result) {
  std::vector<Track> tracks;
  for (int id : result.track_ids) {
    const CandidateTrack& t = candidates[id];
    tracks.push_back({t.sensor_a, t.sensor_b, t.target, t.error});
  }
  return tracks;
}

inline std::ostream& operator<<(std::ostream& out, const Track& t) {
  return out << "(" << t.sensor_a << ", " << t.sensor_b << " | t" << t.target << ": " << t.error
             << ")";
}

}  // namespace foa::plugins::testing
