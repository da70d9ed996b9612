#include "line/camera_line.h"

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
  const Vec2& d = line.direction;
  // The camera farthest off the line, and its distance.
  int worst = -1;
  double worst_offset = 0.0;
  line.positions.resize(scene.num_sensors());
  for (int sensor = 0; sensor < scene.num_sensors(); ++sensor) {
    const Vec2 offset = scene.sensors[sensor].position - line.origin;
    line.positions[sensor] = d.dot(offset);
    const double off_line = std::abs(Cross(d, offset));
    if (off_line > worst_offset) {
      worst_offset = off_line;
      worst = sensor;
    }
  }
  if (worst_offset > tolerance * line.extent) {
    *why = std::string(assigner) + " needs collinear cameras: sensor " + std::to_string(worst) +
           " is " + ShortNumber(worst_offset) + " m off the line through sensors " +
           std::to_string(line.first_sensor) + " and " + std::to_string(line.last_sensor) +
           " (tolerance " + ShortNumber(tolerance) + " of the extent, " +
           ShortNumber(tolerance * line.extent) + " m)";
    return std::nullopt;
  }
  line.depths.resize(beliefs.size());
  for (std::size_t target = 0; target < beliefs.size(); ++target) {
    line.depths[target] = std::abs(Cross(d, beliefs[target].mean - line.origin));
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
