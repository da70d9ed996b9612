#include "foa/occluder.h"

#include <algorithm>
#include <cmath>

namespace foa {
namespace {

// Does the open segment (p, q) — p and q excluded — meet the closed segment
// [s, t]? Touching counts. Exact whenever the cross products are (small
// integer coordinates, say); otherwise right up to rounding at tangencies.
bool OpenMeetsClosed(const Vec2& p, const Vec2& q, const Vec2& s, const Vec2& t) {
  const Vec2 d = q - p;
  const Vec2 e = t - s;
  const double denominator = Cross(d, e);
  if (denominator != 0.0) {
    // p + u d = s + v e, u in (0, 1) on the line of sight, v in [0, 1].
    const double u = Cross(s - p, e) / denominator;
    const double v = Cross(s - p, d) / denominator;
    return u > 0.0 && u < 1.0 && v >= 0.0 && v <= 1.0;
  }
  // Parallel: they meet only when collinear, on an overlap of positive
  // length or at an interior point of the line of sight.
  if (Cross(s - p, d) != 0.0) return false;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return false;  // an empty line of sight meets nothing
  const double u0 = (s - p).dot(d) / length2;
  const double u1 = (t - p).dot(d) / length2;
  return std::max(u0, u1) > 0.0 && std::min(u0, u1) < 1.0;
}

// Even-odd rule; a point on the boundary may land either side, which is
// harmless because a line of sight through the boundary is caught by the
// edge tests.
bool Inside(const Polygon& polygon, const Vec2& point) {
  bool inside = false;
  const auto& v = polygon.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > point.y()) != (v[j].y() > point.y())) {
      const double x =
          v[j].x() + (point.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (point.x() < x) inside = !inside;
    }
  }
  return inside;
}

// Do the closed boxes [lo, hi] and that of the segment [p, q] share a
// point? A sight whose box misses an occluder's cannot meet it: the quick
// rejection before the tests above, which divide. Minima and maxima are
// exact, so no meeting is ever rejected.
bool BoxesMeet(const Vec2& lo, const Vec2& hi, const Vec2& p, const Vec2& q) {
  return (lo.array() <= p.cwiseMax(q).array()).all() && (hi.array() >= p.cwiseMin(q).array()).all();
}

bool Blocks(const Segment& wall, const Vec2& eye, const Vec2& target) {
  return BoxesMeet(wall.from.cwiseMin(wall.to), wall.from.cwiseMax(wall.to), eye, target) &&
         OpenMeetsClosed(eye, target, wall.from, wall.to);
}

bool Blocks(const Polygon& polygon, const Vec2& eye, const Vec2& target) {
  const auto& v = polygon.vertices;
  if (v.empty()) return false;  // not a valid polygon (IsValid), and no obstacle
  Vec2 lo = v[0], hi = v[0];
  for (const Vec2& vertex : v) {
    lo = lo.cwiseMin(vertex);
    hi = hi.cwiseMax(vertex);
  }
  if (!BoxesMeet(lo, hi, eye, target)) return false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if (OpenMeetsClosed(eye, target, v[j], v[i])) return true;
  }
  // No edge met: the line of sight is wholly inside or wholly outside.
  return eye != target && Inside(polygon, 0.5 * (eye + target));
}

bool Blocks(const Disc& disc, const Vec2& eye, const Vec2& target) {
  // f(u) = |eye + u d - c|^2 is convex; is it <= r^2 somewhere on (0, 1)?
  const Vec2 d = target - eye;
  const Vec2 w = eye - disc.center;
  const double r2 = disc.radius * disc.radius;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return false;
  const double u = -w.dot(d) / length2;
  if (u > 0.0 && u < 1.0) return (w + u * d).squaredNorm() <= r2;
  // f is monotone on (0, 1): the infimum, at the nearer end, is not attained.
  const Vec2 nearer = u <= 0.0 ? w : Vec2(w + d);
  return nearer.squaredNorm() < r2;
}

}  // namespace

bool BlocksSight(const Occluder& occluder, const Vec2& eye, const Vec2& target) {
  return std::visit([&](const auto& shape) { return Blocks(shape, eye, target); }, occluder);
}

bool IsValid(const Occluder& occluder, std::string* why) {
  auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (const auto* segment = std::get_if<Segment>(&occluder)) {
    if (!segment->from.allFinite() || !segment->to.allFinite()) {
      return fail("segment: coordinates must be finite");
    }
  } else if (const auto* polygon = std::get_if<Polygon>(&occluder)) {
    if (polygon->vertices.size() < 3) return fail("polygon: needs at least 3 vertices");
    for (const Vec2& vertex : polygon->vertices) {
      if (!vertex.allFinite()) return fail("polygon: coordinates must be finite");
    }
  } else {
    const Disc& disc = std::get<Disc>(occluder);
    if (!disc.center.allFinite()) return fail("disc: center must be finite");
    if (!(disc.radius >= 0) || std::isinf(disc.radius)) {
      return fail("disc: radius must be finite and >= 0");
    }
  }
  return true;
}

}  // namespace foa
