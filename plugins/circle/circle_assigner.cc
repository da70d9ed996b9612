#include "foa/plugins/circle/circle_assigner.h"

#include <optional>
#include <string>

#include "foa/check.h"
#include "foa/plugins/circle/circle_assignment.h"
#include "foa/plugins/geometric/precondition.h"
#include "foa/plugins/geometric/sensor_triple.h"

namespace foa::plugins {

AssignerTraits CircleAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_min_error = true;
  traits.min_error_ratio = 1.42;
  traits.needs_scene = true;
  traits.summary =
      "3.3, Theorem 16: 4n range sensors equally spaced on a circle, 1 / sin; every target within "
      "sqrt 2 < 1.42, so the sum and the max are; O(n)";
  return traits;
}

std::vector<int> CircleAssigner::Assign(const AssignmentProblem& problem,
                                        AssignmentResult* result) const {
  const Scene& scene = *problem.scene;
  FOA_CHECK(scene.num_sensors() == problem.candidates.num_sensors() &&
            static_cast<int>(problem.beliefs.size()) == problem.candidates.num_targets())
      << "the scene has " << scene.num_sensors() << " sensors and " << problem.beliefs.size()
      << " targets, the candidates " << problem.candidates.num_sensors() << " and "
      << problem.candidates.num_targets();
  if (std::optional<std::string> why = CheckSensorKinds(scene, SensorKind::kRange, "circle-1.42")) {
    return FailPrecondition(std::move(*why), result);
  }
  std::vector<Vec2> sensors;
  sensors.reserve(scene.num_sensors());
  for (const Sensor& sensor : scene.sensors) sensors.push_back(sensor.position);
  std::vector<Vec2> targets;
  targets.reserve(problem.beliefs.size());
  for (const TargetBelief& belief : problem.beliefs) targets.push_back(belief.mean);

  std::vector<SensorTriple> previous;
  previous.reserve(problem.initial.size());
  for (int id : problem.initial) {
    const CandidateTrack& track = problem.candidates[id];
    previous.push_back({track.sensor_a, track.sensor_b, track.target});
  }
  std::string why;
  const std::optional<std::vector<SensorTriple>> triples =
      AssignOnCircle(sensors, targets, &why, previous);
  if (!triples) return FailPrecondition(std::move(why), result);
  return CandidateIdsOf(problem.candidates, *triples);
}

}  // namespace foa::plugins
