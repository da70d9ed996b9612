// Region: where simulated targets may move — an axis-aligned box or a disc.
//
// The demo's targets wander a box among the cameras; the circle
// experiment's robots stay inside the sensors' circle.
//
//   foa::simulation::Region field = foa::simulation::Region::Box({0, 0}, {100, 80});
//   bool inside = field.Contains({50, 40});
//
// Warnings:
//  1. Boundaries are inside: Contains() is true on the edge.
#pragma once

#include <functional>
#include <string>

#include "foa/geometry.h"

namespace foa::simulation {

struct Region {
  enum class Shape { kBox, kDisc };

  Shape shape = Shape::kBox;
  // Box: the lower-left and upper-right corners, m.
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2::Zero();
  // Disc: the centre and the radius, m, > 0.
  Vec2 center = Vec2::Zero();
  double radius = 0.0;

  static Region Box(const Vec2& min, const Vec2& max);
  static Region Circle(const Vec2& center, double radius);

  bool Contains(const Vec2& point) const;
  // A point uniform in the region from uniform(attempt, axis) draws in
  // (0, 1): directly in a box; in a disc by rejection from its bounding
  // square (accepted with probability pi / 4, about 1.27 attempts a point).
  // The size must be finite (IsValid); otherwise FOA_CHECK throws.
  Vec2 UniformPoint(const std::function<double(int attempt, int axis)>& uniform) const;
  // Finite corners with min < max on both axes, or a finite centre and a
  // finite radius > 0, and a finite size (max - min, the bounding box's for
  // a disc); otherwise why in *why.
  bool IsValid(std::string* why) const;
};

}  // namespace foa::simulation
