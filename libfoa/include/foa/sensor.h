// Sensor: one node of the network, a bearing sensor (camera) or a range
// sensor, identified by its 0-based position in the scene.
//
// A bearing sensor measures the direction to a target, with Gaussian noise
// of standard deviation `sigma` radians; it sees the targets inside its field
// of view (a wedge of full angle `field_of_view` centred on `heading`) and
// within `max_range`. A range sensor measures the distance to a target, with
// noise `sigma` metres, in every direction up to `max_range`.
//
//   foa::Sensor camera = foa::Sensor::Bearing({0, 0});
//   camera.heading = foa::kPi / 2;            // looking along +y
//   camera.field_of_view = foa::kPi / 3;      // 60 degree wedge
//   foa::Sensor ranger = foa::Sensor::Range({5, 0});
//
// Warnings:
//  1. Units: positions and ranges in metres, angles in radians, sigma in the
//     unit of the measurement (radians for bearing, metres for range).
//  2. A field of view of 2*pi or more is omnidirectional.
#pragma once

#include <limits>
#include <string>

#include "foa/geometry.h"

namespace foa {

enum class SensorKind { kBearing, kRange };

// "bearing" or "range".
const char* SensorKindName(SensorKind kind);

struct Sensor {
  static constexpr double kDefaultBearingSigma = 0.017453292519943295;  // 1 degree, rad
  static constexpr double kDefaultRangeSigma = 1.0;                     // m

  SensorKind kind = SensorKind::kBearing;
  Vec2 position = Vec2::Zero();
  // Direction the field of view is centred on, rad. Bearing sensors only.
  double heading = 0.0;
  // Full angle of the field of view, rad, finite and > 0; 2*pi or more is
  // omnidirectional. Bearing sensors only.
  double field_of_view = kTwoPi;
  // Farthest distance at which a target is seen, m, > 0.
  double max_range = std::numeric_limits<double>::infinity();
  // Measurement noise standard deviation, > 0: rad for bearing, m for range.
  double sigma = kDefaultBearingSigma;

  static Sensor Bearing(const Vec2& position);
  static Sensor Range(const Vec2& position);

  // True when every field is in its documented range; otherwise false, with
  // the offending field and why in *why (when why is not null).
  bool IsValid(std::string* why) const;
};

}  // namespace foa
