#include "foa/plugins/line/camera_line.h"

#include <cmath>

#include "foa/check.h"

namespace foa::plugins {
namespace {

// The sensor farthest from `from` (the first of equals).
int Farthest(const Scene& scene, const Vec2& from) {
  int farthest = 0;
  double best = -1.0;
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    const double distance = (scene.sensors[sensor].position - from).squaredNorm();
    if (distance > best) {
      best = distance;
      farthest = sensor;
    }
  }
  return farthest;
}

// How well the line through sensors `from` and `to` explains the cameras.
struct LineFit {
  int from = 0;
  int to = 0;
  int inliers = 0;            // cameras within the tolerance of the line
  int worst = -1;             // the camera farthest off it, and by how much, m
  double worst_offset = 0.0;
  // Among lines, more inliers first, then a smaller worst offset.
  bool BetterThan(const LineFit& other) const {
    return inliers != other.inliers ? inliers > other.inliers : worst_offset < other.worst_offset;
  }
};

LineFit FitThrough(const Scene& scene, int from, int to, double allowed) {
  LineFit fit{.from = from, .to = to};
  const Vec2& origin = scene.sensors[from].position;
  const Vec2 span = scene.sensors[to].position - origin;
  const double length = span.norm();
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    const Vec2 offset = scene.sensors[sensor].position - origin;
    const double off_line = length > 0 ? std::abs(Cross(span, offset)) / length : offset.norm();
    fit.inliers += off_line <= allowed;
    if (off_line > fit.worst_offset) {
      fit.worst_offset = off_line;
      fit.worst = sensor;
    }
  }
  return fit;
}

// The camera to blame when the cameras are not collinear. The line through
// the extremes misleads when an extreme camera is the one off the line (the
// others then all look off it), so the lines through every two of {the
// extremes, the two cameras farthest off their line} are tried, and the one
// that most cameras lie on names the culprit: for a single misplaced camera
// that is always the right one. O(S), on the failure path only.
LineFit BestExplanation(const Scene& scene, const LineFit& through_extremes, double allowed) {
  int second_worst = -1;
  double second_offset = -1.0;
  const LineFit& base = through_extremes;
  const Vec2& origin = scene.sensors[base.from].position;
  const Vec2 span = scene.sensors[base.to].position - origin;
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    const double off_line = std::abs(Cross(span, scene.sensors[sensor].position - origin));
    if (sensor != base.worst && off_line > second_offset) {
      second_offset = off_line;
      second_worst = sensor;
    }
  }
  const int anchors[] = {base.from, base.to, base.worst, second_worst};
  LineFit best = base;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (anchors[i] < 0 || anchors[j] < 0 || anchors[i] == anchors[j]) continue;
      const LineFit fit = FitThrough(scene, anchors[i], anchors[j], allowed);
      if (fit.BetterThan(best)) best = fit;
    }
  }
  return best;
}

}  // namespace

std::optional<CameraLine> FitCameraLine(const Scene& scene, std::span<const TargetBelief> beliefs,
                                        std::string_view assigner, std::string* why,
                                        double tolerance) {
  if (std::optional<std::string> kinds = CheckSensorKinds(scene, SensorKind::kBearing, assigner)) {
    *why = std::move(*kinds);
    return std::nullopt;
  }
  CameraLine line;
  if (scene.num_sensors() > 0) {
    // For points on a segment the farthest point from any of them is an end.
    line.first_sensor = Farthest(scene, scene.sensors[0].position);
    line.last_sensor = Farthest(scene, scene.sensors[line.first_sensor].position);
    line.origin = scene.sensors[line.first_sensor].position;
    const Vec2 span = scene.sensors[line.last_sensor].position - line.origin;
    line.extent = span.norm();
    if (line.extent > 0) line.direction = span / line.extent;
  }
  line.positions.resize(scene.num_sensors());
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    line.positions[sensor] = line.direction.dot(scene.sensors[sensor].position - line.origin);
  }
  const double allowed = tolerance * line.extent;
  const LineFit through_extremes =
      scene.num_sensors() > 0 ? FitThrough(scene, line.first_sensor, line.last_sensor, allowed)
                              : LineFit{};
  if (through_extremes.worst_offset > allowed) {
    const LineFit best = BestExplanation(scene, through_extremes, allowed);
    *why = std::string(assigner) + " needs collinear cameras: sensor " +
           std::to_string(best.worst) + " is " + ShortNumber(best.worst_offset) +
           " m off the line through sensors " + std::to_string(best.from) + " and " +
           std::to_string(best.to) + " (tolerance " + ShortNumber(tolerance) +
           " of the extent, " + ShortNumber(allowed) + " m)";
    return std::nullopt;
  }
  line.depths.resize(beliefs.size());
  for (std::size_t target = 0; target < beliefs.size(); ++target) {
    line.depths[target] = std::abs(Cross(line.direction, beliefs[target].mean - line.origin));
  }
  return line;
}

std::vector<int> AssignOnCameraLine(std::string_view assigner, const AssignmentProblem& problem,
                                    AssignmentResult* result, const LineRule& rule) {
  FOA_CHECK(problem.scene != nullptr) << assigner << " needs the scene";
  FOA_CHECK(problem.scene->num_sensors() == problem.candidates.num_sensors() &&
            static_cast<int>(problem.beliefs.size()) == problem.candidates.num_targets())
      << "the scene has " << problem.scene->num_sensors() << " sensors and "
      << problem.beliefs.size() << " targets, the candidates " << problem.candidates.num_sensors()
      << " and " << problem.candidates.num_targets();
  std::string why;
  const std::optional<CameraLine> line =
      FitCameraLine(*problem.scene, problem.beliefs, assigner, &why);
  if (!line) return FailPrecondition(std::move(why), result);
  const std::vector<SensorTriple> triples = rule(*line, result);
  if (result->status == SolveStatus::kPreconditionFailed) return {};
  return CandidateIdsOf(problem.candidates, triples);
}

}  // namespace foa::plugins
