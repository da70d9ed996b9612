// Occluder: an obstacle that blocks lines of sight — a segment (a wall), a
// simple polygon (a building) or a disc (a pillar, a tree).
//
// Occluders are closed sets. A line of sight is the segment from a sensor to
// a target *without its two end points*: it is blocked when it meets the
// occluder anywhere else. So a camera mounted on a wall sees away from it,
// a line that grazes a disc tangentially is blocked, and a target inside a
// polygon or disc is hidden from every sensor outside it.
//
//   foa::Occluder wall = foa::Segment{{0, 0}, {4, 0}};
//   foa::Occluder pillar = foa::Disc{{2, 2}, 0.5};
//   bool hidden = foa::BlocksSight(pillar, camera.position, target_mean);
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "foa/geometry.h"

namespace foa {

struct Segment {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
};

// A simple polygon (no self-intersections), vertices in either winding, at
// least 3; the last vertex joins the first.
struct Polygon {
  std::vector<Vec2> vertices;
};

struct Disc {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;  // m, >= 0
};

using Occluder = std::variant<Segment, Polygon, Disc>;

// True when the open segment (eye, target) meets the occluder.
bool BlocksSight(const Occluder& occluder, const Vec2& eye, const Vec2& target);

// True when the occluder is well formed (finite coordinates, a polygon with
// at least 3 vertices, a non-negative radius); otherwise why in *why.
bool IsValid(const Occluder& occluder, std::string* why);

}  // namespace foa
