// SensorCircle: range sensors equally spaced on a circle — the
// precondition of circle-1.42 (paper 3.3) — with the sensors listed in
// their order around it.
//
// The fit is the one equal spacing allows: the centre is the centroid of
// the sensors (for N >= 3 equally spaced points it is the circle's centre),
// the radius their mean distance to it; every sensor must be within
// kGeometryTolerance of the radius from the circle, and, counter-clockwise
// from sensor 0, each within that tolerance (and a quarter of the spacing)
// of its equally spaced position 2 pi s / N. The scene may list the sensors
// in any order. O(N), one atan2 per sensor.
//
//   std::string why;
//   std::optional<foa::plugins::SensorCircle> circle =
//       foa::plugins::FitSensorCircle(positions, &why);
//   if (!circle) { ... }   // why: "circle-1.42 needs equally spaced sensors: sensor 5 is
//                          //  2.3 degrees (0.4 m) from its equally spaced position ..."
//   int sensor = circle->slots[1].sensor;   // the next sensor counter-clockwise
//
// Warnings:
//  1. N must be a multiple of 4, at least 4: circle-1.42 pairs sensors a
//     quarter turn apart. Spare sensors cannot be left out to get there:
//     the equally spaced subsets of N equally spaced points have N / d
//     points for the divisors d of N, a multiple of 4 only when N is. (More
//     sensors than twice the targets is fine: the extra pairs idle.)
//  2. Unequal spacing often moves the centroid off the circle's centre; the
//     message then names a sensor off the circle about the centroid, which
//     is what failed.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "foa/geometry.h"
#include "foa/plugins/geometric/precondition.h"

namespace foa::plugins {

struct SensorCircle {
  Vec2 centre = Vec2::Zero();  // m
  double radius = 0.0;         // m
  // The sensor at one of the N equally spaced positions, and a copy of its
  // position, so that walking the circle reads memory in order whatever
  // the order of the scene's sensors.
  struct Slot {
    Vec2 position = Vec2::Zero();
    int sensor = -1;
  };
  // Slot s is the position 2 pi s / N counter-clockwise from sensor 0;
  // slots[0].sensor == 0.
  std::vector<Slot> slots;

  int num_sensors() const { return static_cast<int>(slots.size()); }
};

// The circle of `sensors`, or nullopt with "circle-1.42 needs ..." in *why.
std::optional<SensorCircle> FitSensorCircle(std::span<const Vec2> sensors, std::string* why,
                                            double tolerance = kGeometryTolerance);

}  // namespace foa::plugins
