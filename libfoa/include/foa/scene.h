// Scene: the sensors and the occluders of one network — the part of a
// problem that does not change from one time step to the next (OMPL's
// SpaceInformation to our per-step AssignmentProblem).
//
//   foa::Scene scene;
//   scene.sensors.push_back(foa::Sensor::Bearing({0, 0}));
//   scene.occluders.push_back(foa::Disc{{2, 2}, 0.5});
//   bool seen = scene.Sees(0, {3, 3});
#pragma once

#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/occluder.h"
#include "foa/sensor.h"

namespace foa {

struct Scene {
  std::vector<Sensor> sensors;
  std::vector<Occluder> occluders;

  int num_sensors() const { return static_cast<int>(sensors.size()); }

  // Sensor `sensor` sees `point` when the point is within its maximum range
  // (distance <= max_range), inside its field of view (bearing sensors; the
  // wedge's edges included), and no occluder blocks the line of sight
  // (occluder.h). A point at the sensor itself is seen; the metrics give it
  // an infinite error.
  bool Sees(int sensor, const Vec2& point) const;
  // Sees() without the occluders: within range and field of view.
  bool InView(int sensor, const Vec2& point) const;

  // Every sensor and occluder valid; otherwise the first offender in *why.
  bool IsValid(std::string* why) const;
};

}  // namespace foa
