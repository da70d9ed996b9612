#include "foa/scene.h"

#include <cmath>

namespace foa {

bool Scene::InView(int sensor_index, const Vec2& point) const {
  const Sensor& sensor = sensors[sensor_index];
  const Vec2 offset = point - sensor.position;
  const double distance = offset.norm();
  if (distance > sensor.max_range) return false;
  if (sensor.kind == SensorKind::kBearing && sensor.field_of_view < kTwoPi && distance > 0) {
    const double off_axis = WrapAngle(std::atan2(offset.y(), offset.x()) - sensor.heading);
    if (std::abs(off_axis) > 0.5 * sensor.field_of_view) return false;
  }
  return true;
}

bool Scene::Sees(int sensor_index, const Vec2& point) const {
  if (!InView(sensor_index, point)) return false;
  const Sensor& sensor = sensors[sensor_index];
  for (const Occluder& occluder : occluders) {
    if (BlocksSight(occluder, sensor.position, point)) return false;
  }
  return true;
}

bool Scene::IsValid(std::string* why) const {
  std::string reason;
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (!sensors[i].IsValid(&reason)) {
      if (why != nullptr) *why = "sensor " + std::to_string(i) + ": " + reason;
      return false;
    }
  }
  for (std::size_t i = 0; i < occluders.size(); ++i) {
    if (!foa::IsValid(occluders[i], &reason)) {
      if (why != nullptr) *why = "occluder " + std::to_string(i) + ": " + reason;
      return false;
    }
  }
  return true;
}

}  // namespace foa
